#pragma once
/// @file
/// @brief The numerical knobs of one evaluation (DESIGN.md §3). A `Fidelity` is a plain value:
/// a preset fills it, the design's `numerics` block overrides single knobs, and the summary and
/// results file record every knob, so any number fracopt prints can be traced to the knobs that
/// produced it.

#include <array>
#include <string>

#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"

namespace fracopt::sim {

/// @brief Every knob of the evaluator. Times in s, lengths in m.
struct Fidelity {
  design::FidelityPreset preset = design::FidelityPreset::kStandard;
  design::FluidModel fluid_model = design::FluidModel::kDepthAveraged;
  std::array<double, 3> cell_m{3e-3, 2e-3, 1e-3};  ///< fluid cell; z unused when depth-averaged
  /// Multiplies the particle and wall shear moduli (1: the design's materials). The adhesion K is
  /// scaled by stiffness_scale^(2/3) so that the force at the adhesive equilibrium overlap, where
  /// Hertz repulsion balances the coating, stays the design's (docs/simulation.md).
  double stiffness_scale = 1.0;
  double dem_dt_s = 0.0;            ///< fixed DEM step; 0: from the Rayleigh and Hertz limits
  double rayleigh_fraction = 0.3;   ///< share of the Rayleigh time allowed for the automatic step
  double steps_per_contact = 10.0;  ///< steps resolving the Hertz contact at impact_speed
  /// Steps resolving the coating's resting adhesive contact (dem::TimeStepLimits::adhesion_s);
  /// 0: steps_per_contact, as in reference and standard (screening: 5). A fidelity lever
  /// (issue 15, 4b), measured in reports/fidelity-levers; its floor is the stability of the
  /// packing's fastest mode (docs/dem.md "The adhesive step rule").
  double adhesive_steps_per_contact = 0.0;
  /// The steps that resolve the adhesive contact, with 0 read as steps_per_contact.
  double adhesive_steps() const {
    return adhesive_steps_per_contact > 0.0 ? adhesive_steps_per_contact : steps_per_contact;
  }
  /// How the contact dashpots enter the DEM step: explicit in every preset until measured
  /// otherwise; implicit damping moves a resting packing's stability floor from the damped
  /// 4.45 steps per adhesive contact to the undamped one (docs/dem.md "Implicit contact damping").
  design::ContactDamping contact_damping = design::ContactDamping::kExplicit;
  /// Fastest expected impact, as a multiple of the slurry velocity, for the automatic step
  /// (dry scenes use the free-fall speed over the slot height instead).
  double impact_speed_factor = 1.5;
  double cfd_dt_s = 3e-4;  ///< fluid step; the DEM sub-steps inside it
  /// Stop early once the bank height and pore volume ratio have stayed within steady_tolerance
  /// for steady_window_s after the injection schedule has ended.
  bool steady_stop = false;
  /// Grains at rest in the bank sleep: not integrated, their contacts with other sleepers and
  /// the walls skipped until a moving neighbour, a change of contact force or the fluid wakes
  /// them (dem::Sleep, docs/dem.md "Sleeping"). Off in every preset (measured in
  /// docs/profile.md); `fracopt simulate --sleeping` switches it on, except in `reference`
  /// (the baseline the others are measured against never sleeps).
  bool sleeping = false;
  /// Coarse graining (DESIGN.md §3): every discrete element is a parcel of k³ grains, k times
  /// the grain's diameter, with the design's materials and coating (contact and adhesion forces
  /// then scale with k², a cluster's strength per unit cross-section is kept) and the drag of its
  /// k³ grains (the grain's correlation at the grain's diameter, times k³), so a free parcel
  /// settles like a free grain. k³ fewer elements at a k times longer step. 1: grains. Off in
  /// every preset; its error is measured (`fracopt bench fidelity`, docs/simulation.md).
  double coarse_grain = 1.0;
  double steady_tolerance = 0.01;
  double steady_window_s = 0.25;
};

/// @brief The preset's knobs, with the design's `numerics` overrides (fluid model, cell size,
/// time steps) applied.
Fidelity make_fidelity(const design::Design& design, design::FidelityPreset preset);

/// @brief make_fidelity with the design's own preset.
Fidelity make_fidelity(const design::Design& design);

/// @brief Every knob, by name, for the summary JSON and the results file.
nlohmann::json to_json(const Fidelity& fidelity);

}  // namespace fracopt::sim
