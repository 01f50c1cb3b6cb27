// The table of every key of `fracopt.design/1` (design-schema.md), with its unit conversion to
// SI: one call per key, in the order `fracopt validate --describe` lists them.
#include <string>
#include <string_view>

#include "key_builder.hpp"

namespace fracopt::design::detail {
namespace {

using nlohmann::json;

#define FRACOPT_ACC(member) \
  [](auto& d) -> auto& {    \
    return d.member;        \
  }

void add_model_keys(KeyBuilder& b) {
  b.string("/schema", kRequired, "format version; exactly \"fracopt.design/1\"",
           FRACOPT_ACC(schema));
  b.string("/name", kRequired, "design name, used in results and reports", FRACOPT_ACC(name),
           "[A-Za-z0-9._-]+");
  b.string("/description", "", "free text", FRACOPT_ACC(description));

  // The model-scale slot.
  b.number("/slot/length_mm", 300, gt(0), kMm, "slot length along the flow (x)",
           FRACOPT_ACC(slot.length_m));
  b.number("/slot/height_mm", 60, gt(0), kMm, "slot height (y, against gravity)",
           FRACOPT_ACC(slot.height_m));
  b.number("/slot/width_mm", 2, gt(0), kMm, "slot width across the fracture (z)",
           FRACOPT_ACC(slot.width_m));

  // Fluid.
  b.number("/fluid/viscosity_mPa_s", kRequired, gt(0), kMPaS, "fracturing-fluid dynamic viscosity",
           FRACOPT_ACC(fluid.viscosity_Pa_s));
  b.number("/fluid/density_kg_m3", 1000, gt(0), kKgM3, "fracturing-fluid density",
           FRACOPT_ACC(fluid.density_kg_m3));

  // Proppant.
  b.number("/proppant/diameter_mm", 0.4, gt(0), kMm,
           "mean particle diameter; must be below the slot width",
           FRACOPT_ACC(proppant.diameter_m));
  b.number("/proppant/density_kg_m3", 2200, gt(0), kKgM3, "particle (grain) density",
           FRACOPT_ACC(proppant.density_kg_m3));
  b.number("/proppant/shear_modulus_MPa", 100, gt(0), kMPa, "particle shear modulus G",
           FRACOPT_ACC(proppant.shear_modulus_Pa));
  b.number("/proppant/poisson_ratio", 0.25, closed_open(0, 0.5), kNone, "particle Poisson ratio",
           FRACOPT_ACC(proppant.poisson_ratio));
  b.number("/proppant/size_spread", 0.0, closed_open(0, 1), kNone,
           "relative standard deviation of the diameter (0: monodisperse)",
           FRACOPT_ACC(proppant.size_spread));
  b.boolean("/proppant/coating/enabled", true,
            "coated (adhesive) proppant; false: the conventional-sand control",
            FRACOPT_ACC(proppant.coating.enabled));
  b.number("/proppant/coating/max_adhesion_force_N", 1.0e-5, ge(0), kN,
           "F_vis,max of eq (9): adhesion at the reference overlap and full softening",
           FRACOPT_ACC(proppant.coating.max_adhesion_force_N));
  b.number_or_name<ReferenceOverlapRule>(
      "/proppant/coating/reference_overlap_um", "resting", gt(0), kUm,
      "delta_n,max of eq (9), the overlap at which K is defined (below the diameter); "
      "\"resting\": the adhesive equilibrium overlap, so F_vis,max is the adhesion at rest "
      "(docs/dem.md)",
      FRACOPT_ACC(proppant.coating.reference_overlap_m));
  b.boolean("/proppant/coating/wall_adhesion", false, "coating also sticks to the fracture walls",
            FRACOPT_ACC(proppant.coating.wall_adhesion));
  b.number("/proppant/coating/softening/a", 7.6118, unbounded(), kNone,
           "slope a of the penetration degree P(t) = a ln(t) + b (t in minutes)",
           FRACOPT_ACC(proppant.coating.softening.a));
  b.number("/proppant/coating/softening/b", 22.435, unbounded(), kNone,
           "intercept b of P(t) = a ln(t) + b", FRACOPT_ACC(proppant.coating.softening.b));
  b.number("/proppant/coating/softening/saturation_min", 10, gt(0), kMin,
           "softening time after which P stays at P_max = P(saturation_min)",
           FRACOPT_ACC(proppant.coating.softening.saturation_min));
  b.number_or_name<TimeScaleRule>(
      "/proppant/coating/softening/time_scale", "auto", gt(0), kMinPerS,
      "softening minutes one model second stands for; \"similarity\": the stage's "
      "model-to-field time ratio / 60 (needs /stage); \"auto\": similarity with a /stage, "
      "else 2, the paper's calibration (docs/field-mapping.md)",
      FRACOPT_ACC(proppant.coating.softening.time_scale));
  b.number_or_name<InletAgeRule>(
      "/proppant/coating/softening/age_at_inlet_min", 0, ge(0), kMin,
      "softening already done when a particle enters the slot; \"wellbore_transit\": the "
      "slurry's transit down the stage's casing at the pump rate (needs /stage)",
      FRACOPT_ACC(proppant.coating.softening.age_at_inlet_min));

  // Fracture walls.
  b.number("/wall/shear_modulus_MPa", 7850, gt(0), kMPa, "wall shear modulus G",
           FRACOPT_ACC(wall.shear_modulus_Pa));
  b.number("/wall/poisson_ratio", 0.12, closed_open(0, 0.5), kNone, "wall Poisson ratio",
           FRACOPT_ACC(wall.poisson_ratio));

  // Contact coefficients (Table 1).
  struct PairDefaults {
    const char* name;
    double e, mu_s, mu_r;
  };
  for (auto [which, e, mu_s, mu_r] : {PairDefaults{"particle_particle", 0.3, 0.5, 0.1},
                                      PairDefaults{"particle_wall", 0.24, 0.194, 0.005}}) {
    const std::string base = std::string("/contact/") + which;
    const bool pp = std::string_view(which) == "particle_particle";
    auto pair = [pp](auto& d) -> auto& {
      return pp ? d.contact.particle_particle : d.contact.particle_wall;
    };
    b.number(
        base + "/restitution", e, open_closed(0, 1), kNone,
        "coefficient of restitution", [pair](auto& d) -> auto& { return pair(d).restitution; });
    b.number(
        base + "/static_friction", mu_s, ge(0), kNone,
        "Coulomb friction coefficient", [pair](auto& d) -> auto& {
          return pair(d).static_friction;
        });
    b.number(
        base + "/rolling_friction", mu_r, ge(0), kNone,
        "rolling friction coefficient", [pair](auto& d) -> auto& {
          return pair(d).rolling_friction;
        });
  }
  b.name<RollingModel>("/contact/rolling_model", "cdt",
                       "rolling resistance: constant directional torque, elastic-plastic "
                       "spring-dashpot, or none",
                       FRACOPT_ACC(contact.rolling_model));

  // Injection.
  b.number("/injection/velocity_m_s", kRequired, ge(0), kMPerS,
           "slurry velocity at the inlet (0: still fluid); design variable",
           FRACOPT_ACC(injection.velocity_m_s));
  b.number("/injection/concentration", kRequired, closed_open(0, 0.5), kNone,
           "particle volume / slurry volume (0: clean fluid); design variable",
           FRACOPT_ACC(injection.concentration));
  b.number("/injection/inlet/y_min_mm", 0, ge(0), kMm, "bottom of the inlet span",
           FRACOPT_ACC(injection.inlet.y_min_m));
  b.number("/injection/inlet/y_max_mm", 60, gt(0), kMm,
           "top of the inlet span; at most the slot height", FRACOPT_ACC(injection.inlet.y_max_m));
  b.name<ScheduleMode>("/injection/schedule/mode", "pulsed",
                       "sand-laden pulses separated by clean-fluid gaps, or continuous",
                       FRACOPT_ACC(injection.schedule.mode));
  b.number("/injection/schedule/pulse_s", 0.5, gt(0), kS,
           "length of a sand-laden pulse (pulsed only)", FRACOPT_ACC(injection.schedule.pulse_s));
  b.number("/injection/schedule/gap_s", 0.5, gt(0), kS,
           "clean-fluid gap between pulses (pulsed only); design variable",
           FRACOPT_ACC(injection.schedule.gap_s));
  b.number("/injection/schedule/duration_s", kRequired, gt(0), kS,
           "model time of the injection schedule (pulses and gaps end here)",
           FRACOPT_ACC(injection.schedule.duration_s));
  b.name<StopRule>("/injection/schedule/stop", "settle_after",
                   "run end: settle_after_s after the last sand-laden pulse, or at duration_s",
                   FRACOPT_ACC(injection.schedule.stop));
  b.number("/injection/schedule/settle_after_s", 1.0, ge(0), kS,
           "clean-fluid time simulated after the last sand-laden pulse (stop settle_after)",
           FRACOPT_ACC(injection.schedule.settle_after_s));

  // Initial particles.
  b.integer("/initial/fill/count", 0, closed(0, kIntMax),
            "particles placed at t = 0 (random, non-overlapping, at rest, seeded)",
            FRACOPT_ACC(initial.fill.count));
  b.numbers("/initial/fill/x_mm", json::array({0, 300}), 2, ge(0), kMm,
            "[lo, hi] x range of the fill, inside the slot", FRACOPT_ACC(initial.fill.x_m));
  b.numbers("/initial/fill/y_mm", json::array({30, 60}), 2, ge(0), kMm,
            "[lo, hi] y range of the fill, inside the slot", FRACOPT_ACC(initial.fill.y_m));
  b.number("/initial/age_s", 0, ge(0), kS, "wetted age of the initial particles",
           FRACOPT_ACC(initial.age_s));

  // Output.
  b.number("/output/snapshot_interval_s", 0.5, gt(0), kS,
           "model time between particle and fluid snapshots",
           FRACOPT_ACC(output.snapshot_interval_s));
  b.number("/output/series_interval_s", 0.05, gt(0), kS,
           "model time between rows of the time series", FRACOPT_ACC(output.series_interval_s));
  b.boolean("/output/fluid_snapshots", true, "store the fluid in snapshots",
            FRACOPT_ACC(output.fluid_snapshots));

  // Sandbank.
  b.number("/bank/packed_solid_fraction", 0.6, open_closed(0, 0.7405), kNone,
           "phi_pack of eq (15): solid fraction of a packed bed (0.7405: densest spheres)",
           FRACOPT_ACC(bank.packed_solid_fraction));
  b.name<SettleRule>("/bank/settle_rule", "displacement",
                     "settled: moved less than settle_displacement_mm over settle_window_s, or "
                     "slower than settle_speed_mm_s for settle_dwell_s",
                     FRACOPT_ACC(bank.settle_rule));
  b.number("/bank/settle_displacement_mm", 0.2, gt(0), kMm,
           "displacement rule: a particle that moved less than this over settle_window_s is "
           "settled",
           FRACOPT_ACC(bank.settle_displacement_m));
  b.number("/bank/settle_window_s", 0.2, gt(0), kS, "displacement rule: the window",
           FRACOPT_ACC(bank.settle_window_s));
  b.number("/bank/settle_speed_mm_s", 1.0, gt(0), kMmPerS,
           "speed rule: a particle slower than this for settle_dwell_s is settled",
           FRACOPT_ACC(bank.settle_speed_m_s));
  b.number("/bank/settle_dwell_s", 0.05, ge(0), kS, "speed rule: dwell time below the settle speed",
           FRACOPT_ACC(bank.settle_dwell_s));
  b.name<BankOutline>("/bank/outline", "envelope",
                      "bank top whose volume is V_t: the envelope (a channel between pillars is "
                      "pore) or each column's own height",
                      FRACOPT_ACC(bank.outline));
  b.number("/bank/score_reference_height_mm", 0.5, ge(0), kMm,
           "h_ref of the pore score V_h / (V_t + V_ref), V_ref = slot length x width x h_ref",
           FRACOPT_ACC(bank.score_reference_height_m));
  b.optional_number("/bank/average_window_s", gt(0), kS,
                    "final window of the time-averaged C and pore score; null: one pulse period "
                    "(pulsed) or settle_after_s (continuous)",
                    FRACOPT_ACC(bank.average_window_s));

  // Numerics.
  b.name<FidelityPreset>("/numerics/fidelity", "standard", "preset of numerical knobs",
                         FRACOPT_ACC(numerics.fidelity));
  b.optional_name<FluidModel>(
      "/numerics/fluid_model",
      "gap-averaged, 3-D or no fluid (a dry granular scene); null: the preset's choice",
      FRACOPT_ACC(numerics.fluid_model));
  b.numbers("/numerics/cell_mm", json::array({3, 2, 1}), 3, gt(0), kMm,
            "fluid cell size x, y, z (z ignored when depth-averaged)",
            FRACOPT_ACC(numerics.cell_m));
  b.name<DragLaw>("/numerics/drag", "gidaspow",
                  "drag law: Gidaspow, its smooth Huilin-Gidaspow blend, or Di Felice",
                  FRACOPT_ACC(numerics.drag));
  b.name<FluidForce>(
      "/numerics/fluid_force", "consistent",
      "fluid force on a particle besides drag: V_p (-grad p + div tau), V_p (-grad p)"
      " alone, or none (the paper's eq (5), no buoyancy); see docs/cfd.md",
      FRACOPT_ACC(numerics.fluid_force));
  b.optional_number("/numerics/cfd_dt_s", gt(0), kS, "fluid time step; null: from stability limits",
                    FRACOPT_ACC(numerics.cfd_dt_s));
  b.optional_number("/numerics/dem_dt_s", gt(0), kS,
                    "particle time step; null: from the Rayleigh and Hertz contact times",
                    FRACOPT_ACC(numerics.dem_dt_s));
  b.optional_number("/numerics/coarse_grain", ge(1), kNone,
                    "parcels of k^3 grains, k grain diameters across (>= 1); null: grains. "
                    "A fidelity lever with its measured error: docs/simulation.md",
                    FRACOPT_ACC(numerics.coarse_grain));
  b.optional_name<ContactDamping>(
      "/numerics/contact_damping",
      "contact dashpots at the step's start velocities (explicit) or each grain's own velocity at "
      "its end (implicit: stable at any damping); null: the preset's. docs/dem.md",
      FRACOPT_ACC(numerics.contact_damping));
  b.optional_number("/numerics/adhesive_steps_per_contact", gt(0), kNone,
                    "DEM steps per resting adhesive contact time; null: the preset's. Below the "
                    "packing's stability floor a resting bank jitters: docs/dem.md",
                    FRACOPT_ACC(numerics.adhesive_steps_per_contact));
  b.integer("/numerics/seed", 1, closed(0, kSeedMax), "random seed of injection and fill",
            FRACOPT_ACC(numerics.seed));
  b.integer("/numerics/threads", 0, closed(0, 4096), "OpenMP threads; 0: all cores",
            FRACOPT_ACC(numerics.threads));
}

// Design-variable rules, shared by the injection keys, /optimization and /sweep.
struct VariableRule {
  DesignVariable v;
  Range range;
  Unit unit;
};
const VariableRule kVariableRules[] = {
    {DesignVariable::kVelocity, ge(0), {"m/s", 1, 1}},
    {DesignVariable::kViscosity, gt(0), {"mPa s", 1, 1}},
    {DesignVariable::kConcentration, closed_open(0, 0.5), kNone},
    {DesignVariable::kGap, gt(0), {"s", 1, 1}},
};

void add_optimization_keys(KeyBuilder& b) {
  b.section("/optimization");
  b.name<Objective>("/optimization/objective", "max_pore_volume_ratio", "what is maximised",
                    FRACOPT_ACC(optimization->objective));
  for (const auto& r : kVariableRules) {
    const DesignVariable v = r.v;
    b.numbers(
        "/optimization/variables/" + std::string(to_string(v)), nullptr, 2, r.range, r.unit,
        "[lo, hi] search bounds of this variable, lo < hi; absent: held fixed",
        [v](auto& d) -> auto& { return d.optimization->variables[v]; });
  }
  b.number("/optimization/constraints/min_placed_fraction", 0.0, closed(0, 1), kNone,
           "least settled / injected particle volume an accepted design places",
           FRACOPT_ACC(optimization->min_placed_fraction));
  b.choice("/optimization/algorithm", "auto",
           {"auto", "surrogate", "multi_fidelity", "GN_DIRECT", "GN_DIRECT_L", "GN_DIRECT_L_RAND",
            "GN_CRS2_LM", "GN_ISRES", "GN_ESCH", "GN_MLSL_LDS", "LN_BOBYQA", "LN_COBYLA",
            "LN_SBPLX", "LN_NELDERMEAD", "LN_NEWUOA_BOUND", "LN_PRAXIS"},
           "search algorithm: auto, a surrogate (Gaussian process), multi_fidelity "
           "(co-kriging over the first two ladder levels), or an NLopt name",
           FRACOPT_ACC(optimization->algorithm));
  b.integer("/optimization/max_evaluations", 60, closed(1, kIntMax),
            "simulations the search may spend (replicas count once each); multi_fidelity: "
            "its cost in evaluations at the second ladder level",
            FRACOPT_ACC(optimization->max_evaluations));
  b.integer("/optimization/replicas", 1, closed(1, 1000),
            "seeds per design point (DEM results are noisy)", FRACOPT_ACC(optimization->replicas));
  b.names<FidelityPreset>("/optimization/ladder", json::array({"screening", "standard"}),
                          "fidelity presets: screen with the first, confirm with the last "
                          "(multi_fidelity: screens with the first two)",
                          FRACOPT_ACC(optimization->ladder));
  // multi_fidelity's own options (optimize/options.hpp); refused with any other algorithm.
  b.numbers("/optimization/fidelity_costs", nullptr, 0, gt(0), kNone,
            "multi_fidelity: relative cost of one evaluation at each ladder level, one per "
            "level; absent: measured, each tier's mean wall time",
            FRACOPT_ACC(optimization->fidelity_costs));
  b.integer("/optimization/initial_high_points", 0, closed(0, kIntMax),
            "multi_fidelity: initial Latin-hypercube points at the second ladder level; 0: auto "
            "= max(variables + 1, 3), else >= 2",
            FRACOPT_ACC(optimization->initial_high_points));
  b.optional_number("/optimization/stop_ei_noise", ge(0), kNone,
                    "surrogate, multi_fidelity: stop when the expected improvement is below "
                    "this many times the fitted noise std-dev (multi_fidelity: the high tier's) "
                    "at three rounds in a row; 0: only the budget stops; null: 1 for "
                    "multi_fidelity, off for the surrogate",
                    FRACOPT_ACC(optimization->stop_ei_noise));
  b.integer("/optimization/batch_size", 1, closed(1, 1000),
            "surrogate, multi_fidelity: points proposed per round (kriging believer) and "
            "evaluated together, e.g. one per MPI rank; 1: one at a time; other algorithms: 1",
            FRACOPT_ACC(optimization->batch_size));
}

void add_sweep_keys(KeyBuilder& b) {
  b.section("/sweep");
  for (const auto& r : kVariableRules) {
    const DesignVariable v = r.v;
    b.numbers(
        "/sweep/vary/" + std::string(to_string(v)), nullptr, 0, r.range, r.unit,
        "values of this variable to run; absent: held fixed", [v](auto& d) -> auto& {
          return d.sweep->vary[v];
        });
  }
  b.integers("/sweep/seeds", json::array({1, 2}), closed(0, kSeedMax),
             "seeds (replicas) run at every point", FRACOPT_ACC(sweep->seeds));
}

// The field stage. What describes the well has no default: a default would silently put every
// stage into well X.
void add_stage_keys(KeyBuilder& b) {
  b.section("/stage");
  b.string("/stage/well", kRequired, "well name", FRACOPT_ACC(stage->well));
  b.integer("/stage/stage_number", 1, closed(1, 10000), "stage number along the lateral",
            FRACOPT_ACC(stage->stage_number));
  b.string("/stage/formation", "", "formation name", FRACOPT_ACC(stage->formation));
  b.number("/stage/measured_depth_m", kRequired, gt(0), kM,
           "measured depth of the stage (wellbore transit of the coating)",
           FRACOPT_ACC(stage->measured_depth_m));
  b.number("/stage/horizontal_length_m", kRequired, ge(0), kM,
           "length of the horizontal section; at most the measured depth",
           FRACOPT_ACC(stage->horizontal_length_m));
  b.number("/stage/casing_od_mm", kRequired, gt(0), kMm, "production casing outer diameter",
           FRACOPT_ACC(stage->casing_od_m));
  b.integer("/stage/clusters", kRequired, closed(1, 1000), "perforation clusters in the stage",
            FRACOPT_ACC(stage->clusters));
  b.integer("/stage/wings", 2, closed(1, 2), "fracture wings per cluster (1 or 2)",
            FRACOPT_ACC(stage->wings));
  b.number("/stage/fracture_height_m", kRequired, gt(0), kM, "field fracture height h_f",
           FRACOPT_ACC(stage->fracture_height_m));
  b.number("/stage/fracture_half_length_m", kRequired, gt(0), kM,
           "field fracture half-length (one wing)", FRACOPT_ACC(stage->fracture_half_length_m));
  b.number("/stage/fracture_width_mm", kRequired, gt(0), kMm,
           "field fracture width w_f; equal to the slot width (similarity)",
           FRACOPT_ACC(stage->fracture_width_m));
  b.name<TimeScaling>("/stage/time_scaling", "length",
                      "model-to-field time ratio from the length or the height ratio",
                      FRACOPT_ACC(stage->time_scaling));
  b.numbers("/stage/pump_rate_limits_m3_min", json::array({3, 14}), 2, gt(0), kM3PerMin,
            "[lo, hi] pump rates the surface equipment can hold",
            FRACOPT_ACC(stage->pump_rate_limits_m3_s));
  b.number("/stage/proppant_bulk_density_kg_m3", 1650, gt(0), kKgM3,
           "bulk (loose-packed) proppant density, for the sand ratio",
           FRACOPT_ACC(stage->proppant_bulk_density_kg_m3));
  b.number("/stage/stage_fluid_m3", kRequired, gt(0), kM3, "clean fluid planned for the stage",
           FRACOPT_ACC(stage->stage_fluid_m3));
  b.number("/stage/stage_proppant_t", kRequired, gt(0), kTonne,
           "proppant mass of continuous injection, the reference for savings",
           FRACOPT_ACC(stage->stage_proppant_kg));
  b.optional_number("/stage/reference_pump_rate_m3_min", gt(0), kM3PerMin,
                    "pump rate of the stage's own plan, for the pumping time the optimum saves or "
                    "spends against it; null: not given",
                    FRACOPT_ACC(stage->reference_pump_rate_m3_s));
}

#undef FRACOPT_ACC

}  // namespace

std::vector<Key> build_key_table() {
  std::vector<Key> table;
  KeyBuilder b(table);
  add_model_keys(b);
  add_optimization_keys(b);
  add_sweep_keys(b);
  add_stage_keys(b);
  return table;
}

}  // namespace fracopt::design::detail
