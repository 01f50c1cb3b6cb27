#pragma once
/// @file
/// @brief Where an `optimize` / `sweep` evaluation keeps its checkpoint (docs/robustness.md
/// "Checkpoints of optimize and sweep evaluations"): one file per evaluation beside the journal,
/// `<journal>.eval-<key>.checkpoint`, the key a hash of the request's variables (their bits),
/// fidelity and seed.

#include <filesystem>
#include <optional>
#include <string>

#include "fracopt/optimize/evaluation.hpp"

namespace fracopt::optimize {

/// @brief How the simulation evaluator checkpoints its evaluations.
struct EvaluationCheckpoints {
  /// The journal the evaluations are journalled to; empty: no checkpoints.
  std::string journal_path;
  /// true (`--resume`): an evaluation whose checkpoint exists continues from it; false: an old
  /// one of the same request is removed and the evaluation starts at t = 0.
  bool resume = false;
  /// `--checkpoint-every S`: each time model time passes a multiple of S seconds (and on a
  /// signal); 0: none at all. Unset: every 10 wall minutes, and on a signal (simulate's default).
  std::optional<double> every_model_s;
};

/// @brief `<journal>.eval-<16 hex digits>.checkpoint` for this request.
std::filesystem::path evaluation_checkpoint_path(const std::string& journal_path,
                                                 const EvaluationRequest& request);

/// @brief Remove the request's checkpoint, if any (once its evaluation is journalled). An empty
/// journal path: nothing.
void remove_evaluation_checkpoint(const std::string& journal_path,
                                  const EvaluationRequest& request);

}  // namespace fracopt::optimize
