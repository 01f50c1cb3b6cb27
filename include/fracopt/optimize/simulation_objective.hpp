#pragma once
/// @file
/// @brief The real objective: a design's optimization block turned into variables, options and
/// an Evaluator that runs the coupled simulation (DESIGN.md §4).

#include <filesystem>
#include <string>
#include <vector>

#include "fracopt/design/design.hpp"
#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/evaluation_checkpoint.hpp"
#include "fracopt/optimize/options.hpp"
#include "fracopt/optimize/variable.hpp"

namespace fracopt::optimize {

/// @brief The design's variables with their bounds (file units). The velocity bounds are
/// intersected with the stage's pump-rate limits mapped through the similarity; each narrowing
/// is described in `notes`. Throws fracopt::InputError without an optimization block or when
/// the intersection is empty.
std::vector<Variable> design_variables(const design::Design& design,
                                       std::vector<std::string>* notes = nullptr);

/// @brief Options from the optimization block and numerics.seed: algorithm, budget, ladder,
/// replicas (confirmation uses max(replicas, 3) seeds so the optimum has a spread), constraint.
OptimizerOptions options_from_design(const design::Design& design);

/// @brief Runs `fracopt simulate` in-process for each request: the variables set on a copy of
/// the design, the request's fidelity preset and seed, `threads` OpenMP threads (0: all).
/// A failed simulation is an EvaluationResult with status failed and its diagnostic; bad
/// variable values (outside a key's range) are failed evaluations too. With
/// `checkpoints.journal_path` set, each evaluation keeps a checkpoint beside the journal
/// (evaluation_checkpoint.hpp) and, with `checkpoints.resume`, continues from one it finds.
Evaluator make_simulation_evaluator(const design::Design& design,
                                    std::vector<std::string> variable_names, int threads,
                                    EvaluationCheckpoints checkpoints = {});

/// @brief One evaluation as make_simulation_evaluator runs it, also written as a full simulate
/// results file (/series, /snapshots, /grid, /summary; DESIGN.md §6) at `results_path` — the
/// confirmed optimum's replica re-run for the report's sandbank and C(t). Deterministic in the
/// request and thread count, so it reproduces the journalled evaluation.
EvaluationResult evaluate_with_results_file(const design::Design& design,
                                            const std::vector<std::string>& variable_names,
                                            const EvaluationRequest& request, int threads,
                                            const std::filesystem::path& results_path);

}  // namespace fracopt::optimize
