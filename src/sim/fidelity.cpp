#include "fracopt/sim/fidelity.hpp"

namespace fracopt::sim {

namespace {

// Knob values per preset. `standard` keeps the paper's materials and runs at its DEM step
// (3e-6 s for Table 1, 0.93 of the Rayleigh time); `reference` resolves contacts three times
// finer; `screening` softens the contacts fourfold, which doubles the Rayleigh-limited step
// (T_R ∝ G^-1/2) and resolves the fastest contact with 4 steps (restitution about 10 % off,
// reports/stability). All three take the fluid step of 1e-4 s: the paper's 3e-4 s and
// screening's former 5e-4 s, on reference with nothing else changed, kept 5 % more of the
// injected grains in the slot and let 6 % fewer leave, on every seed of the calibration scene,
// while 1e-4 cost nothing there and 11 % on the paper window (docs/simulation.md).
Fidelity preset_knobs(design::FidelityPreset preset) {
  Fidelity f;
  f.preset = preset;
  switch (preset) {
    case design::FidelityPreset::kReference:
      f.rayleigh_fraction = 0.3;
      f.steps_per_contact = 20.0;
      f.cfd_dt_s = 1e-4;
      break;
    case design::FidelityPreset::kStandard:
      f.rayleigh_fraction = 0.93;
      f.steps_per_contact = 6.0;
      f.cfd_dt_s = 1e-4;
      break;
    case design::FidelityPreset::kScreening:
      f.stiffness_scale = 0.25;
      f.rayleigh_fraction = 0.93;
      f.steps_per_contact = 4.0;
      // A resting adhesive packing's floor is 4.45 steps (the explicit dashpot, docs/dem.md):
      // at 4 a settled bed under flow jittered at 0.4–1 mm/s median instead of µm/s and lost
      // twice to four times as many grains (reports/fidelity-levers/resting-bed).
      f.adhesive_steps_per_contact = 5.0;
      f.cfd_dt_s = 1e-4;
      break;
  }
  return f;
}

}  // namespace

Fidelity make_fidelity(const design::Design& design, design::FidelityPreset preset) {
  Fidelity f = preset_knobs(preset);
  const auto& n = design.numerics;
  if (n.fluid_model) f.fluid_model = *n.fluid_model;
  f.cell_m = n.cell_m;
  if (n.dem_dt_s) f.dem_dt_s = *n.dem_dt_s;
  if (n.cfd_dt_s) f.cfd_dt_s = *n.cfd_dt_s;
  if (n.coarse_grain) f.coarse_grain = *n.coarse_grain;
  if (n.contact_damping) f.contact_damping = *n.contact_damping;
  if (n.adhesive_steps_per_contact) f.adhesive_steps_per_contact = *n.adhesive_steps_per_contact;
  return f;
}

Fidelity make_fidelity(const design::Design& design) {
  return make_fidelity(design, design.numerics.fidelity);
}

nlohmann::json to_json(const Fidelity& f) {
  return {
      {"preset", design::to_string(f.preset)},
      {"fluid_model", design::to_string(f.fluid_model)},
      {"cell_m", f.cell_m},
      {"stiffness_scale", f.stiffness_scale},
      {"dem_dt_s", f.dem_dt_s},
      {"rayleigh_fraction", f.rayleigh_fraction},
      {"steps_per_contact", f.steps_per_contact},
      {"adhesive_steps_per_contact", f.adhesive_steps_per_contact},
      {"contact_damping", design::to_string(f.contact_damping)},
      {"impact_speed_factor", f.impact_speed_factor},
      {"cfd_dt_s", f.cfd_dt_s},
      {"steady_stop", f.steady_stop},
      {"steady_tolerance", f.steady_tolerance},
      {"steady_window_s", f.steady_window_s},
      {"sleeping", f.sleeping},
      {"coarse_grain", f.coarse_grain},
  };
}

}  // namespace fracopt::sim
