// A packed, viscous bank (60 mPa·s, ε ≈ 0.37) under through-flow at the paper's fluid step
// (3e-4 s): the fluid's drag relaxation time ρ ε / β ≈ 8 µs is 40× shorter than the step, so
// the explicit reaction diverges; the exchange coefficient on the momentum diagonal does not.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/cfd/coupling.hpp"

namespace fracopt::cfd {
namespace {

struct Bank {
  std::vector<double> x, y, z, vx, vy, vz, r;
  ParticleArrays arrays() const { return {x, y, z, vx, vy, vz, r}; }
};

// 15 × 15 particles of 0.4 mm per 3 × 2 × 2 mm cell in the lower half of the slot, held still by
// their contacts (velocity zero; the contacts take whatever the drag gives).
Bank packed_bank(const Grid& g) {
  Bank b;
  const int n = 15;
  const double ax = g.spacing[0] / n, ay = g.spacing[1] / n;
  for (int j = 0; j < (g.ny / 2) * n; ++j) {
    for (int i = 0; i < g.nx * n; ++i) {
      b.x.push_back((i + 0.5) * ax);
      b.y.push_back((j + 0.5) * ay);
      b.z.push_back(0.0);
      b.vx.push_back(0.0);
      b.vy.push_back(0.0);
      b.vz.push_back(0.0);
      b.r.push_back(2e-4);
    }
  }
  return b;
}

enum class Scheme { explicit_reaction, semi_implicit, momentum_corrected };

// Largest fluid speed over the run, or infinity once it is no longer finite.
double run_bank(Scheme scheme, int steps, double dt_f, double* eps_bank) {
  FluidParams fp;
  fp.length = 0.03;
  fp.height = 0.02;
  fp.viscosity = 0.06;
  fp.inlet_velocity = 0.02;
  Fluid fluid(fp);
  Coupling coupling(fluid, {physics::DragLaw::kGidaspow, 0.35, fp.density, fp.viscosity});
  const Bank bank = packed_bank(fluid.grid());
  const ParticleArrays p = bank.arrays();
  std::vector<double> eps;
  coupling.void_fraction(p, eps);
  fluid.reset_void_fraction(eps);
  *eps_bank = eps[fluid.grid().index(5, 2, 0)];
  ParticleTerms terms;
  ExchangeFields fields;
  std::vector<double> jx, jy, jz;
  double umax = 0.0;
  std::array<std::vector<double>, 3> correction;
  for (int s = 0; s < steps; ++s) {
    coupling.particle_terms(fluid, p, terms);
    if (scheme != Scheme::explicit_reaction) {
      coupling.exchange_fields(p, terms, fields);
      if (scheme == Scheme::momentum_corrected && s > 0) fields.force = correction;
    } else {
      // The particles' drag impulse over the step, k (u − v) dt with v = 0, returned explicitly.
      const std::size_t n = p.size();
      jx.resize(n);
      jy.resize(n);
      jz.resize(n);
      for (std::size_t i = 0; i < n; ++i) {
        jx[i] = terms.k[i] * terms.fluid_velocity[0][i] * dt_f;
        jy[i] = terms.k[i] * terms.fluid_velocity[1][i] * dt_f;
        jz[i] = 0.0;
      }
      fields.reset(fluid.grid().cells());
      coupling.spread_reaction(p, jx, jy, jz, dt_f, fields.force);
    }
    fluid.step(dt_f, fields);
    if (scheme == Scheme::momentum_corrected) {
      // The interval's drag impulses with the new fluid velocity, particles held (v = 0).
      coupling.particle_terms(fluid, p, terms);
      const std::size_t n = p.size();
      jx.assign(n, 0.0);
      jy.assign(n, 0.0);
      jz.assign(n, 0.0);
      for (std::size_t i = 0; i < n; ++i) {
        jx[i] = terms.k[i] * terms.fluid_velocity[0][i] * dt_f;
        jy[i] = terms.k[i] * terms.fluid_velocity[1][i] * dt_f;
      }
      coupling.momentum_correction(fluid, p, jx, jy, jz, dt_f, correction);
    }
    for (int a = 0; a < 2; ++a) {
      for (double u : fluid.cell_velocity(a)) {
        if (!std::isfinite(u)) return INFINITY;
        umax = std::max(umax, std::abs(u));
      }
    }
  }
  return umax;
}

TEST(Stability, ExplicitDragDivergesSemiImplicitStaysBounded) {
  double eps = 0.0;
  const double semi = run_bank(Scheme::semi_implicit, 200, 3e-4, &eps);
  EXPECT_NEAR(eps, 0.372, 0.01);
  const double expl = run_bank(Scheme::explicit_reaction, 200, 3e-4, &eps);
  ::testing::Test::RecordProperty("semi_implicit_max_speed", std::to_string(semi));
  ::testing::Test::RecordProperty("explicit_max_speed", std::to_string(expl));
  EXPECT_LT(semi, 10.0 * 0.02);  // bounded by a few inlet velocities
  EXPECT_GT(expl, 1e3);          // grown by orders of magnitude, or no longer finite
  const double corrected = run_bank(Scheme::momentum_corrected, 200, 3e-4, &eps);
  ::testing::Test::RecordProperty("momentum_corrected_max_speed", std::to_string(corrected));
  EXPECT_LT(corrected, 10.0 * 0.02);
}

}  // namespace
}  // namespace fracopt::cfd

namespace fracopt::cfd {
namespace {

// The explicit path itself is sound: below the drag relaxation time it is stable too.
TEST(Stability, ExplicitDragIsStableBelowTheRelaxationTime) {
  double eps = 0.0;
  const double expl = run_bank(Scheme::explicit_reaction, 200, 4e-6, &eps);
  EXPECT_LT(expl, 10.0 * 0.02);
}

}  // namespace
}  // namespace fracopt::cfd
