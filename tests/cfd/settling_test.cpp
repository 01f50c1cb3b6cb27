// A single particle settling in the still fluid of the slot, driven by the coupling and the
// semi-implicit particle update (no DEM): terminal velocity against Stokes / Schiller–Naumann
// with buoyancy, which here comes only from −V_p ∇p of the hydrostatic fluid. Every test runs the
// default fluid force, `consistent` (in still fluid ∇·τ = 0: the buoyancy alone); the last one
// compares the three formulations.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/cfd/coupling.hpp"
#include "fracopt/physics/implicit_drag.hpp"

namespace fracopt::cfd {
namespace {

constexpr double kG = 9.81;

// U from (ρp − ρf) V g = 3 π μ d U (1 + 0.15 Re^0.687), Re = ρf d U / μ, by bisection; without
// buoyancy (the paper's eq (5)) the weight is ρp V g.
double schiller_naumann_terminal(double d, double rho_p, double rho_f, double mu,
                                 bool buoyancy = true) {
  const double weight =
      (rho_p - (buoyancy ? rho_f : 0.0)) * std::numbers::pi * d * d * d / 6.0 * kG;
  double lo = 0.0, hi = weight / (3.0 * std::numbers::pi * mu * d);
  for (int it = 0; it < 200; ++it) {
    const double u = 0.5 * (lo + hi);
    const double re = rho_f * d * u / mu;
    const double drag = 3.0 * std::numbers::pi * mu * d * u * (1.0 + 0.15 * std::pow(re, 0.687));
    (drag > weight ? hi : lo) = u;
  }
  return 0.5 * (lo + hi);
}

struct SettlingResult {
  double velocity;         // final vy [m/s]
  double max_fluid_speed;  // largest induced |ū| in the slot [m/s]
};

SettlingResult settle(double d, double rho_p, double mu, double duration,
                      FluidModel model = FluidModel::kDepthAveraged,
                      physics::FluidForce force = physics::FluidForce::kConsistent) {
  FluidParams fp;
  fp.model = model;
  fp.length = 0.03;
  fp.height = 0.03;
  fp.viscosity = mu;
  fp.inlet_velocity = 0.0;
  Fluid fluid(fp);
  Coupling coupling(fluid, {physics::DragLaw::kGidaspow, 0.35, fp.density, mu, force});

  std::vector<double> x{0.015}, y{0.025}, z{0.0}, vx{0.0}, vy{0.0}, vz{0.0}, r{0.5 * d};
  const double m = rho_p * std::numbers::pi * d * d * d / 6.0;
  const double dt_f = 3e-4;
  const int sub = 100;
  const double dt = dt_f / sub;
  ParticleTerms terms;
  ExchangeFields fields;
  std::vector<double> eps;
  const int steps = static_cast<int>(duration / dt_f);
  for (int s = 0; s < steps; ++s) {
    const ParticleArrays p{x, y, z, vx, vy, vz, r};
    coupling.void_fraction(p, eps);
    fluid.set_void_fraction(eps);
    coupling.particle_terms(fluid, p, terms);
    coupling.exchange_fields(p, terms, fields);
    fluid.step(dt_f, fields);
    coupling.particle_terms(fluid, p, terms);
    std::array<double*, 3> v{vx.data(), vy.data(), vz.data()};
    std::array<double*, 3> pos{x.data(), y.data(), z.data()};
    for (int q = 0; q < sub; ++q) {
      for (int a = 0; a < 3; ++a) {
        const double f = m * fp.gravity[a] + terms.fluid_force[a][0];
        *v[a] = physics::implicit_drag_velocity(*v[a], terms.fluid_velocity[a][0], f, terms.k[0], m,
                                                dt);
        *pos[a] += *v[a] * dt;
      }
    }
  }
  double umax = 0.0;
  for (int a = 0; a < 2; ++a) {
    for (double u : fluid.cell_velocity(a)) umax = std::max(umax, std::abs(u));
  }
  return {vy[0], umax};
}

struct Case {
  double d, rho_p, mu, duration, re_lo, re_hi;
  FluidModel model = FluidModel::kDepthAveraged;
};

void check(const Case& c) {
  const double ref = schiller_naumann_terminal(c.d, c.rho_p, 1000.0, c.mu);
  const double re = 1000.0 * c.d * ref / c.mu;
  EXPECT_GT(re, c.re_lo);
  EXPECT_LT(re, c.re_hi);
  const SettlingResult res = settle(c.d, c.rho_p, c.mu, c.duration, c.model);
  ::testing::Test::RecordProperty("reference_mm_s", std::to_string(ref * 1e3));
  ::testing::Test::RecordProperty("simulated_mm_s", std::to_string(-res.velocity * 1e3));
  EXPECT_NEAR(-res.velocity / ref, 1.0, 0.03);
  EXPECT_LT(res.max_fluid_speed, 0.01 * ref);  // the slot's wall friction holds the fluid still
}

TEST(Settling, StokesRegimeSixtyMilliPascalSeconds) {
  EXPECT_NEAR(schiller_naumann_terminal(4e-4, 2200, 1000, 0.06), 1.73e-3, 0.01e-3);
  check({4e-4, 2200.0, 0.06, 0.01, 0.005, 0.02});
}

TEST(Settling, StokesRegimeThreeDModel) {
  check({4e-4, 2200.0, 0.06, 0.01, 0.005, 0.02, FluidModel::k3d});
}

TEST(Settling, ReynoldsPointOneTwentyMilliPascalSeconds) {
  EXPECT_NEAR(schiller_naumann_terminal(4e-4, 2200, 1000, 0.02), 5.07e-3, 0.01e-3);
  check({4e-4, 2200.0, 0.02, 0.02, 0.05, 0.2});
}

TEST(Settling, ReynoldsTenSandInThinFluid) {
  check({5e-4, 2650.0, 0.003, 0.1, 7.0, 13.0});
}

// In still fluid the consistent force is the buoyancy: `consistent` and `pressure_gradient`
// settle alike (the self-induced flow's ∇·τ is all that differs), and `paper_eq5`, without
// buoyancy, settles at the speed of the full weight (2200 / 1200 = 1.83× in Stokes flow).
TEST(Settling, EachFluidForceFormulationInStillFluid) {
  const double d = 4e-4, rho_p = 2200.0, mu = 0.06, duration = 0.01;
  const double consistent = -settle(d, rho_p, mu, duration).velocity;
  const double pressure = -settle(d, rho_p, mu, duration, FluidModel::kDepthAveraged,
                                  physics::FluidForce::kPressureGradient)
                               .velocity;
  const double eq5 =
      -settle(d, rho_p, mu, duration, FluidModel::kDepthAveraged, physics::FluidForce::kPaperEq5)
           .velocity;
  RecordProperty("consistent_mm_s", std::to_string(consistent * 1e3));
  RecordProperty("pressure_gradient_mm_s", std::to_string(pressure * 1e3));
  RecordProperty("paper_eq5_mm_s", std::to_string(eq5 * 1e3));
  EXPECT_NEAR(consistent / schiller_naumann_terminal(d, rho_p, 1000.0, mu), 1.0, 0.03);
  EXPECT_NEAR(pressure / consistent, 1.0, 1e-3);
  EXPECT_NEAR(eq5 / schiller_naumann_terminal(d, rho_p, 1000.0, mu, false), 1.0, 0.03);
}

}  // namespace
}  // namespace fracopt::cfd
