#pragma once
/// @file
/// @brief A Scene is what one evaluation runs: the design's slot, materials and schedule turned
/// into the engines' parameters, with only the physics the scene needs switched on
/// (DESIGN.md §1: no fluid solve in still fluid, no adhesion for uncoated sand, the
/// depth-averaged fluid unless the scene asks for 3-D).

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fracopt/cfd/coupling.hpp"
#include "fracopt/cfd/fluid.hpp"
#include "fracopt/dem/params.hpp"
#include "fracopt/dem/system.hpp"
#include "fracopt/design/design.hpp"
#include "fracopt/metrics/sandbank.hpp"
#include "fracopt/metrics/settle_tracker.hpp"
#include "fracopt/sim/coating.hpp"
#include "fracopt/sim/fidelity.hpp"
#include "fracopt/sim/objective_average.hpp"

namespace fracopt::sim {

/// @brief How the fluid takes part.
enum class FluidRole {
  kNone,    ///< dry granular scene: no drag, no buoyancy
  kStill,   ///< quiescent fluid: drag and buoyancy on the particles, no fluid solve
  kSolved,  ///< the fluid is solved and coupled both ways
};

/// @brief Everything one evaluation needs, derived from a design and a fidelity.
struct Scene {
  std::string name;
  Fidelity fidelity;
  std::uint64_t seed = 1;
  /// Model time the run ends [s]: plan.end_s (the schedule's duration_s with stop = duration).
  double duration_s = 0.0;
  RunPlan plan;  ///< end time, last pulse and the averaging window (objective_average.hpp)

  dem::Params dem;
  std::optional<dem::InjectorSpec> injector;  ///< none when nothing is injected
  std::optional<dem::FillSpec> fill;          ///< none when the design has no initial fill

  FluidRole fluid_role = FluidRole::kNone;
  cfd::FluidParams fluid;
  cfd::CouplingParams coupling;
  /// DEM sub-steps per fluid step (the fluid step is rounded to a whole number of DEM steps).
  std::uint64_t substeps = 1;
  double cfd_dt_s = 0.0;

  metrics::ColumnGrid columns;
  metrics::SandbankOptions bank;
  metrics::SettleCriterion settle;

  double series_interval_s = 0.05;
  double snapshot_interval_s = 0.5;
  bool fluid_snapshots = true;

  /// A bond against a grain's weight and the slurry's drag; none when the coating is off.
  std::optional<BondCheck> bond;

  /// Why each piece of physics is on or off, for the summary's diagnostics.
  std::vector<std::string> notes;
};

/// @brief Speed after a free fall through `height` [m] in `gravity` [m/s²]: √(2 |g| h) [m/s], the
/// fastest a dry particle can hit the bottom of the slot.
double free_fall_speed(const std::array<double, 3>& gravity, double height);

/// @brief Assemble the scene of `design` at `fidelity`, with `seed` and `threads` (0: all cores).
Scene make_scene(const design::Design& design, const Fidelity& fidelity, std::uint64_t seed,
                 int threads);

}  // namespace fracopt::sim
