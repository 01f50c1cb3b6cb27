// The coupling's conservation properties: solid volume in the void fraction, drag momentum in
// the exchange fields and in the reaction, every fluid step, to round-off.
#include "fracopt/cfd/coupling.hpp"

#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/physics/implicit_drag.hpp"

#include "particle_cloud.hpp"

namespace fracopt::cfd {
namespace {

using fixtures::Cloud;
using fixtures::random_cloud;
using fixtures::small_slot;

class CouplingBothModels : public ::testing::TestWithParam<FluidModel> {};

TEST_P(CouplingBothModels, VoidFractionKeepsSolidVolumeAndReportsTheClamp) {
  const FluidParams fp = small_slot(GetParam());
  Fluid fluid(fp);
  Coupling coupling(fluid, {});
  const Cloud c = random_cloud(fp, 2000, 1);
  std::vector<double> eps;
  const VoidFractionStats st = coupling.void_fraction(c.arrays(), eps);
  EXPECT_EQ(st.clamped_cells, 0);
  double solid = 0.0;
  for (double e : eps) solid += (1.0 - e) * fluid.grid().cell_volume();
  EXPECT_NEAR(solid / st.solid_volume, 1.0, 1e-12);
  // Pile every particle into one corner: the floor acts and says so.
  Cloud dense = c;
  for (std::size_t i = 0; i < dense.x.size(); ++i) {
    dense.x[i] = 1e-4;
    dense.y[i] = 1e-4;
  }
  const VoidFractionStats sd = coupling.void_fraction(dense.arrays(), eps);
  EXPECT_GT(sd.clamped_cells, 0);
  EXPECT_LT(sd.min_raw, 0.35);
  for (double e : eps) EXPECT_GE(e, 0.35);
}

TEST_P(CouplingBothModels, ExchangeFieldsCarryEveryParticlesCoefficient) {
  const FluidParams fp = small_slot(GetParam());
  Fluid fluid(fp);
  Coupling coupling(fluid, {});
  const Cloud c = random_cloud(fp, 500, 2);
  std::vector<double> eps;
  coupling.void_fraction(c.arrays(), eps);
  fluid.reset_void_fraction(eps);
  ParticleTerms terms;
  coupling.particle_terms(fluid, c.arrays(), terms);
  ExchangeFields fields;
  coupling.exchange_fields(c.arrays(), terms, fields);
  const double vol = fluid.grid().cell_volume();
  double k_cells = 0.0, k_particles = 0.0, kv_cells = 0.0, kv_particles = 0.0, kv_scale = 0.0;
  for (std::size_t c0 = 0; c0 < fields.k.size(); ++c0) {
    k_cells += fields.k[c0] * vol;
    kv_cells += fields.kv[0][c0] * vol;
  }
  for (std::size_t i = 0; i < c.x.size(); ++i) {
    EXPECT_GT(terms.k[i], 0.0);
    k_particles += terms.k[i] * terms.shape[i];
    kv_particles += terms.k[i] * c.vx[i];
    kv_scale += std::abs(terms.k[i] * c.vx[i]);
  }
  EXPECT_NEAR(k_cells / k_particles, 1.0, 1e-12);
  EXPECT_NEAR(kv_cells, kv_particles, 1e-13 * kv_scale);
}

// The fluid loses exactly what the particles gain: reaction spreading and the fluid's own
// accounting of the force it applied, every step of a coupled run.
TEST_P(CouplingBothModels, DragMomentumBalancesEveryStep) {
  const FluidParams fp = small_slot(GetParam());
  Fluid fluid(fp);
  Coupling coupling(fluid, {});
  Cloud c = random_cloud(fp, 400, 3);
  const double dt_f = 3e-4;
  const int sub = 20;
  const double dt = dt_f / sub;
  const std::size_t n = c.x.size();
  ParticleTerms terms;
  ExchangeFields fields;
  std::vector<double> eps;
  std::array<std::vector<double>, 3> impulse;
  const int components = GetParam() == FluidModel::k3d ? 3 : 2;
  for (int step = 0; step < 20; ++step) {
    coupling.void_fraction(c.arrays(), eps);
    fluid.set_void_fraction(eps);
    coupling.particle_terms(fluid, c.arrays(), terms);
    for (auto& j : impulse) j.assign(n, 0.0);
    std::array<std::vector<double>*, 3> v{&c.vx, &c.vy, &c.vz};
    for (int q = 0; q < sub; ++q) {
      for (std::size_t i = 0; i < n; ++i) {
        const double m = 2200.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(c.r[i], 3);
        for (int a = 0; a < 3; ++a) {
          const double f = m * fp.gravity[a] + terms.fluid_force[a][i];
          const double v0 = (*v[a])[i];
          const double v1 =
              physics::implicit_drag_velocity(v0, terms.fluid_velocity[a][i], f, terms.k[i], m, dt);
          (*v[a])[i] = v1;
          impulse[a][i] += m * (v1 - v0) - f * dt;
        }
      }
    }
    fields.reset(fluid.grid().cells());
    coupling.spread_reaction(c.arrays(), impulse[0], impulse[1], impulse[2], dt_f, fields.force);
    const FluidStepReport rep = fluid.step(dt_f, fields);
    for (int a = 0; a < components; ++a) {
      double gained = 0.0, scale = 0.0;
      for (double j : impulse[a]) {
        gained += j;
        scale += std::abs(j);
      }
      double spread = 0.0;
      for (double f : fields.force[a]) spread += f * fluid.grid().cell_volume() * dt_f;
      EXPECT_NEAR(spread, -gained, 1e-13 * scale) << "step " << step << " axis " << a;
      EXPECT_NEAR(rep.explicit_impulse[a], -gained, 1e-13 * scale) << "step " << step;
    }
    // Volume-averaged continuity with the moving particles' ∂ε/∂t: the projection leaves no
    // residual beyond round-off of the inlet flux.
    const double inlet_flux = fp.inlet_velocity * fp.height * fp.width;
    EXPECT_LT(rep.max_divergence, 1e-10 * inlet_flux) << "step " << step;
    for (std::size_t i = 0; i < n; ++i) {
      c.x[i] += c.vx[i] * dt_f;
      c.y[i] += c.vy[i] * dt_f;
    }
  }
}

// The production scheme: K on the diagonal (stable in a bank) plus the deferred correction. After
// fluid step N the fluid's cumulative exchange minus step N's own implicit part equals minus the
// particles' cumulative drag impulse up to interval N − 1, to round-off.
TEST_P(CouplingBothModels, MomentumCorrectedSchemeConservesCumulatively) {
  const FluidParams fp = small_slot(GetParam());
  Fluid fluid(fp);
  Coupling coupling(fluid, {});
  Cloud c = random_cloud(fp, 400, 4);
  const double dt_f = 3e-4;
  const int sub = 20;
  const double dt = dt_f / sub;
  const std::size_t n = c.x.size();
  ParticleTerms terms;
  ExchangeFields fields;
  std::vector<double> eps;
  std::array<std::vector<double>, 3> impulse, correction;
  const int components = GetParam() == FluidModel::k3d ? 3 : 2;
  std::array<double, 3> fluid_total{}, particle_total{}, scale{};
  for (int step = 0; step < 20; ++step) {
    coupling.void_fraction(c.arrays(), eps);
    fluid.set_void_fraction(eps);
    coupling.particle_terms(fluid, c.arrays(), terms);
    coupling.exchange_fields(c.arrays(), terms, fields);
    if (step > 0) fields.force = correction;
    const FluidStepReport rep = fluid.step(dt_f, fields);
    for (int a = 0; a < components; ++a) {
      fluid_total[a] += rep.coupling_impulse[a];
      const double own = rep.coupling_impulse[a] - rep.explicit_impulse[a];
      EXPECT_NEAR(fluid_total[a] - own, -particle_total[a], 1e-12 * scale[a] + 1e-300)
          << "step " << step << " axis " << a;
    }
    coupling.particle_terms(fluid, c.arrays(), terms);
    for (auto& j : impulse) j.assign(n, 0.0);
    std::array<std::vector<double>*, 3> v{&c.vx, &c.vy, &c.vz};
    for (int q = 0; q < sub; ++q) {
      for (std::size_t i = 0; i < n; ++i) {
        const double m = 2200.0 * 4.0 / 3.0 * std::numbers::pi * std::pow(c.r[i], 3);
        for (int a = 0; a < 3; ++a) {
          const double f = m * fp.gravity[a] + terms.fluid_force[a][i];
          const double v0 = (*v[a])[i];
          const double v1 =
              physics::implicit_drag_velocity(v0, terms.fluid_velocity[a][i], f, terms.k[i], m, dt);
          (*v[a])[i] = v1;
          impulse[a][i] += m * (v1 - v0) - f * dt;
        }
      }
    }
    for (int a = 0; a < 3; ++a) {
      for (double j : impulse[a]) {
        particle_total[a] += j;
        scale[a] += std::abs(j);
      }
    }
    coupling.momentum_correction(fluid, c.arrays(), impulse[0], impulse[1], impulse[2], dt_f,
                                 correction);
    for (std::size_t i = 0; i < n; ++i) {
      c.x[i] += c.vx[i] * dt_f;
      c.y[i] += c.vy[i] * dt_f;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Models, CouplingBothModels,
                         ::testing::Values(FluidModel::kDepthAveraged, FluidModel::k3d),
                         [](const ::testing::TestParamInfo<FluidModel>& info) {
                           return info.param == FluidModel::k3d ? "ThreeD" : "DepthAveraged";
                         });

TEST(Coupling, DepthAveragedProfileHasTheGapMean) {
  FluidParams fp = small_slot(FluidModel::kDepthAveraged);
  Fluid fluid(fp);
  Coupling coupling(fluid, {});
  const int n = 100000;
  double mean = 0.0;
  for (int i = 0; i < n; ++i) {
    mean += coupling.profile_factor(fp.z_min + (i + 0.5) * fp.width / n) / n;
  }
  EXPECT_NEAR(mean, 1.0, 1e-8);
  EXPECT_DOUBLE_EQ(coupling.profile_factor(fp.z_min + 0.5 * fp.width), 1.5);
  EXPECT_DOUBLE_EQ(coupling.profile_factor(fp.z_min), 0.0);
}

TEST(Coupling, SampleSeesHydrostaticPressureGradient) {
  FluidParams fp = small_slot(FluidModel::k3d);
  fp.inlet_velocity = 0.0;
  Fluid fluid(fp);
  const FluidSample s = fluid.sample(0.01, 0.01, 0.0);
  EXPECT_NEAR(s.pressure_gradient[1], -fp.density * 9.81, 1e-9);
  EXPECT_NEAR(s.pressure_gradient[0], 0.0, 1e-9);
}

}  // namespace
}  // namespace fracopt::cfd
