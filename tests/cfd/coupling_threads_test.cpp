// The coupling's passes on several threads: the same bits as on one, whatever the thread count,
// and for a single chunk the bits of a plain serial loop (what the coupling was before threads).
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/cfd/coupling.hpp"

#include "particle_cloud.hpp"

namespace fracopt::cfd {
namespace {

using fixtures::Cloud;
using fixtures::random_cloud;

/// Every field the coupling writes, in one vector, for comparison bit by bit.
std::vector<double> all_outputs(const FluidParams& fp, const Cloud& c, int threads) {
  Fluid fluid(fp);
  CouplingParams cp;
  cp.threads = threads;
  Coupling coupling(fluid, cp);
  std::vector<double> out, eps;
  const VoidFractionStats st = coupling.void_fraction(c.arrays(), eps);
  out.push_back(st.solid_volume);
  out.insert(out.end(), eps.begin(), eps.end());
  fluid.reset_void_fraction(eps);
  ParticleTerms terms;
  coupling.particle_terms(fluid, c.arrays(), terms);
  ExchangeFields fields;
  coupling.exchange_fields(c.arrays(), terms, fields);
  fluid.step(1e-4, fields);
  coupling.particle_terms(fluid, c.arrays(), terms);
  for (const auto* v : {&terms.k, &terms.shape, &terms.void_fraction, &terms.fluid_velocity[0],
                        &terms.fluid_velocity[1], &terms.fluid_force[0], &terms.fluid_force[1],
                        &fields.k, &fields.kv[0], &fields.kv[1], &fields.kv[2]})
    out.insert(out.end(), v->begin(), v->end());
  std::array<std::vector<double>, 3> force;
  coupling.spread_reaction(c.arrays(), c.jx, c.jy, c.jz, 1e-4, force);
  for (const auto& f : force) out.insert(out.end(), f.begin(), f.end());
  return out;
}

class CouplingThreads : public ::testing::TestWithParam<FluidModel> {};

TEST_P(CouplingThreads, SameBitsOnAnyNumberOfThreads) {
  const FluidParams fp = fixtures::small_slot(GetParam());
  // Three and a half chunks: the last one partial, more chunks than two threads.
  const Cloud c = random_cloud(fp, 7 * kCouplingChunk / 2, 3);
  const std::vector<double> one = all_outputs(fp, c, 1);
  for (int threads : {2, 3, 8}) {
    const std::vector<double> many = all_outputs(fp, c, threads);
    ASSERT_EQ(many.size(), one.size());
    std::size_t differ = 0;
    for (std::size_t i = 0; i < one.size(); ++i) differ += std::memcmp(&one[i], &many[i], 8) != 0;
    EXPECT_EQ(differ, 0u) << threads << " threads";
  }
}

// One chunk is a plain serial loop: the void fraction of a cloud smaller than a chunk equals,
// bit for bit, the sum in particle order; a cloud of several chunks agrees with it to round-off.
TEST_P(CouplingThreads, OneChunkIsTheSerialSumAndMoreAgreeToRoundOff) {
  const FluidParams fp = fixtures::small_slot(GetParam());
  for (const std::size_t n : {kCouplingChunk / 2, 3 * kCouplingChunk}) {
    const Cloud c = random_cloud(fp, n, 4);
    Fluid fluid(fp);
    CouplingParams cp;
    cp.threads = 2;
    Coupling coupling(fluid, cp);
    std::vector<double> eps;
    coupling.void_fraction(c.arrays(), eps);
    const Grid& g = fluid.grid();
    std::vector<double> solid(g.cells(), 0.0);
    for (std::size_t i = 0; i < n; ++i) {
      const double vp = 4.0 / 3.0 * std::numbers::pi * c.r[i] * c.r[i] * c.r[i];
      const Stencil st = trilinear_stencil(g, c.x[i], c.y[i], c.z[i]);
      for (int q = 0; q < st.size; ++q) solid[st.cell[q]] += st.weight[q] * vp;
    }
    for (int cell = 0; cell < g.cells(); ++cell) {
      const double serial = std::max(1.0 - solid[cell] * (1.0 / g.cell_volume()), 0.35);
      if (n <= kCouplingChunk)
        EXPECT_EQ(eps[cell], serial) << n << " particles, cell " << cell;
      else
        EXPECT_NEAR(eps[cell], serial, 1e-14) << n << " particles, cell " << cell;
    }
  }
}

INSTANTIATE_TEST_SUITE_P(BothModels, CouplingThreads,
                         ::testing::Values(FluidModel::kDepthAveraged, FluidModel::k3d));

}  // namespace
}  // namespace fracopt::cfd
