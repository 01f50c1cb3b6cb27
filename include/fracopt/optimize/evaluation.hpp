#pragma once
/// @file
/// @brief The evaluation interface between the optimizer and whatever computes the objective.

#include <cstdint>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

namespace fracopt::optimize {

/// @brief One point to evaluate: design variables in model units (the run's variable order),
/// the fidelity preset label and the random seed.
struct EvaluationRequest {
  std::vector<double> x;
  std::string fidelity;
  std::uint64_t seed = 0;
};

/// @brief What one evaluation returns.
struct EvaluationResult {
  enum class Status { kOk, kFailed };
  Status status = Status::kOk;
  double pore_volume_ratio = 0.0;  ///< C of the sandbank, dimensionless (objective.hpp scores it)
  double placed_fraction = 1.0;    ///< settled / injected particle volume, dimensionless
  /// pore score S = V_h/(V_t + V_ref) averaged over the run's final window, dimensionless
  double pore_score = 0.0;
  double wall_time_s = 0.0;  ///< evaluator's own wall time, s (0: the driver times it)
  std::string diagnostic;    ///< why it failed; free text
  std::string summary_json;  ///< the summary JSON (DESIGN.md §6), stored verbatim
};

/// @brief The objective. Must be deterministic in (x, fidelity, seed): the cache and `--resume`
/// rely on it. Throwing StopRun ends the run (the journal keeps what is done); throwing
/// fracopt::InputError propagates out of Optimizer::run(); any other exception marks this
/// evaluation failed and the run goes on (docs/optimization.md, "Failures").
using Evaluator = std::function<EvaluationResult(const EvaluationRequest&)>;

/// @brief Thrown by an evaluator (or a progress callback) to end the run now, e.g. on SIGINT.
class StopRun : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fracopt::optimize
