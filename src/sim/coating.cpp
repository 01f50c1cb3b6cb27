#include "fracopt/sim/coating.hpp"

#include <cmath>
#include <numbers>
#include <sstream>

#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/drag.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"

namespace fracopt::sim {
namespace {

std::string sig(double v) {
  std::ostringstream s;
  s.precision(3);
  s << v;
  return s.str();
}

}  // namespace

CoatingAdhesion coating_adhesion(const design::Design& d) {
  const auto& coat = d.proppant.coating;
  CoatingAdhesion a;
  // Two equal spheres of the largest radius give R*_max = r_max / 2 (eq (9)).
  a.r_star_max_m = 0.5 * d.proppant.largest_radius_m();
  const double e =
      physics::youngs_from_shear(d.proppant.shear_modulus_Pa, d.proppant.poisson_ratio);
  a.e_star_Pa = physics::effective_youngs(e, d.proppant.poisson_ratio, e, d.proppant.poisson_ratio);
  a.resting = coat.reference_overlap_m.rule.has_value();
  a.reference_overlap_m = a.resting ? physics::resting_reference_overlap(
                                          coat.max_adhesion_force_N, a.e_star_Pa, a.r_star_max_m)
                                    : coat.reference_overlap_m.value;
  a.k_Pa = physics::adhesion_k_from_max(coat.max_adhesion_force_N, a.r_star_max_m,
                                        a.reference_overlap_m);
  return a;
}

std::string BondCheck::describe() const {
  std::string s = "bond of two mean grains at full softening: pull-off " + sig(pull_off_N) +
                  " N = " + sig(pull_off_over_weight()) + " submerged grain weights (" +
                  sig(weight_N) + " N)";
  if (drag_N) {
    s += " = " + sig(*pull_off_over_drag()) + " x the drag on a grain at rest in the slurry (" +
         sig(*drag_N) + " N; Stokes " + sig(*stokes_drag_N) + " N)";
  } else {
    s += "; no slurry flow, no drag";
  }
  return s;
}

std::string FaceCheck::describe() const {
  std::string s = "face contact of a mean grain at full softening: rests at " + sig(rest_force_N) +
                  " N, pull-off " + sig(pull_off_N) + " N; slides beyond " + sig(sliding_cap_N) +
                  " N";
  if (sliding_slip_m_s) s += " (the Stokes drag of a " + sig(*sliding_slip_m_s) + " m/s slip)";
  if (rolling_cap_Nm > 0.0) {
    s += ", rolls beyond " + sig(rolling_cap_Nm) + " N m";
    if (rolling_slip_m_s)
      s += " (the Stokes drag's torque about the contact at a " + sig(*rolling_slip_m_s) +
           " m/s slip)";
  } else {
    s += ", rolls freely (no rolling resistance)";
  }
  return s;
}

BondCheck bond_check(const dem::Params& p, const design::Design& d, double fluid_density,
                     double viscosity, double slurry_velocity) {
  BondCheck b;
  const double radius = 0.5 * d.proppant.diameter_m;
  const double e_star = physics::effective_youngs(p.particle.youngs, p.particle.poisson,
                                                  p.particle.youngs, p.particle.poisson);
  b.pull_off_N = physics::adhesive_pull_off_force(p.adhesion.k, 0.5 * radius, e_star);
  const double g = std::hypot(p.gravity[0], p.gravity[1], p.gravity[2]);
  const double volume = 4.0 / 3.0 * std::numbers::pi * radius * radius * radius;
  b.weight_N = volume * (p.particle_density - fluid_density) * g;
  if (slurry_velocity > 0.0 && fluid_density > 0.0) {
    const physics::DragInput in{1.0, slurry_velocity, d.proppant.diameter_m, fluid_density,
                                viscosity};
    b.drag_N = physics::drag_coefficient(d.numerics.drag, in) * slurry_velocity;
    b.stokes_drag_N = 3.0 * std::numbers::pi * viscosity * d.proppant.diameter_m * slurry_velocity;
  }
  if (p.adhesion.wall) {
    // The engine's wall law: R* = R, the particle–wall E*, the area π (c δ − q δ²) with c, q =
    // R, 1/4 (the paper's) or 2R, 1 (sjkr's).
    const double e_wall = physics::effective_youngs(p.particle.youngs, p.particle.poisson,
                                                    p.wall.youngs, p.wall.poisson);
    const bool lens = p.adhesion.area == physics::AdhesionArea::kSjkrLens;
    const double c = lens ? 2.0 * radius : radius, q = lens ? 1.0 : 0.25;
    const double rest = physics::adhesive_rest_overlap(p.adhesion.k, radius, e_wall, c, q);
    FaceCheck f;
    f.rest_force_N = physics::hertz_elastic_force(e_wall, radius, rest);
    // The closed form takes the paper's c = R*; a larger c acts as a proportionally larger K.
    f.pull_off_N = physics::adhesive_pull_off_force(p.adhesion.k * c / radius, radius, e_wall);
    f.sliding_cap_N = p.pw.static_friction * f.rest_force_N;
    f.rolling_cap_Nm = p.rolling == physics::RollingModel::kNone
                           ? 0.0
                           : p.pw.rolling_friction * f.rest_force_N * radius;
    if (fluid_density > 0.0 && viscosity > 0.0) {
      const double stokes = 3.0 * std::numbers::pi * viscosity * d.proppant.diameter_m;
      f.sliding_slip_m_s = f.sliding_cap_N / stokes;
      f.rolling_slip_m_s = f.rolling_cap_Nm / (stokes * radius);
    }
    b.face = f;
  }
  return b;
}

}  // namespace fracopt::sim
