#include "fracopt/sim/scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <omp.h>

#include "fracopt/dem/timestep.hpp"
#include "fracopt/design/errors.hpp"
#include "fracopt/field/softening_clock.hpp"
#include "fracopt/physics/adhesion.hpp"
#include "fracopt/sim/coating.hpp"

namespace fracopt::sim {

namespace {

double youngs_from_shear(double shear_modulus, double poisson) {
  return 2.0 * shear_modulus * (1.0 + poisson);
}

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

// Still-fluid scenes have no slurry velocity: contacts still need resolving for particles
// rearranging in the bank and the fill's first fall.
constexpr double kMinImpactSpeed_m_s = 0.1;

}  // namespace

double free_fall_speed(const std::array<double, 3>& gravity, double height) {
  const double g =
      std::sqrt(gravity[0] * gravity[0] + gravity[1] * gravity[1] + gravity[2] * gravity[2]);
  return std::sqrt(2.0 * g * height);
}

Scene make_scene(const design::Design& d, const Fidelity& f, std::uint64_t seed, int threads) {
  Scene s;
  s.name = d.name;
  s.fidelity = f;
  s.seed = seed;
  s.plan = plan_run(d, d.injection.velocity_m_s > 0.0 && d.injection.concentration > 0.0);
  s.duration_s = s.plan.end_s;

  // A discrete element is a parcel of k³ grains, k grain diameters across (Fidelity::coarse_grain).
  const double k = f.coarse_grain;
  const double grains_per_parcel = k * k * k;
  const double radius = 0.5 * k * d.proppant.diameter_m;
  const double r_max = k * d.proppant.largest_radius_m();
  if (!(k >= 1.0) || 2.0 * r_max >= d.slot.width_m)
    throw InputError("coarse_grain " + fmt(k) + ": must be >= 1 and make the largest parcel (" +
                     fmt(2e3 * r_max) + " mm) narrower than the slot (" +
                     fmt(d.slot.width_m * 1e3) + " mm)");
  const double r_min = radius * std::max(0.5, 1.0 - 3.0 * d.proppant.size_spread);
  if (k != 1.0)
    s.notes.push_back("coarse-grained: parcels of " + fmt(grains_per_parcel) + " grains, " +
                      fmt(2e3 * radius) +
                      " mm across, the drag of their grains (the bond line below is a grain's)");

  // --- particles, walls, contacts ---------------------------------------------------------
  dem::Params& p = s.dem;
  p.box = {d.slot.length_m, d.slot.height_m, d.slot.width_m};
  p.particle_density = d.proppant.density_kg_m3;
  p.particle = {
      youngs_from_shear(d.proppant.shear_modulus_Pa * f.stiffness_scale, d.proppant.poisson_ratio),
      d.proppant.poisson_ratio};
  p.wall = {youngs_from_shear(d.wall.shear_modulus_Pa * f.stiffness_scale, d.wall.poisson_ratio),
            d.wall.poisson_ratio};
  const auto& cpp = d.contact.particle_particle;
  const auto& cpw = d.contact.particle_wall;
  p.pp = {cpp.restitution, cpp.static_friction, cpp.rolling_friction};
  p.pw = {cpw.restitution, cpw.static_friction, cpw.rolling_friction};
  p.rolling = d.contact.rolling_model;
  p.max_radius = r_max;
  p.dt_radius = r_min;
  p.threads =
      threads > 0 ? threads : (d.numerics.threads > 0 ? d.numerics.threads : omp_get_max_threads());

  const auto& coat = d.proppant.coating;
  if (coat.enabled && coat.max_adhesion_force_N > 0.0) {
    p.adhesion.enabled = true;
    // K from F_vis,max at δ_n,max for the pair with the largest R* (eq (9)), from the design's
    // own materials; the fidelity's softer contacts keep the force at the adhesive equilibrium.
    const CoatingAdhesion adh = coating_adhesion(d);
    p.adhesion.k = adh.k_Pa * std::pow(f.stiffness_scale, 2.0 / 3.0);
    p.adhesion.wall = coat.wall_adhesion;
    p.adhesion.softening = true;
    const field::SofteningClock clock = field::softening_clock(d);
    p.adhesion.law = {coat.softening.a, coat.softening.b, coat.softening.saturation_min,
                      clock.time_scale_min_per_s, clock.age_at_inlet_min};
    s.notes.push_back("adhesion on: K = " + fmt(p.adhesion.k) +
                      " Pa from delta_n,max = " + fmt(adh.reference_overlap_m * 1e6) + " um (" +
                      (adh.resting ? "resting: the adhesive equilibrium of two of the largest "
                                     "grains at full softening"
                                   : "given") +
                      "); particle-wall adhesion " + (coat.wall_adhesion ? "on" : "off"));
    s.notes.push_back(clock.describe());
  } else {
    p.adhesion.enabled = false;
    s.notes.push_back(coat.enabled ? "adhesion off: max_adhesion_force_N is 0"
                                   : "adhesion off: uncoated proppant");
  }

  const bool flowing = d.injection.velocity_m_s > 0.0;
  p.open = {};
  p.open[static_cast<int>(dem::Face::kXMax)] = flowing;  // the outlet removes what leaves

  // Impact speed for the Hertz limit. Dry, a particle falling the slot's height hits at
  // √(2 g H); in fluid, particles settle at mm/s and the fastest impacts are slurry-borne, so
  // the bound is the fidelity's factor times the slurry velocity (docs/simulation.md).
  const bool dry = f.fluid_model == design::FluidModel::kNone;
  const double fall_speed = free_fall_speed(p.gravity, d.slot.height_m);
  p.dt_impact_speed =
      dry ? fall_speed
          : std::max(f.impact_speed_factor * d.injection.velocity_m_s, kMinImpactSpeed_m_s);
  if (f.dem_dt_s > 0.0) {
    p.dt = f.dem_dt_s;
  } else {
    const dem::TimeStepLimits lim =
        dem::choose_time_step(p, r_min, p.dt_impact_speed, f.rayleigh_fraction, f.steps_per_contact,
                              f.adhesive_steps_per_contact);
    p.dt = lim.chosen_s;
    const double n_adh = f.adhesive_steps();
    if (lim.adhesion_s / n_adh < lim.hertz_s / f.steps_per_contact &&
        lim.adhesion_s / n_adh < f.rayleigh_fraction * lim.rayleigh_s) {
      s.notes.push_back("dem step set by the coating: adhesive contact time " +
                        fmt(lim.adhesion_s) + " s is shorter than the impact's " +
                        fmt(lim.hertz_s) + " s");
    }
    if (f.adhesive_steps_per_contact > 0.0 && p.adhesion.enabled)
      s.notes.push_back("adhesive contact resolved with " + fmt(n_adh) +
                        " steps (the impact with " + fmt(f.steps_per_contact) + ")");
  }

  // Sleeping (docs/dem.md "Sleeping"): a tenth of the settle speed, a dwell of 20 contact
  // times as resolved (steps_per_contact steps each), the other thresholds dem::Sleep's (the
  // force thresholds scale with these two, the wake thresholds are dem::Sleep::hysteresis times
  // the sleep ones).
  p.implicit_damping = f.contact_damping == design::ContactDamping::kImplicit;
  if (p.implicit_damping) s.notes.push_back("contact damping implicit (docs/dem.md)");
  p.sleep.enabled = f.sleeping;
  p.sleep.speed = 0.1 * d.bank.settle_speed_m_s;
  p.sleep.dwell_s = 20.0 * f.steps_per_contact * p.dt;
  if (f.sleeping) s.notes.push_back("sleeping on: dwell " + fmt(p.sleep.dwell_s) + " s");

  // --- injection and initial fill ------------------------------------------------------------
  const auto& inj = d.injection;
  if (inj.velocity_m_s > 0.0 && inj.concentration > 0.0) {
    dem::InjectorSpec is;
    is.pulsed = inj.schedule.mode == design::ScheduleMode::kPulsed;
    is.pulse_s = inj.schedule.pulse_s;
    is.gap_s = inj.schedule.gap_s;
    is.duration_s = inj.schedule.duration_s;
    is.y_min = inj.inlet.y_min_m;
    is.y_max = inj.inlet.y_max_m;
    is.velocity = inj.velocity_m_s;
    is.concentration = inj.concentration;
    is.radius = radius;
    is.size_spread = d.proppant.size_spread;
    is.seed = seed;
    s.injector = is;
  }
  if (d.initial.fill.count > 0) {
    dem::FillSpec fs;
    // The fill's volume, in parcels (at least one).
    fs.count = static_cast<std::size_t>(
        std::max(1.0, std::round(static_cast<double>(d.initial.fill.count) / grains_per_parcel)));
    fs.lo = {d.initial.fill.x_m[0], d.initial.fill.y_m[0], 0.0};
    fs.hi = {d.initial.fill.x_m[1], d.initial.fill.y_m[1], d.slot.width_m};
    fs.radius = radius;
    fs.size_spread = d.proppant.size_spread;
    fs.age_s = d.initial.age_s;
    fs.seed = seed ^ 0x9e3779b97f4a7c15ull;
    s.fill = fs;
  }

  // --- fluid ---------------------------------------------------------------------------------
  if (f.fluid_model == design::FluidModel::kNone) {
    s.fluid_role = FluidRole::kNone;
    s.notes.push_back("fluid off: dry granular scene");
  } else if (!flowing) {
    s.fluid_role = FluidRole::kStill;
    s.notes.push_back(d.numerics.fluid_force == design::FluidForce::kPaperEq5
                          ? "fluid still: drag in quiescent fluid, no buoyancy (fluid_force "
                            "paper_eq5), no fluid solve"
                          : "fluid still: drag and buoyancy in quiescent fluid, no fluid solve");
  } else {
    s.fluid_role = FluidRole::kSolved;
  }
  cfd::FluidParams& fp = s.fluid;
  fp.model = f.fluid_model;
  fp.length = d.slot.length_m;
  fp.height = d.slot.height_m;
  fp.width = d.slot.width_m;
  fp.cell = f.cell_m;
  fp.z_min = 0.0;  // the DEM box spans z ∈ [0, w]
  fp.viscosity = d.fluid.viscosity_Pa_s;
  fp.density = d.fluid.density_kg_m3;
  fp.inlet_y_min = inj.inlet.y_min_m;
  fp.inlet_y_max = inj.inlet.y_max_m;
  fp.inlet_velocity = inj.velocity_m_s;
  fp.gravity = p.gravity;
  s.coupling.drag = d.numerics.drag;
  s.coupling.fluid_force = d.numerics.fluid_force;
  s.coupling.fluid_density = d.fluid.density_kg_m3;
  s.coupling.viscosity = d.fluid.viscosity_Pa_s;
  s.coupling.threads = s.dem.threads;
  s.coupling.coarse_grain = k;

  // Whole DEM steps per fluid step.
  s.substeps =
      std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(f.cfd_dt_s / p.dt)));
  s.cfd_dt_s = static_cast<double>(s.substeps) * p.dt;

  if (p.adhesion.enabled) {
    const bool wet = s.fluid_role != FluidRole::kNone;
    s.bond = bond_check(p, d, wet ? d.fluid.density_kg_m3 : 0.0, d.fluid.viscosity_Pa_s,
                        s.fluid_role == FluidRole::kSolved ? inj.velocity_m_s : 0.0);
    s.notes.push_back(s.bond->describe());
    if (s.bond->face) s.notes.push_back(s.bond->face->describe());
  }

  // --- observation ---------------------------------------------------------------------------
  s.columns.x0_m = 0.0;
  s.columns.dx_m = f.cell_m[0];
  s.columns.nx = static_cast<std::size_t>(std::max(1.0, std::round(d.slot.length_m / f.cell_m[0])));
  s.columns.dx_m = d.slot.length_m / static_cast<double>(s.columns.nx);
  s.columns.floor_y_m = 0.0;
  s.columns.width_m = d.slot.width_m;
  s.bank.packed_solid_fraction = d.bank.packed_solid_fraction;
  s.bank.particle_diameter_m = d.proppant.diameter_m;
  s.bank.outline = d.bank.outline;
  // V_ref of the pore score: the slot's length and width times h_ref (docs/metrics.md).
  s.bank.reference_volume_m3 = d.slot.length_m * d.slot.width_m * d.bank.score_reference_height_m;
  s.settle.rule = d.bank.settle_rule;
  s.settle.speed_m_s = d.bank.settle_speed_m_s;
  s.settle.dwell_s = d.bank.settle_dwell_s;
  s.settle.displacement_m = d.bank.settle_displacement_m;
  s.settle.window_s = d.bank.settle_window_s;
  s.series_interval_s = d.output.series_interval_s;
  s.snapshot_interval_s = d.output.snapshot_interval_s;
  s.fluid_snapshots = d.output.fluid_snapshots && s.fluid_role == FluidRole::kSolved;
  return s;
}

}  // namespace fracopt::sim
