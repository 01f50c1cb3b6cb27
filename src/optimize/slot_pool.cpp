#include "slot_pool.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <sstream>

#include "fracopt/optimize/parallel.hpp"

namespace fracopt::optimize::detail {
namespace {

// Evaluation threads still running in this process (finish() cannot join one it gave up on).
std::atomic<int> g_running{0};

// Rank 0 and the workers poll rather than block, so an idle process leaves its core to the
// evaluations; 2 ms is nothing beside an evaluation and wakes a waiting rank quickly.
constexpr auto kIdleSleep = std::chrono::milliseconds(2);

}  // namespace

int running_evaluation_threads() {
  return g_running.load();
}

ThreadSlot::~ThreadSlot() {
  if (!thread_.joinable()) return;
  std::lock_guard<std::mutex> lock(shared_->mutex);
  if (shared_->done) {
    thread_.join();
    return;
  }
  thread_.detach();  // an abandoned evaluation: it owns what it uses and ends on its own
}

void ThreadSlot::start(std::uint64_t task, const EvaluationRequest& request) {
  shared_ = std::make_shared<Shared>();
  busy_ = true;
  ++g_running;
  // The thread owns copies of everything it touches: an abandoned one outlives this slot.
  thread_ = std::thread([shared = shared_, evaluate = evaluate_, task, request] {
    SlotResult r;
    r.task = task;
    try {
      r.result = evaluate_guarded(evaluate, request);
    } catch (...) {
      r.error = std::current_exception();
    }
    {
      std::lock_guard<std::mutex> lock(shared->mutex);
      shared->done = std::move(r);
    }
    --g_running;
  });
}

std::optional<SlotResult> ThreadSlot::poll() {
  if (!busy_) return std::nullopt;
  std::optional<SlotResult> out;
  {
    std::lock_guard<std::mutex> lock(shared_->mutex);
    if (!shared_->done) return std::nullopt;
    out = std::move(shared_->done);
  }
  thread_.join();
  busy_ = false;
  return out;
}

SlotPool::SlotPool(std::vector<std::unique_ptr<Slot>> slots, double timeout_s, Pump pump)
    : slots_(std::move(slots)), timeout_s_(timeout_s), pump_(std::move(pump)) {}

std::vector<EvaluationResult> SlotPool::evaluate(const std::vector<EvaluationRequest>& requests,
                                                 const OnDone& on_done) {
  using Clock = std::chrono::steady_clock;
  struct Running {
    std::size_t index;
    Clock::time_point deadline;
  };
  const std::size_t n = requests.size();
  std::vector<EvaluationResult> results(n);
  std::map<std::uint64_t, Running> running;
  std::size_t queued = 0, resolved = 0;
  const auto limit = std::chrono::duration_cast<Clock::duration>(
      std::chrono::duration<double>(timeout_s_ > 0 ? timeout_s_ : 0.0));
  auto resolve = [&](std::size_t i, EvaluationResult r) {
    results[i] = std::move(r);
    ++resolved;
    if (on_done) on_done(i, results[i]);
  };
  while (resolved < n) {
    bool progressed = false;
    for (auto& s : slots_) {
      if (s->busy() || queued == n) continue;
      const std::uint64_t task = next_task_++;
      s->start(task, requests[queued]);
      running.emplace(task, Running{queued, Clock::now() + limit});
      ++queued;
      progressed = true;
    }
    if (pump_) pump_();
    for (auto& s : slots_) {
      auto r = s->poll();
      if (!r) continue;
      progressed = true;
      const auto it = running.find(r->task);
      if (it == running.end()) continue;  // late result of an evaluation given up on: dropped
      const std::size_t i = it->second.index;
      running.erase(it);
      if (r->error) std::rethrow_exception(r->error);
      resolve(i, std::move(r->result));
    }
    if (timeout_s_ > 0) {
      const auto now = Clock::now();
      for (auto it = running.begin(); it != running.end();) {
        if (it->second.deadline > now) {
          ++it;
          continue;
        }
        const std::size_t i = it->second.index;
        it = running.erase(it);
        EvaluationResult r;
        r.status = EvaluationResult::Status::kFailed;
        std::ostringstream msg;
        msg << "timed out: still running after --eval-timeout " << timeout_s_
            << " s; abandoned (its slot takes new work once it ends, its result is dropped)";
        r.diagnostic = msg.str();
        r.wall_time_s = timeout_s_;
        resolve(i, std::move(r));
        progressed = true;
      }
    }
    if (!progressed) std::this_thread::sleep_for(kIdleSleep);
  }
  return results;
}

int launcher_world_size() {
  for (const char* name : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_SIZE", "MPI_LOCALNRANKS"}) {
    if (const char* v = std::getenv(name)) {
      const int n = std::atoi(v);
      if (n > 0) return n;
    }
  }
  return std::getenv("PMIX_RANK") || std::getenv("PMI_RANK") ? 1 : 0;
}

}  // namespace fracopt::optimize::detail

namespace fracopt::optimize::parallel {

int threads_after_pool(int threads, int node_ranks, int cores) {
  if (threads <= 0) return 0;
  const int wanted = threads * std::max(node_ranks, 1);
  return cores > 0 ? std::max(threads, std::min(wanted, cores)) : wanted;
}

}  // namespace fracopt::optimize::parallel
