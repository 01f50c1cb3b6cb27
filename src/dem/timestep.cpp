#include "fracopt/dem/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "fracopt/physics/hertz_mindlin.hpp"

namespace fracopt::dem {

namespace {
constexpr double kAdhesiveCoordination = 6.0;
}  // namespace

TimeStepLimits choose_time_step(const Params& p, double r_min, double v_max,
                                double rayleigh_fraction, double steps_per_contact,
                                double adhesive_steps_per_contact) {
  namespace ph = fracopt::physics;
  const double g = p.particle.youngs / (2.0 * (1.0 + p.particle.poisson));
  const double t_r = ph::rayleigh_time(r_min, p.particle_density, g, p.particle.poisson);
  const double m = p.particle_density * 4.0 / 3.0 * std::numbers::pi * r_min * r_min * r_min;
  const double e_pp = ph::effective_youngs(p.particle.youngs, p.particle.poisson, p.particle.youngs,
                                           p.particle.poisson);
  const double e_pw =
      ph::effective_youngs(p.particle.youngs, p.particle.poisson, p.wall.youngs, p.wall.poisson);
  const double t_pp = ph::hertz_contact_time(e_pp, 0.5 * r_min, 0.5 * m, v_max);
  const double t_pw = ph::hertz_contact_time(e_pw, r_min, m, v_max);
  const double t_c = std::min(t_pp, t_pw);
  double t_adh = std::numeric_limits<double>::infinity();
  if (p.adhesion.enabled && p.adhesion.k > 0.0) {
    const bool lens = p.adhesion.area == ph::AdhesionArea::kSjkrLens;
    const double pi = std::numbers::pi;
    t_adh = ph::adhesive_contact_time(p.adhesion.k, lens ? pi * r_min : pi * 0.5 * r_min, 0.5 * m);
    if (p.adhesion.wall) {
      t_adh = std::min(
          t_adh, ph::adhesive_contact_time(p.adhesion.k, lens ? 2.0 * pi * r_min : pi * r_min, m));
    }
  }
  // A grain inside an adhesive cluster rests on several such springs at once: a packing of
  // coordination z has modes up to √z times the single contact's frequency (Gershgorin bound on
  // the stiffness matrix), so the resting-contact time is divided by √z for z = 6. Measured: at
  // screening's 4 steps per contact without the factor, a 2000-grain plug's grains jittered at a
  // median 0.27 m/s; with the step 2.5 times smaller, 0.046 m/s (docs/calibration.md).
  t_adh /= std::sqrt(kAdhesiveCoordination);
  // The impact and the resting adhesive contact may ask for different resolutions (issue 15,
  // lever 4b). With one count for both, min(t_c / n, t_adh / n) is min(t_c, t_adh) / n to the
  // last bit (a correctly rounded division by n > 0 keeps the order), so the presets' step is
  // the one they had before the second knob.
  const double n_adh =
      adhesive_steps_per_contact > 0.0 ? adhesive_steps_per_contact : steps_per_contact;
  const double t_contact = std::min(t_c / steps_per_contact, t_adh / n_adh);
  TimeStepLimits out{t_r, t_c, t_adh, std::min(rayleigh_fraction * t_r, t_contact), false};
  if (p.dt > 0) {
    out.chosen_s = p.dt;
    out.fixed = true;
  }
  return out;
}

}  // namespace fracopt::dem
