// Near-wall sampling: a grain resting on the floor sits inside the first fluid cell, below its
// centre, where the stencil alone would hand it the cell-centre velocity. The wall factor must
// recover the velocity a grid that resolves the floor layer gives at the grain's height.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/cfd/coupling.hpp"

namespace fracopt::cfd {
namespace {

FluidParams channel(FluidModel model, double cell_y) {
  FluidParams fp;
  fp.model = model;
  fp.length = 0.03;
  fp.height = 0.012;
  fp.viscosity = 0.02;
  fp.inlet_velocity = 0.1;
  fp.inlet_y_max = fp.height;
  fp.cell = {0.003, cell_y, 0.001};
  return fp;
}

Fluid steady(const FluidParams& fp) {
  Fluid f(fp);
  ExchangeFields none;
  for (int s = 0; s < 80; ++s) f.step(5e-3, none);
  return f;
}

// The gap-mean velocity along x at height y, mid-length, mid-gap.
double floor_velocity(const Fluid& f, const Coupling& c, double y) {
  const FluidParams& fp = f.params();
  const double z = fp.z_min + 0.5 * fp.width;
  return f.sample(0.5 * fp.length, y, z).velocity[0] * c.wall_factor(y, z);
}

TEST(NearWallSampling, DepthAveragedFloorGrainMatchesResolvedBrinkmanLayer) {
  const Fluid coarse = steady(channel(FluidModel::kDepthAveraged, 0.002));
  const Fluid fine = steady(channel(FluidModel::kDepthAveraged, 0.0001));
  const Coupling cc(coarse, {}), cf(fine, {});
  for (double y : {0.0002, 0.0005, 0.0008}) {
    const double resolved = floor_velocity(fine, cf, y);
    const double sampled = floor_velocity(coarse, cc, y);
    const double bare = coarse.sample(0.015, y, 0.0).velocity[0];
    EXPECT_NEAR(sampled / resolved, 1.0, 0.08) << "y = " << y;
    // Without the factor the grain would see the cell-centre velocity: far too fast.
    if (y < 0.0003) {
      EXPECT_GT(bare / resolved, 1.8) << "y = " << y;
    }
  }
  // From the first cell centre on the factor is 1; at the wall 0.
  EXPECT_DOUBLE_EQ(cc.wall_factor(0.001, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(cc.wall_factor(0.006, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(cc.wall_factor(0.0, 0.0), 0.0);
  EXPECT_NEAR(cc.wall_factor(0.012 - 0.0003, 0.0), cc.wall_factor(0.0003, 0.0), 1e-12);
}

TEST(NearWallSampling, ThreeDFacesAndFloorAreLinearToTheWall) {
  const Fluid f = steady(channel(FluidModel::k3d, 0.002));
  const Coupling c(f, {});
  const FluidParams& fp = f.params();
  // Cell centres in z sit at ±w/4; a grain touching a face (centre 0.2 mm from it) is at
  // 0.2 / 0.5 of the way from the face to the centre.
  EXPECT_NEAR(c.wall_factor(0.006, fp.z_min + 0.0002), 0.4, 1e-12);
  EXPECT_NEAR(c.wall_factor(0.006, fp.z_min + 0.0005), 1.0, 1e-12);
  EXPECT_NEAR(c.wall_factor(0.0002, fp.z_min + 0.0002), 0.2 * 0.4, 1e-12);
}

}  // namespace
}  // namespace fracopt::cfd
