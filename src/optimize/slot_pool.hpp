#pragma once
// The dynamic queue behind the parallel pool: requests go to whichever slot is free, results are
// reported as they arrive, an evaluation past its deadline is reported failed and dropped when it
// ends. Slots are a local thread and, under MPI, remote ranks.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <thread>
#include <vector>

#include "fracopt/optimize/evaluation_pool.hpp"

namespace fracopt::optimize::detail {

/// One finished evaluation as a slot hands it back: the task id it was started with, and the
/// result or the exception that must end the run (StopRun, InputError).
struct SlotResult {
  std::uint64_t task = 0;
  EvaluationResult result;
  std::exception_ptr error;
};

class Slot {
 public:
  virtual ~Slot() = default;
  /// Start `request` as `task`; only called when the slot is idle.
  virtual void start(std::uint64_t task, const EvaluationRequest& request) = 0;
  /// The finished evaluation, once; the slot is idle again afterwards.
  virtual std::optional<SlotResult> poll() = 0;
  bool busy() const { return busy_; }

 protected:
  bool busy_ = false;
};

/// Evaluates on a std::thread of this process. A thread still running when the slot is
/// destroyed is detached (it owns copies of what it uses).
class ThreadSlot final : public Slot {
 public:
  explicit ThreadSlot(Evaluator evaluate) : evaluate_(std::move(evaluate)) {}
  ~ThreadSlot() override;
  void start(std::uint64_t task, const EvaluationRequest& request) override;
  std::optional<SlotResult> poll() override;

 private:
  struct Shared {
    std::mutex mutex;
    std::optional<SlotResult> done;
  };
  Evaluator evaluate_;
  std::shared_ptr<Shared> shared_;
  std::thread thread_;
};

/// Evaluation threads of this process still running (after a run: evaluations given up on).
int running_evaluation_threads();

/// Source of results that arrive for several slots at once (the MPI receive loop); called once
/// per turn of the queue before the slots are polled.
using Pump = std::function<void()>;

class SlotPool final : public EvaluationPool {
 public:
  SlotPool(std::vector<std::unique_ptr<Slot>> slots, double timeout_s, Pump pump = {});
  std::vector<EvaluationResult> evaluate(const std::vector<EvaluationRequest>& requests,
                                         const OnDone& on_done) override;
  int slots() const override { return static_cast<int>(slots_.size()); }

 private:
  std::vector<std::unique_ptr<Slot>> slots_;
  double timeout_s_;
  Pump pump_;
  std::uint64_t next_task_ = 1;  // ids never repeat, so a late result of an old batch is dropped
};

/// The number of processes an MPI launcher (mpirun, srun) started this one among: from its
/// environment variables; 0 when not launched by one.
int launcher_world_size();

}  // namespace fracopt::optimize::detail
