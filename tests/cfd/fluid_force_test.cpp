// The fluid force on a particle besides drag, three ways (`numerics.fluid_force`, docs/cfd.md):
// consistent V_p (−∇p + ∇·τ), pressure_gradient −V_p ∇p, paper_eq5 none.
//  - A neutrally buoyant grain in steady gap flow moves with the fluid at its position under
//    `consistent`; under `pressure_gradient` it runs ahead, pushed by V_p·12μū/w².
//  - A fixed packed plug carries the pressure drop across it: the fluid forces on its grains sum
//    to Δp·A under `consistent`, to about ε Δp·A (the drag alone) under `paper_eq5`.
// Still-fluid settling under each formulation is in settling_test.cpp.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/cfd/coupling.hpp"
#include "fracopt/physics/implicit_drag.hpp"

namespace fracopt::cfd {
namespace {

using physics::FluidForce;

constexpr double kMu = 0.02;  // [Pa s]

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// Clear-fluid slot of 60 × 20 mm at the paper's cells, run to its steady state: the implicit
// steps at a long dt converge to the discrete steady equations.
Fluid steady_slot(FluidModel model, double u_in, double dz = 0.001) {
  FluidParams fp;
  fp.model = model;
  fp.length = 0.06;
  fp.height = 0.02;
  fp.cell = {0.003, 0.002, dz};
  fp.viscosity = kMu;
  fp.inlet_y_min = 0.0;
  fp.inlet_y_max = fp.height;
  fp.inlet_velocity = u_in;
  Fluid fluid(fp);
  ExchangeFields none;
  for (int s = 0; s < 60; ++s) fluid.step(0.05, none);
  return fluid;
}

struct Drift {
  double fluid;     // fluid velocity at the grain, x [m/s]
  double grain;     // grain velocity at the end, x [m/s]
  double excess;    // k (v − u), the force that keeps the grain off the fluid [N]
  double gap_mean;  // sampled gap-mean ū at the grain, x [m/s]
};

// A grain with ρ_p = ρ_f released at rest, driven by drag, gravity and the fluid force of the
// formulation for 20 ms (≈ 45 drag relaxation times), one-way: the fluid is held steady.
Drift neutrally_buoyant(const Fluid& fluid, FluidForce model, double y, double z) {
  const double d = 4e-4, rho = fluid.params().density;
  Coupling coupling(fluid, {physics::DragLaw::kGidaspow, 0.35, rho, kMu, model});
  std::vector<double> x{0.02}, yy{y}, zz{z}, vx{0.0}, vy{0.0}, vz{0.0}, r{0.5 * d};
  const double m = rho * sphere_volume(0.5 * d);
  const double dt = 1e-5;
  ParticleTerms terms;
  for (int s = 0; s < 2000; ++s) {
    coupling.particle_terms(fluid, {x, yy, zz, vx, vy, vz, r}, terms);
    std::array<double*, 3> v{vx.data(), vy.data(), vz.data()};
    std::array<double*, 3> pos{x.data(), yy.data(), zz.data()};
    for (int a = 0; a < 3; ++a) {
      const double f = m * fluid.params().gravity[a] + terms.fluid_force[a][0];
      *v[a] =
          physics::implicit_drag_velocity(*v[a], terms.fluid_velocity[a][0], f, terms.k[0], m, dt);
      *pos[a] += *v[a] * dt;
    }
  }
  coupling.particle_terms(fluid, {x, yy, zz, vx, vy, vz, r}, terms);
  const double u = terms.fluid_velocity[0][0];
  return {u, vx[0], terms.k[0] * (vx[0] - u), fluid.sample(x[0], yy[0], zz[0]).velocity[0]};
}

// V_p·12μū/w²: what −V_p∇p alone pushes a grain with, the wall shear's share it misses.
double spurious_push(const Fluid& fluid, double gap_mean) {
  const double w = fluid.params().width;
  return sphere_volume(2e-4) * 12.0 * kMu * gap_mean / (w * w);
}

void record(const char* name, double value) {
  ::testing::Test::RecordProperty(name, std::to_string(value));
}

TEST(NeutrallyBuoyantGrain, FollowsTheGapFlowUnderConsistentForce) {
  const Fluid fluid = steady_slot(FluidModel::kDepthAveraged, 0.27);
  const double z_mid = fluid.params().z_min + 0.5 * fluid.params().width;
  // Mid-plane and half-way to a fracture face, in the core; and inside the side-wall layer
  // (0.5 mm from the floor, below the first cell centre: the near-wall factor ψ applies).
  for (const auto& [y, z] :
       {std::pair{0.01, z_mid}, std::pair{0.01, z_mid + 5e-4}, std::pair{5e-4, z_mid}}) {
    const Drift dr = neutrally_buoyant(fluid, FluidForce::kConsistent, y, z);
    EXPECT_LT(std::abs(dr.grain / dr.fluid - 1.0), 0.01) << "y " << y << " z " << z;
    EXPECT_GT(dr.fluid, 0.0);
  }
  const Drift mid = neutrally_buoyant(fluid, FluidForce::kConsistent, 0.01, z_mid);
  record("consistent_drift", mid.grain / mid.fluid - 1.0);
  EXPECT_NEAR(mid.fluid, 1.5 * mid.gap_mean, 1e-9);  // the parabola's peak
}

TEST(NeutrallyBuoyantGrain, RunsAheadUnderThePressureGradientAlone) {
  const Fluid fluid = steady_slot(FluidModel::kDepthAveraged, 0.27);
  const double z_mid = fluid.params().z_min + 0.5 * fluid.params().width;
  const Drift dr = neutrally_buoyant(fluid, FluidForce::kPressureGradient, 0.01, z_mid);
  const double push = spurious_push(fluid, dr.gap_mean);
  record("pressure_gradient_drift", dr.grain / dr.fluid - 1.0);
  record("excess_over_push", dr.excess / push);
  // Stokes: Δv/u = V_p 12μū/w² / (3πμd · 1.5ū) = (4/9)(d/w)² = 1.8 % at d/w = 0.2.
  EXPECT_GT(dr.grain / dr.fluid - 1.0, 0.012);
  EXPECT_NEAR(dr.excess / push, 1.0, 0.02);  // the core: ∇²ū = 0, the push is the wall shear's
  // At ū = 0.27 m/s, in submerged weights of a 2200 kg/m³ grain: the DESIGN.md §2 number.
  const double submerged = sphere_volume(2e-4) * 1200.0 * 9.81;
  EXPECT_NEAR(spurious_push(fluid, 0.27) / submerged, 1.38, 0.01);
}

// The resolved 3-D field (16 cells across w): μ∇²u of the Poiseuille profile balances ∇p.
TEST(NeutrallyBuoyantGrain, ThreeDResolvedFieldFollowsUnderConsistentForce) {
  const Fluid fluid = steady_slot(FluidModel::k3d, 0.1, 0.002 / 16);
  const double z_mid = fluid.params().z_min + 0.5 * fluid.params().width;
  for (const double z : {z_mid, z_mid + 5e-4}) {
    const Drift dr = neutrally_buoyant(fluid, FluidForce::kConsistent, 0.01, z);
    EXPECT_LT(std::abs(dr.grain / dr.fluid - 1.0), 0.01) << "z " << z;
  }
  const Drift pg = neutrally_buoyant(fluid, FluidForce::kPressureGradient, 0.01, z_mid);
  record("three_d_pressure_gradient_drift", pg.grain / pg.fluid - 1.0);
  // The resolved profile's gradient is 12μU/w² to 2 % (slot_flow_test).
  EXPECT_NEAR(pg.excess / spurious_push(fluid, 0.1), 1.0, 0.03);
}

struct PlugRun {
  double force_x;    // Σ over the grains of the fluid force, drag included [N]
  double dp_excess;  // pressure drop across the plug beyond the clear slot's [Pa]
  double area;       // cross-section H w [m²]
  double mean_eps;   // mean ε of the cells inside the plug [-]
};

// Mean dynamic pressure of column i.
double column_pressure(const Fluid& f, int i) {
  const Grid& g = f.grid();
  double s = 0.0;
  for (int j = 0; j < g.ny; ++j) s += f.dynamic_pressure()[g.index(i, j, 0)];
  return s / g.ny;
}

// A channel 60 × 10 mm, inlet over the whole left face, 0.02 m/s at 20 mPa·s; a plug of 0.4 mm
// grains held fixed on a simple cubic lattice (solid fraction 0.5) over x ∈ [21, 36] mm, all of
// y and z. Two-way: the fluid takes the grains' drag implicitly, run to steady state.
PlugRun fixed_plug(FluidForce model) {
  FluidParams fp;
  fp.length = 0.06;
  fp.height = 0.01;
  fp.viscosity = kMu;
  fp.inlet_y_min = 0.0;
  fp.inlet_y_max = fp.height;
  fp.inlet_velocity = 0.02;
  fp.gravity = {0.0, 0.0, 0.0};  // the drop along x only; gravity is the settling tests' part
  const double d = 4e-4, spacing = std::cbrt(sphere_volume(0.5 * d) / 0.5);
  std::vector<double> x, y, z;
  for (double px = 0.021 + 0.5 * spacing; px < 0.036; px += spacing) {
    for (double py = 0.5 * spacing; py < fp.height; py += spacing) {
      for (double pz = fp.z_min + 0.5 * spacing; pz < fp.z_min + fp.width; pz += spacing) {
        x.push_back(px);
        y.push_back(py);
        z.push_back(pz);
      }
    }
  }
  const std::vector<double> v(x.size(), 0.0), r(x.size(), 0.5 * d);
  const ParticleArrays p{x, y, z, v, v, v, r};
  const auto steady = [&](Fluid& f, const Coupling* c) {
    ExchangeFields fields;
    ParticleTerms terms;
    std::vector<double> eps;
    for (int s = 0; s < 80; ++s) {
      if (c) {
        c->void_fraction(p, eps);
        f.reset_void_fraction(eps);
        c->particle_terms(f, p, terms);
        c->exchange_fields(p, terms, fields);
      }
      f.step(0.05, fields);
    }
  };
  Fluid clear(fp);
  steady(clear, nullptr);
  Fluid fluid(fp);
  Coupling coupling(fluid, {physics::DragLaw::kGidaspow, 0.35, fp.density, kMu, model});
  steady(fluid, &coupling);
  ParticleTerms terms;
  coupling.particle_terms(fluid, p, terms);
  PlugRun out{0.0, 0.0, fp.height * fp.width, 0.0};
  for (std::size_t i = 0; i < x.size(); ++i) {
    out.force_x += terms.k[i] * terms.fluid_velocity[0][i] + terms.fluid_force[0][i];
  }
  // Stations 4 cells outside the plug on either side, in clear fluid.
  const int i_up = 3, i_down = 16;
  out.dp_excess = (column_pressure(fluid, i_up) - column_pressure(fluid, i_down)) -
                  (column_pressure(clear, i_up) - column_pressure(clear, i_down));
  const Grid& g = fluid.grid();
  int n = 0;
  for (int i = 8; i <= 10; ++i) {
    for (int j = 0; j < g.ny; ++j, ++n) out.mean_eps += fluid.void_fraction()[g.index(i, j, 0)];
  }
  out.mean_eps /= n;
  return out;
}

// Per slot volume in the plug the fluid balances −ε∂p/∂x = K ū + ε·12μū/w² (ū = U/ε, the
// interstitial speed; ε·12μū/w² = 12μU/w², the clear slot's friction). The grains' share:
//   paper_eq5          K ū                              = ε(−∂p/∂x) − 12μU/w²
//   pressure_gradient  K ū + (1 − ε)(−∂p/∂x)            = −∂p/∂x − 12μU/w²
//   consistent         K ū + (1 − ε)(−∂p/∂x − 12μū/w²)  = −∂p/∂x − 12μU/w² − (1 − ε)/ε·12μU/w²
// so over the plug −V_p∇p alone closes the budget against the excess drop Δp A exactly (to the
// face-versus-point difference of the drag), the consistent force falls short by the grains'
// share of the fracture faces' shear (Ergun's 150(1 − ε)²μU/(ε³d²) against (1 − ε)/ε·12μU/w²:
// 12ε²d²/(150(1 − ε)w²) ≈ 0.15 % here, the shear the faces take from the mixture), and the drag
// alone is the fluid fraction's share, about ε.
TEST(FixedPlug, CarriesThePressureDropAcrossIt) {
  const PlugRun pg = fixed_plug(FluidForce::kPressureGradient);
  const double pg_share = pg.force_x / (pg.dp_excess * pg.area);
  record("pressure_gradient_force_over_dp_area", pg_share);
  record("plug_mean_void_fraction", pg.mean_eps);
  EXPECT_GT(pg.dp_excess, 0.0);
  EXPECT_NEAR(pg_share, 1.0, 1e-3);

  const PlugRun c = fixed_plug(FluidForce::kConsistent);
  const double c_share = c.force_x / (c.dp_excess * c.area);
  record("consistent_force_over_dp_area", c_share);
  EXPECT_NEAR(c_share, 1.0, 0.01);
  EXPECT_LT(c_share, pg_share);  // the faces' shear on the mixture, taken through the grains

  // The drag alone: ε of the drop and a little more, the plug's ends (one kernel width, ε
  // between the interior's and 1) carrying their part with a larger ε.
  const PlugRun e5 = fixed_plug(FluidForce::kPaperEq5);
  const double e5_share = e5.force_x / (e5.dp_excess * e5.area);
  record("paper_eq5_force_over_dp_area", e5_share);
  EXPECT_GT(e5_share, e5.mean_eps);
  EXPECT_LT(e5_share, e5.mean_eps + 0.05);
}

}  // namespace
}  // namespace fracopt::cfd
