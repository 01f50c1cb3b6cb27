#pragma once
// A random cloud of particles in a small slot, for the coupling's tests.
#include <cstddef>
#include <random>
#include <vector>

#include "fracopt/cfd/coupling.hpp"

namespace fracopt::cfd::fixtures {

struct Cloud {
  std::vector<double> x, y, z, vx, vy, vz, r;
  std::vector<double> jx, jy, jz;  ///< a drag impulse per particle [N s]
  ParticleArrays arrays() const { return {x, y, z, vx, vy, vz, r}; }
};

/// n particles uniform in the slot, clear of the faces, with small random velocities and radii
/// 0.15–0.25 mm; their impulses come from a second stream, so the positions and velocities are
/// those of the seed alone.
inline Cloud random_cloud(const FluidParams& fp, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed), rng_j(seed + 1000u);
  std::uniform_real_distribution<double> ux(0.0, fp.length), uy(0.0, fp.height),
      uz(fp.z_min + 2e-4, fp.z_min + fp.width - 2e-4), uv(-0.01, 0.01), ur(1.5e-4, 2.5e-4),
      uj(-1e-9, 1e-9);
  Cloud c;
  for (std::size_t i = 0; i < n; ++i) {
    c.x.push_back(ux(rng));
    c.y.push_back(uy(rng));
    c.z.push_back(uz(rng));
    c.vx.push_back(uv(rng));
    c.vy.push_back(uv(rng));
    c.vz.push_back(uv(rng));
    c.r.push_back(ur(rng));
    c.jx.push_back(uj(rng_j));
    c.jy.push_back(uj(rng_j));
    c.jz.push_back(uj(rng_j));
  }
  return c;
}

/// A 30 × 20 mm slot of the default gap, 20 mPa·s, 0.05 m/s at the inlet.
inline FluidParams small_slot(FluidModel model) {
  FluidParams fp;
  fp.model = model;
  fp.length = 0.03;
  fp.height = 0.02;
  fp.viscosity = 0.02;
  fp.inlet_velocity = 0.05;
  return fp;
}

}  // namespace fracopt::cfd::fixtures
