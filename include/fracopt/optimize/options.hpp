#pragma once
/// @file
/// @brief Options of an optimization run, with defaults and validation (Ceres style).

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fracopt/optimize/algorithm.hpp"
#include "fracopt/optimize/objective.hpp"

namespace fracopt::optimize {

/// @brief Every knob of a run. Defaults suit the CFD-DEM objective (tens of evaluations, noisy).
/// Coordinates named "normalised" are the variable box mapped to [0, 1] per variable.
struct OptimizerOptions {
  /// What a successful evaluation scores (the design's optimization.objective).
  Objective objective;
  /// Search algorithm; kAuto is resolved by resolve_algorithm().
  Algorithm algorithm = Algorithm::kAuto;
  /// Local optimizer of G_MLSL_LDS; must be one of the LN_* algorithms.
  Algorithm mlsl_local_algorithm = Algorithm::kLnBobyqa;
  /// Screening budget: evaluator calls in the search phase (replays from the journal count,
  /// repeated requests served from the cache do not); >= 1, and for the surrogate
  /// > the number of initial points.
  int max_evaluations = 60;
  /// NLopt relative x tolerance in normalised coordinates; >= 0 (0: off).
  double xtol_rel = 1e-4;
  /// NLopt absolute objective tolerance; >= 0 (0: off).
  double ftol_abs = 0.0;
  /// First step of the local algorithms, normalised; in (0, 1].
  double initial_step = 0.25;
  /// Start of the local algorithms in model units; empty: the centre of the box. Each entry
  /// inside its variable's bounds, one per variable.
  std::vector<double> initial_point;
  /// Fidelity labels from cheap to dear: screen at ladder[0], confirm at each next level
  /// (or at ladder[0] again when there is one). Non-empty, no empty label.
  std::vector<std::string> ladder = {"screening", "standard"};
  /// Seeds per point in the screening phase (objective = their mean); >= 1.
  int screen_replicas = 1;
  /// Best candidates taken to each confirmation level; >= 1.
  int confirm_candidates = 3;
  /// Seeds per candidate at each confirmation level; >= 1 (>= 2 gives a spread).
  int confirm_replicas = 3;
  /// Common random numbers: replica r of every point uses seed + r, so differences between
  /// points are not blurred by seed noise. false: seeds also depend on the point.
  bool common_random_numbers = true;
  /// Base seed of the evaluations and of NLopt's generator (nlopt::srand) and the Latin
  /// hypercube; any value.
  std::uint64_t seed = 1;
  /// Constraint placed_fraction >= this; in [0, 1); 0: no constraint.
  double min_placed_fraction = 0.0;
  /// Tolerance of the constraint (absolute, on placed_fraction); >= 0.
  double constraint_tol = 1e-4;
  /// Failure penalty = min(failure_value, worst_ok - failure_margin * (best_ok - worst_ok));
  /// failure_margin >= 0, failure_value finite. 0 is the lowest pore volume ratio there is.
  double failure_margin = 0.1;
  double failure_value = 0.0;
  /// Surrogate: points of the seeded Latin hypercube; 0: auto = min(max(2d + 2, 8),
  /// max_evaluations / 2); else >= 2.
  int initial_points = 0;
  /// Surrogate: Gaussian-process kernel.
  Kernel kernel = Kernel::kMatern52;
  /// Surrogate: expected-improvement margin xi in units of the objective's std-dev; >= 0
  /// (0, plain EI, measured best on the noisy and multimodal functions: docs/optimization.md).
  double ei_xi = 0.0;
  /// Surrogate: budget of the acquisition search (DIRECT-L), model predictions; >= 50.
  int acquisition_evaluations = 1500;
  /// Relative cost of one evaluation per ladder level (multi_fidelity uses levels 0 and 1 and
  /// counts its budget max_evaluations in units of one level-1 evaluation). Empty: measured,
  /// each tier's mean evaluator wall time so far (1 per tier until both have one). Else one
  /// finite value > 0 per ladder level.
  std::vector<double> fidelity_costs;
  /// multi_fidelity: high-tier (ladder[1]) points of the initial design; 0: auto =
  /// max(d + 1, 3); else >= 2. The low tier's initial design is initial_points (auto as the
  /// surrogate's).
  int initial_high_points = 0;
  /// surrogate and multi_fidelity: stop when the largest expected improvement (the surrogate's
  /// acquisition, feasibility included; multi_fidelity's on the high tier) is below this many
  /// times the fitted noise std-dev (the objective's; the high tier's), at three rounds in a row;
  /// >= 0, 0: off, only the budget stops. None: the algorithm's default, 1 for multi_fidelity,
  /// off for the surrogate (which spent its whole budget before the rule existed).
  std::optional<double> stop_ei_noise;
  /// surrogate and multi_fidelity: points proposed per round after the initial design (kriging
  /// believer, docs/optimization.md "Batch proposals"), screened as one batch so a pool of
  /// several slots runs them at once; >= 1, 1: one proposal at a time. The batch is the
  /// design's, never the pool's: serial and parallel runs take the same path. > 1 is refused
  /// for the NLopt algorithms, which ask for one point at a time.
  int batch_size = 1;
  /// Candidates closer than this (normalised distance) count as one in the confirmation; >= 0.
  double candidate_separation = 0.02;

  /// @brief True when every field obeys its rule; otherwise false with one line per broken
  /// rule in `*error` (field, value, rule). Never throws.
  bool is_valid(std::string* error) const;
};

/// @brief The algorithm `auto` stands for, given the options (docs/optimization.md: `auto`).
Algorithm resolve_algorithm(const OptimizerOptions& options);

}  // namespace fracopt::optimize
