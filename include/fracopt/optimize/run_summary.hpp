#pragma once
/// @file
/// @brief What an optimization run reports: termination, best confirmed point with its spread,
/// evaluation counts, wall time, and every evaluation.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/io/evaluation_record.hpp"
#include "fracopt/optimize/variable.hpp"

namespace fracopt::optimize {

/// @brief A candidate re-evaluated at one fidelity with several seeds.
struct ConfirmedPoint {
  std::vector<double> x;             ///< model units
  std::string fidelity;              ///< level it was confirmed at
  std::vector<std::uint64_t> seeds;  ///< one per replica
  std::vector<double> values;        ///< objective per replica (penalised where failed)
  int failed = 0;                    ///< replicas that failed
  double mean = 0.0;                 ///< mean objective over replicas
  double std_dev = 0.0;              ///< sample std-dev over replicas (0 for one replica)
  double placed_fraction_mean = 0.0;
  bool feasible = true;       ///< placed_fraction_mean >= min_placed_fraction - tol
  double screen_value = 0.0;  ///< what the screening phase saw (or predicted) there
};

/// @brief The incumbent after some number of screening evaluations (the benchmark's history).
struct TracePoint {
  int evaluations = 0;       ///< screening evaluations used so far
  std::vector<double> x;     ///< what the search would report now, model units
  int high_evaluations = 0;  ///< of them at the search's top tier (all of them for one tier)
  double cost = 0.0;         ///< screening cost so far, units of one top-tier evaluation
};

/// @brief One tier of a multi-fidelity search's screening phase.
struct TierUse {
  std::string fidelity;      ///< the ladder level of the tier
  int evaluations = 0;       ///< screening evaluations made at it (replays count, cache hits not)
  double relative_cost = 0;  ///< cost of one of them, units of one top-tier evaluation (last used)
  double mean_wall_time_s = 0;  ///< mean evaluator wall time of those evaluations, s
};

/// @brief Summary of a run (Ceres-style): a few numbers, BriefReport and JSON.
struct RunSummary {
  bool completed = false;  ///< false: stopped by the evaluator; no confirmed optimum
  std::string algorithm;   ///< the algorithm that ran (auto resolved), e.g. "surrogate"
  std::string objective = "pore_volume_ratio";  ///< the metric maximised (Metric's name)
  std::string termination;                      ///< why the search ended, in words
  std::string nlopt_result;    ///< NLopt's result code name, "n/a" for the surrogate
  std::string failure_policy;  ///< the penalty rule in force, in words

  std::vector<Variable> variables;
  std::vector<double> best_x;  ///< confirmed optimum, model units
  double best_value = 0.0;     ///< its mean objective over replicas
  double best_std_dev = 0.0;   ///< its sample std-dev
  int best_replicas = 0;
  std::string best_fidelity;
  bool best_feasible = false;
  std::vector<ConfirmedPoint> confirmed;  ///< every confirmed candidate, best first (last level)

  std::vector<double> screen_best_x;  ///< best point of the screening phase
  double screen_best_value = 0.0;

  std::uint64_t evaluations_new = 0;           ///< evaluator calls made by this process
  std::uint64_t evaluations_from_journal = 0;  ///< recorded evaluations re-used on resume
  std::uint64_t evaluations_failed = 0;        ///< failed ones among new + from journal
  std::uint64_t cache_hits = 0;                ///< repeated requests served from the cache
  double wall_time_s = 0.0;                    ///< wall time of this process's run, s

  /// multi_fidelity: each tier's screening use, low first; empty for single-tier searches.
  std::vector<TierUse> tiers;
  double screen_cost = 0.0;  ///< screening cost spent, units of one top-tier evaluation

  std::vector<io::EvaluationRecord> records;  ///< every evaluation of the run, in order
  std::vector<TracePoint> trace;

  /// @brief A few lines for the terminal.
  std::string brief_report() const;
  /// @brief The `/optimum` JSON: best point by name with mean, std-dev, replicas, fidelity,
  /// candidates, counts, termination, NLopt result, failure policy; for multi_fidelity also
  /// `tiers` (fidelity, evaluations, relative_cost, mean_wall_time_s) and `screen_cost`.
  nlohmann::json to_json() const;
  /// @brief The confirmed optimum's replica: the first successful record at the best point and
  /// the confirming fidelity that carries its summary; null when the run confirmed nothing.
  const io::EvaluationRecord* optimum_record() const;
};

}  // namespace fracopt::optimize
