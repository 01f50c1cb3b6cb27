#pragma once
// A small bed for the sleeping tests: Table 1 grains filled into the lower part of a closed
// 8 × 6 × 2 mm box, settling in still water (Stokes drag and buoyancy through the coupling
// arrays), epsd2 rolling, the paper's 3 µs step. A raised flow can then be imposed over it.
#include <cmath>
#include <cstdint>
#include <numbers>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem::testing {

inline constexpr double kBedDt = 3e-6;
inline constexpr double kWaterViscosity = 1e-3;
inline constexpr double kWaterDensity = 1000.0;

inline Params bed_params(bool sleep, int threads = 1) {
  Params p;
  p.box = {0.008, 0.006, 0.002};
  p.rolling = physics::RollingModel::kEpsd2;
  p.dt = kBedDt;
  p.threads = threads;
  p.sleep.enabled = sleep;
  return p;
}

/// Stokes drag coefficient and buoyancy of every grain; u_f(y) = u_top · y / L_y along x.
inline void set_fluid(System& s, double u_top) {
  auto& pa = s.particles();
  const double ly = s.params().box[1];
  for (std::size_t i = 0; i < pa.size(); ++i) {
    const double r = pa.radius[i];
    pa.drag_k[i] = 6.0 * std::numbers::pi * kWaterViscosity * r;
    pa.fext_y[i] = kWaterDensity * 4.0 / 3.0 * std::numbers::pi * r * r * r * 9.81;
    pa.ufx[i] = u_top * pa.y[i] / ly;
  }
}

/// A bed of `n` grains filled with `seed` and settled for `settle_steps` in still water.
inline void settle_bed(System& s, std::size_t n, std::uint64_t seed, std::uint64_t settle_steps) {
  FillSpec f;
  f.count = n;
  f.lo = {0.0, 0.0, 0.0};
  f.hi = {s.params().box[0], 0.0045, s.params().box[2]};
  f.radius = 2e-4;
  f.seed = seed;
  s.fill_random(f);
  s.set_coupling(true);
  set_fluid(s, 0.0);
  s.run(settle_steps);
}

}  // namespace fracopt::dem::testing
