// The parallel interface over MPI (docs/mpi.md): requests and results as JSON strings over
// point-to-point messages, rank 0 polling a dynamic queue, workers evaluating on a thread while
// their main thread listens.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <mpi.h>
#include <stdexcept>
#include <thread>

#include <nlohmann/json.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/optimize/parallel.hpp"
#include "fracopt/sim/stop.hpp"

#include "slot_pool.hpp"

namespace fracopt::optimize::parallel {
namespace {

enum Tag : int { kTask = 1, kResult = 2, kStop = 3, kBye = 4 };
constexpr auto kIdleSleep = std::chrono::milliseconds(1);

double number(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  return it != j.end() && it->is_number() ? it->get<double>()
                                          : std::numeric_limits<double>::quiet_NaN();
}

std::string request_message(std::uint64_t task, const EvaluationRequest& r) {
  return nlohmann::json{{"task", task}, {"x", r.x}, {"fidelity", r.fidelity}, {"seed", r.seed}}
      .dump();
}

// Doubles are written with round-trip precision (nlohmann), so a worker sees x bit for bit.
EvaluationRequest parse_request(const nlohmann::json& j) {
  return {j.at("x").get<std::vector<double>>(), j.at("fidelity").get<std::string>(),
          j.at("seed").get<std::uint64_t>()};
}

std::string result_message(const detail::SlotResult& s) {
  nlohmann::json j{{"task", s.task}};
  if (s.error) {
    try {
      std::rethrow_exception(s.error);
    } catch (const InputError& e) {
      j["input_error"] = e.what();
    } catch (const StopRun& e) {
      j["stop"] = e.what();
    } catch (const std::exception& e) {
      j["stop"] = std::string("worker: ") + e.what();
    } catch (...) {
      j["stop"] = "worker: a non-standard exception";
    }
    return j.dump();
  }
  const auto& r = s.result;
  j["status"] = r.status == EvaluationResult::Status::kOk ? "ok" : "failed";
  j["pore_volume_ratio"] = r.pore_volume_ratio;
  j["placed_fraction"] = r.placed_fraction;
  j["pore_score"] = r.pore_score;
  j["wall_time_s"] = r.wall_time_s;
  j["diagnostic"] = r.diagnostic;
  j["summary_json"] = r.summary_json;
  return j.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
}

detail::SlotResult parse_result(const std::string& text, int rank) {
  detail::SlotResult s;
  const auto j = nlohmann::json::parse(text);
  s.task = j.at("task").get<std::uint64_t>();
  if (j.contains("input_error")) {
    s.error = std::make_exception_ptr(InputError(j["input_error"].get<std::string>()));
    return s;
  }
  if (j.contains("stop")) {
    s.error = std::make_exception_ptr(
        StopRun("rank " + std::to_string(rank) + ": " + j["stop"].get<std::string>()));
    return s;
  }
  auto& r = s.result;
  r.status =
      j.at("status") == "ok" ? EvaluationResult::Status::kOk : EvaluationResult::Status::kFailed;
  r.pore_volume_ratio = number(j, "pore_volume_ratio");
  r.placed_fraction = number(j, "placed_fraction");
  r.pore_score = number(j, "pore_score");
  r.wall_time_s = number(j, "wall_time_s");
  r.diagnostic = j.value("diagnostic", "");
  r.summary_json = j.value("summary_json", "");
  return s;
}

void send_text(const std::string& text, int to, int tag) {
  MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, to, tag, MPI_COMM_WORLD);
}

std::string receive_text(const MPI_Status& probed) {
  int n = 0;
  MPI_Get_count(&probed, MPI_CHAR, &n);
  std::string text(static_cast<std::size_t>(n), '\0');
  MPI_Recv(text.data(), n, MPI_CHAR, probed.MPI_SOURCE, probed.MPI_TAG, MPI_COMM_WORLD,
           MPI_STATUS_IGNORE);
  return text;
}

bool probe(int source, int tag, MPI_Status* status) {
  int flag = 0;
  MPI_Iprobe(source, tag, MPI_COMM_WORLD, &flag, status);
  return flag != 0;
}

// A worker rank seen from rank 0: started by a message, finished when the pump delivers.
class RankSlot final : public detail::Slot {
 public:
  explicit RankSlot(int rank) : rank_(rank) {}
  void start(std::uint64_t task, const EvaluationRequest& request) override {
    send_text(request_message(task, request), rank_, kTask);
    busy_ = true;
  }
  std::optional<detail::SlotResult> poll() override {
    if (!delivered_) return std::nullopt;
    busy_ = false;
    return std::exchange(delivered_, std::nullopt);
  }
  void deliver(detail::SlotResult r) { delivered_ = std::move(r); }

 private:
  int rank_;
  std::optional<detail::SlotResult> delivered_;
};

}  // namespace

bool built_with_mpi() {
  return true;
}

