#pragma once
/// @file
/// @brief Running a sweep plan (sweep_plan.hpp) through an EvaluationPool with the optimizer's
/// journal, the per-point statistics of C, and the sweep results file. Decisions: docs/sweep.md.

#include <functional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"
#include "fracopt/io/evaluation_record.hpp"
#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/sweep_plan.hpp"
#include "fracopt/optimize/trend_shape.hpp"

namespace fracopt::optimize {

/// @brief Statistics of C over the replicas of one point (the successful ones).
struct PointStats {
  std::vector<double> x;              ///< the point, file units, axis order
  int n = 0;                          ///< evaluations of the point
  int n_ok = 0;                       ///< of which succeeded
  double mean = 0.0;                  ///< mean C over n_ok (NaN when n_ok = 0)
  double std_dev = 0.0;               ///< sample standard deviation, n_ok − 1 (NaN when n_ok < 2)
  double min = 0.0, max = 0.0;        ///< NaN when n_ok = 0
  double placed_fraction_mean = 0.0;  ///< over n_ok (NaN when n_ok = 0)
  double wall_time_mean_s = 0.0;      ///< over all n, s
  /// The time-averaged pore score over the replicas that have one (journals written before it
  /// existed hold NaN): count, mean, sample standard deviation, min, max (NaN as for C).
  int score_n = 0;
  double score_mean = 0.0, score_std_dev = 0.0, score_min = 0.0, score_max = 0.0;
};

/// @brief Per-point statistics of `records`, which are in plan order (requests()).
/// @throws std::invalid_argument when the count does not match the plan.
std::vector<PointStats> aggregate(const SweepPlan& plan,
                                  const std::vector<io::EvaluationRecord>& records);

/// @brief The shape tests (trend_shape.hpp) of C and of the pore score along the plan's one
/// variable; none when the plan varies several.
std::vector<TrendShape> trend_shapes(const SweepPlan& plan, const std::vector<PointStats>& points);

/// @brief The `/sweep` attribute "json": plan, per-point statistics (NaN written as null) and,
/// for a one-variable plan, "shape": the trend_shapes.
nlohmann::json sweep_json(const SweepPlan& plan, const std::vector<PointStats>& points);

/// @brief Progress after each evaluation of a sweep (new or from the journal).
struct SweepProgress {
  int done = 0;   ///< evaluations finished so far, journal included
  int total = 0;  ///< evaluations in the plan
  bool from_journal = false;
  const io::EvaluationRecord* last = nullptr;
};

/// @brief A finished (or stopped) sweep.
struct SweepOutcome {
  bool completed = false;
  std::string termination;                    ///< why it stopped early; empty when completed
  std::vector<io::EvaluationRecord> records;  ///< plan order; only when completed
  std::vector<PointStats> points;             ///< only when completed
  int evaluations_new = 0, evaluations_from_journal = 0, evaluations_failed = 0;
  int journal_records_unused = 0;  ///< journal lines no point of this plan asked for
  double wall_time_s = 0.0;
};

/// @brief Run every (point, seed) of `plan` through `pool` in one batch. Each finished evaluation
/// is appended to `files.journal_path` (fsync'd) before the next is reported; with
/// `files.resume` every journaled (x, fidelity, seed) is re-used and not run again. A failed
/// evaluation is a record with ok = false and its diagnostic (C and placed fraction NaN); the
/// sweep goes on. A StopRun returns completed = false with the journal intact.
/// @throws fracopt::InputError for a journal of another run; std::runtime_error on journal I/O.
SweepOutcome run_sweep(const SweepPlan& plan, EvaluationPool& pool, const RunFiles& files,
                       const std::function<void(const SweepProgress&)>& progress = {});

/// @brief Write the sweep results file (DESIGN.md §6): root attribute "schema"
/// (`fracopt.results/1`), `/design` (attribute "json": the design as given, "schema"),
/// `/evaluations` (plan order, phase "sweep") and `/sweep` (attribute "json": sweep_json), to
/// `<path>.partial` renamed onto `path` once closed.
void write_sweep_results(const std::string& path, const design::Design& design,
                         const SweepPlan& plan, const SweepOutcome& outcome);

}  // namespace fracopt::optimize
