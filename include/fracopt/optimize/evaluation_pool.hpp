#pragma once
/// @file
/// @brief Batches of evaluations: the seam between the drivers (sweep, optimizer) that decide
/// what to evaluate and the engines that evaluate it (in-process, or MPI ranks: docs/mpi.md).

#include <cstddef>
#include <functional>
#include <vector>

#include "fracopt/optimize/evaluation.hpp"

namespace fracopt::optimize {

/// @brief Run one request through `evaluate` the way every driver must: an exception other
/// than StopRun or fracopt::InputError (which propagate; nlopt::forced_stop becomes StopRun)
/// makes a failed result with its message; a non-finite C or placed fraction makes a failed
/// result; a zero wall time is replaced by the measured one, s.
EvaluationResult evaluate_guarded(const Evaluator& evaluate, const EvaluationRequest& request);

/// @brief Evaluates batches of independent requests.
class EvaluationPool {
 public:
  /// Called once per request as it finishes, on the caller's thread, in completion order:
  /// `index` is the request's position in the batch.
  using OnDone = std::function<void(std::size_t index, const EvaluationResult& result)>;

  virtual ~EvaluationPool() = default;

  /// @brief Evaluate every request (results are guarded as by evaluate_guarded) and return the
  /// results in request order. StopRun or an exception from `on_done` ends the batch: requests
  /// finished before it have had their on_done call, the rest are not reported.
  virtual std::vector<EvaluationResult> evaluate(const std::vector<EvaluationRequest>& requests,
                                                 const OnDone& on_done) = 0;

  /// @brief How many evaluations run at once (1: serial). Drivers batch only where it pays.
  virtual int slots() const = 0;
};

/// @brief One evaluation after the other, in request order, on the calling thread.
class SerialPool final : public EvaluationPool {
 public:
  explicit SerialPool(Evaluator evaluate) : evaluate_(std::move(evaluate)) {}
  std::vector<EvaluationResult> evaluate(const std::vector<EvaluationRequest>& requests,
                                         const OnDone& on_done) override;
  int slots() const override { return 1; }

 private:
  Evaluator evaluate_;
};

}  // namespace fracopt::optimize