World::World() {
  if (detail::launcher_world_size() == 0) return;
  int provided = 0;
  MPI_Init_thread(nullptr, nullptr, MPI_THREAD_FUNNELED, &provided);
  initialised_ = true;
  if (provided < MPI_THREAD_FUNNELED)
    throw std::runtime_error("MPI does not provide MPI_THREAD_FUNNELED");
  // MPI_ERRORS_ARE_FATAL (the default) is the fault policy: a rank that dies ends the job, and
  // --resume finishes it from the journal.
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  MPI_Comm node = MPI_COMM_NULL;
  MPI_Comm_split_type(MPI_COMM_WORLD, MPI_COMM_TYPE_SHARED, rank_, MPI_INFO_NULL, &node);
  MPI_Comm_size(node, &node_size_);
  MPI_Comm_free(&node);
}

// Reached without finish() only when an exception ends the command (its exit code follows).
World::~World() {
  if (!finished_) finish(1);
}

int World::finish(int exit_code) {
  if (finished_) return exit_code;
  finished_ = true;
  if (initialised_) {
    if (rank_ == 0) {
      for (int r = 1; r < size_; ++r) send_text("", r, kStop);
      // Drain: a worker finishing an evaluation may be sending its result; each says goodbye.
      int byes = 0;
      while (byes < size_ - 1) {
        MPI_Status st;
        if (!probe(MPI_ANY_SOURCE, MPI_ANY_TAG, &st)) {
          std::this_thread::sleep_for(kIdleSleep);
          continue;
        }
        receive_text(st);
        if (st.MPI_TAG == kBye) ++byes;
      }
    }
    MPI_Finalize();
  }
  if (detail::running_evaluation_threads() > 0) {
    std::fflush(nullptr);
    std::_Exit(exit_code);
  }
  return exit_code;
}

void serve(const World& world, const Evaluator& evaluate) {
  if (world.rank() == 0 || world.size() < 2) return;
  detail::ThreadSlot slot(evaluate);
  std::string outgoing;
  MPI_Request sending = MPI_REQUEST_NULL;
  while (true) {
    bool progressed = false;
    if (auto r = slot.poll()) {
      // The previous result has been received (rank 0 sent this task after it), but its request
      // may not be completed here yet; its buffer is about to be reused.
      if (sending != MPI_REQUEST_NULL) MPI_Wait(&sending, MPI_STATUS_IGNORE);
      outgoing = result_message(*r);
      MPI_Isend(outgoing.data(), static_cast<int>(outgoing.size()), MPI_CHAR, 0, kResult,
                MPI_COMM_WORLD, &sending);
      progressed = true;
    }
    if (sending != MPI_REQUEST_NULL) {
      int done = 0;
      MPI_Test(&sending, &done, MPI_STATUS_IGNORE);
    }
    MPI_Status st;
    if (probe(0, MPI_ANY_TAG, &st)) {
      const std::string text = receive_text(st);
      progressed = true;
      if (st.MPI_TAG == kStop) {
        // Stopped by a signal, the evaluation in flight ends at its next step once it has written
        // its checkpoint: wait for that, or --resume starts it from the last periodic one. Its
        // result is not sent (rank 0 journals nothing more). Otherwise (the run is over, or gave
        // up on it) an evaluation still running is abandoned with the slot.
        if (sim::stop_signal().load() != 0 && slot.busy()) {
          while (!slot.poll()) std::this_thread::sleep_for(kIdleSleep);
        }
        // Rank 0 drains results while it waits for the goodbyes, so this send completes.
        if (sending != MPI_REQUEST_NULL) MPI_Wait(&sending, MPI_STATUS_IGNORE);
        send_text("", 0, kBye);
        return;
      }
      const auto j = nlohmann::json::parse(text);
      slot.start(j.at("task").get<std::uint64_t>(), parse_request(j));
    }
    if (!progressed) std::this_thread::sleep_for(kIdleSleep);
  }
}

std::unique_ptr<EvaluationPool> make_pool(const World& world, Evaluator evaluate,
                                          double timeout_s) {
  std::vector<std::unique_ptr<detail::Slot>> slots;
  std::vector<RankSlot*> ranks(static_cast<std::size_t>(world.size()), nullptr);
  for (int r = 1; r < world.size(); ++r) {
    auto s = std::make_unique<RankSlot>(r);
    ranks[static_cast<std::size_t>(r)] = s.get();
    slots.push_back(std::move(s));
  }
  // Rank 0 evaluates too, on a thread, so np ranks run np evaluations at once. It is the last
  // slot: the queue hands out to the workers first.
  slots.push_back(std::make_unique<detail::ThreadSlot>(std::move(evaluate)));
  detail::Pump pump;
  if (world.size() > 1) {
    pump = [ranks] {
      MPI_Status st;
      while (probe(MPI_ANY_SOURCE, kResult, &st)) {
        const std::string text = receive_text(st);
        ranks[static_cast<std::size_t>(st.MPI_SOURCE)]->deliver(parse_result(text, st.MPI_SOURCE));
      }
    };
  }
  return std::make_unique<detail::SlotPool>(std::move(slots), timeout_s, std::move(pump));
}

}  // namespace fracopt::optimize::parallel
