#pragma once
/// @file
/// @brief The variants of the speed-vs-accuracy study (DESIGN.md §3, issue 6): the three
/// presets and each of `standard`'s and `screening`'s knobs applied alone to `reference`, so
/// the chart shows what every knob costs in accuracy and buys in time.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "fracopt/design/design.hpp"
#include "fracopt/sim/fidelity.hpp"

namespace fracopt::sim {

/// @brief One point of the study.
struct FidelityVariant {
  std::string name;         ///< [a-z0-9_+]+, e.g. "reference+soft_contacts"
  std::string description;  ///< what differs from reference, in words
  Fidelity fidelity;
};

/// @brief `reference` first (the baseline the others are measured against), then `standard`,
/// `screening`, and the single knobs on `reference`: the DEM step of `standard`, the fluid
/// steps of `standard` and `screening`, the softened contacts of `screening`, sleeping, the
/// levers of issue 15 on `screening` (fewer steps per resting adhesive contact, s = 0.05, both),
/// the 3-D fluid.
/// The design's numerics overrides apply to every variant as make_fidelity applies them.
std::vector<FidelityVariant> fidelity_variants(const design::Design& design);

/// @brief The variants named in `only`, and `baseline` (it always runs); every variant when
/// `only` is empty. The baseline first, the others in the order of `variants`.
/// @throws fracopt::InputError for a name that is not a variant.
std::vector<FidelityVariant> select_variants(const std::vector<FidelityVariant>& variants,
                                             const std::vector<std::string>& only,
                                             const std::string& baseline = "reference");

/// @brief What one variant measured on one seed of the scene.
struct FidelityMeasurement {
  FidelityVariant variant;
  std::uint64_t seed = 0;
  bool ok = false;
  std::string failure;           ///< why the run failed; empty when ok
  double c = 0.0;                ///< pore volume ratio [-]
  double placed = 0.0;           ///< placed fraction [-]
  double exited_fraction = 0.0;  ///< exited / injected [-]
  double wall_s = 0.0;           ///< wall time of the run [s]
  /// CPU time of the process over the run, user + system, all threads [s]: on a shared machine
  /// the figure to compare, the wall time is the load's
  double cpu_s = 0.0;
  double bank_height_m = 0.0;  ///< equilibrium bank height at the end (median column) [m]
  double dem_dt_s = 0.0;       ///< the DEM step it chose [s]
  std::size_t clusters = 0, largest = 0;
  std::uint64_t injected = 0, settled = 0;
};

/// @brief Run `variant` of `design` with `seed` on `threads` OpenMP threads (0: all), timed.
FidelityMeasurement measure_variant(const design::Design& design, const FidelityVariant& variant,
                                    std::uint64_t seed, int threads);

/// @brief The noise floor: how far the reference itself moves from seed to seed, the largest
/// |ΔC| between two of its seeds; nullopt with fewer than two. A variant's error below it cannot
/// be told from a change of seed.
std::optional<double> seed_scatter(
    const std::vector<std::pair<std::uint64_t, double>>& reference_c);

}  // namespace fracopt::sim
