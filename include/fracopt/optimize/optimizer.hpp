#pragma once
/// @file
/// @brief The optimization driver: search (NLopt or surrogate) at the screening fidelity,
/// confirm the best candidates up the fidelity ladder with replicas, journal every evaluation.

#include <functional>
#include <string>
#include <vector>

#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/options.hpp"
#include "fracopt/optimize/run_summary.hpp"
#include "fracopt/optimize/variable.hpp"

namespace H5 {
class H5File;
}

namespace fracopt::optimize {

/// @brief Where a run journals, and whether it resumes.
struct RunFiles {
  std::string journal_path;  ///< JSON-lines journal; empty: no journal (tests, benchmarks)
  bool resume = false;       ///< true: re-use every evaluation recorded in journal_path
};

/// @brief Journal path that goes with a results file: `<results>.journal`.
std::string journal_path_for(const std::string& results_path);

/// @brief Progress of a run, after every evaluation (new or re-used).
struct Progress {
  std::string phase;      ///< "screen" or "confirm"
  int evaluations = 0;    ///< evaluations of the run so far (new + from journal)
  int budget = 0;         ///< screening budget
  double best_value = 0;  ///< best objective seen at the screening fidelity
  const io::EvaluationRecord* last = nullptr;
};

/// @brief Maximises the pore volume ratio over the variables.
class Optimizer {
 public:
  /// @brief Throws fracopt::InputError listing every problem of `variables` or `options`.
  Optimizer(std::vector<Variable> variables, OptimizerOptions options);

  /// @brief Run to the end: search, confirm, summarise. Evaluations go through `evaluate`;
  /// every one is appended to `files.journal_path` as it finishes. With `files.resume`, the
  /// journal is read first and every recorded (x, fidelity, seed) is served from it.
  /// Throws fracopt::InputError for an unusable journal or when the evaluator throws it;
  /// std::runtime_error when the journal cannot be written. A StopRun from the evaluator
  /// returns a summary with completed == false.
  RunSummary run(const Evaluator& evaluate, const RunFiles& files = {},
                 const std::function<void(const Progress&)>& progress = {}) const;

  /// @brief The same run with evaluations through `pool`. Where the algorithm allows (the
  /// surrogate's initial Latin hypercube, each ladder level's confirmation replicas) the next
  /// evaluations go to the pool as one batch; the search path and every result are those of
  /// the serial run (docs/mpi.md).
  RunSummary run(EvaluationPool& pool, const RunFiles& files = {},
                 const std::function<void(const Progress&)>& progress = {}) const;

  const std::vector<Variable>& variables() const { return variables_; }
  const OptimizerOptions& options() const { return options_; }

 private:
  RunSummary run_with(const Evaluator& evaluate, EvaluationPool* pool, const RunFiles& files,
                      const std::function<void(const Progress&)>& progress) const;
  std::vector<Variable> variables_;
  OptimizerOptions options_;
};

/// @brief Write the results file: `/evaluations` (units per column) and `/optimum`, plus what
/// `also_write` adds, to a temporary name renamed onto `results_path`.
void write_results(const std::string& results_path, const RunSummary& summary,
                   const std::function<void(H5::H5File&)>& also_write = {});

}  // namespace fracopt::optimize
