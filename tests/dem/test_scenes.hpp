#pragma once
// Small scenes shared by the DEM tests: the paper's proppant (Table 1) in an open box.
#include "fracopt/dem/system.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"

namespace fracopt::dem::testing {

inline constexpr double kR = 2e-4;
inline constexpr double kRho = 2200;

inline double particle_mass() {
  return kRho * 4.0 / 3.0 * M_PI * kR * kR * kR;
}
inline double e_star_pp() {
  return 2.5e8 / (2 * (1 - 0.0625));
}
inline double e_star_pw() {
  return physics::effective_youngs(2.5e8, 0.25, 1.7584e10, 0.12);
}

/// Free space: a 1 cm box with every face open, no gravity, no rolling, no adhesion.
inline Params free_space(double dt) {
  Params p;
  p.box = {0.01, 0.01, 0.01};
  p.open.fill(true);
  p.gravity = {0, 0, 0};
  p.rolling = physics::RollingModel::kNone;
  p.dt = dt;
  return p;
}

inline ParticleInit at(double x, double y, double z, double vx = 0, double vy = 0, double vz = 0) {
  ParticleInit p;
  p.x = x;
  p.y = y;
  p.z = z;
  p.vx = vx;
  p.vy = vy;
  p.vz = vz;
  p.radius = kR;
  return p;
}

}  // namespace fracopt::dem::testing
