#pragma once
/// @file
/// @brief The plan of a parametric study (`fracopt sweep`, DESIGN.md §6): a full-factorial grid
/// over design variables with replica seeds, from the design's sweep block or the command line.
/// Pure: nothing here runs or writes. Running it: sweep_run.hpp. Decisions: docs/sweep.md.

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "fracopt/design/design.hpp"
#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/objective.hpp"

namespace fracopt::optimize {

/// @brief One varied design variable and its values in file units (m/s, mPa·s, volume
/// fraction, s), in the order they are run.
struct SweepAxis {
  std::string name;  ///< velocity_m_s, viscosity_mPa_s, concentration or gap_s
  std::vector<double> values;
};

/// @brief Parse `NAME=LO:HI:N`: N ≥ 1 values spaced linearly from LO to HI inclusive (N = 1
/// needs LO = HI). The name is not checked here (make_sweep_plan does).
/// @throws fracopt::InputError naming the argument and what is wrong with it.
SweepAxis parse_vary(std::string_view spec);

/// @brief Parse a seed list `1,2,5` (non-negative integers, distinct).
/// @throws fracopt::InputError on an empty list, a non-integer or a repeated seed.
std::vector<std::uint64_t> parse_seeds(std::string_view spec);

/// @brief What the command line replaces in the design's `sweep` block.
struct SweepOverrides {
  std::vector<SweepAxis> vary;          ///< non-empty: replaces /sweep/vary entirely
  std::vector<std::uint64_t> seeds;     ///< non-empty: replaces /sweep/seeds
  std::optional<std::string> fidelity;  ///< replaces /numerics/fidelity
};

/// @brief A sweep: axes (full factorial, the last axis varying fastest), seeds, fidelity.
struct SweepPlan {
  std::vector<SweepAxis> axes;
  std::vector<std::uint64_t> seeds;
  std::string fidelity;  ///< preset label, e.g. "standard"
  Objective objective;   ///< what each record's objective column holds

  std::vector<std::string> variable_names() const;
  /// @brief Every point of the factorial, each one value per axis in axis order.
  std::vector<std::vector<double>> points() const;
  /// @brief One request per (point, seed), point-major, seeds in the given order: the plan
  /// order that indexes /evaluations.
  std::vector<EvaluationRequest> requests() const;
};

/// @brief The plan of `design`'s sweep block with `overrides` applied. Every value is checked
/// by setting it on a copy of the design (the key's range rule, a gap on a continuous schedule).
/// @throws fracopt::InputError listing every problem: no sweep block and no --vary, an unknown
/// or repeated variable, a value outside its key's range, an unknown fidelity preset.
SweepPlan make_sweep_plan(const design::Design& design, const SweepOverrides& overrides = {});

}  // namespace fracopt::optimize
