#include <cmath>

#include <gtest/gtest.h>

#include "fracopt/cfd/fluid.hpp"
#include "fracopt/design/errors.hpp"

namespace fracopt::cfd {
namespace {

FluidParams slot(FluidModel model, double mu, double u_in) {
  FluidParams p;
  p.model = model;
  p.viscosity = mu;
  p.inlet_velocity = u_in;
  return p;
}

void run_to_steady(Fluid& f, double dt, int steps) {
  ExchangeFields none;
  for (int s = 0; s < steps; ++s) f.step(dt, none);
}

// Inlet pressure: the first cell's pressure extrapolated half a cell upstream.
double inlet_pressure(const Fluid& f, int j, int k) {
  const Grid& g = f.grid();
  const auto p = f.dynamic_pressure();
  const double p0 = p[g.index(0, j, k)], p1 = p[g.index(1, j, k)];
  return p0 - 0.5 * (p1 - p0);
}

TEST(DepthAveragedSlot, PressureDropIsHeleShaw) {
  const double mu = 0.02, U = 0.1;
  FluidParams prm = slot(FluidModel::kDepthAveraged, mu, U);
  Fluid f(prm);
  run_to_steady(f, 5e-3, 60);
  const Grid& g = f.grid();
  const double w = prm.width, L = prm.length, H = prm.height;
  // Core of the slot, away from the side-wall (Brinkman) layers: dp/dx = −12 μ ū / w².
  const int jm = g.ny / 2;
  const auto p = f.dynamic_pressure();
  const int i0 = 20, i1 = 80;
  const double dpdx = (p[g.index(i1, jm, 0)] - p[g.index(i0, jm, 0)]) / ((i1 - i0) * g.spacing[0]);
  const double u_core = f.face_u(50, jm, 0);
  EXPECT_NEAR(-dpdx / (12.0 * mu * u_core / (w * w)), 1.0, 1e-3);
  // Whole slot at the paper's grid: 12 μ U L / w² (the side-wall layers are under-resolved
  // at 2 mm; they add +0.9 % here, +2.0 % when resolved, see the next test).
  const double hele_shaw = 12.0 * mu * U * L / (w * w);
  const double dp = inlet_pressure(f, jm, 0) - prm.outlet_pressure;
  RecordProperty("dp_over_hele_shaw", std::to_string(dp / hele_shaw));
  EXPECT_NEAR(dp / hele_shaw, 1.0, 0.01);
  EXPECT_NEAR(f.face_flux_x(g.nx), U, 1e-9 * U);
  (void)H;
}

// With the side-wall (Brinkman) layers resolved the drop converges to the exact gap-averaged
// solution, 12 μ U L / w² / (1 − tanh(κH/2)/(κH/2)), κ = √12 / w.
TEST(DepthAveragedSlot, ResolvedSideWallLayersMatchBrinkman) {
  const double mu = 0.02, U = 0.1;
  FluidParams prm = slot(FluidModel::kDepthAveraged, mu, U);
  prm.length = 0.06;
  prm.cell = {0.003, 0.00025, 0.001};
  Fluid f(prm);
  run_to_steady(f, 5e-3, 60);
  const Grid& g = f.grid();
  const double w = prm.width, L = prm.length, H = prm.height;
  const double kappa = std::sqrt(12.0) / w;
  const double layer = std::tanh(0.5 * kappa * H) / (0.5 * kappa * H);
  const double brinkman = 12.0 * mu * U * L / (w * w) / (1.0 - layer);
  const double dp = inlet_pressure(f, g.ny / 2, 0) - prm.outlet_pressure;
  RecordProperty("dp_over_brinkman", std::to_string(dp / brinkman));
  EXPECT_NEAR(dp / brinkman, 1.0, 0.01);
}

TEST(ThreeDSlot, RefinedPoiseuilleProfileAndPressureDrop) {
  const double mu = 0.02, U = 0.05;
  FluidParams prm = slot(FluidModel::k3d, mu, U);
  prm.length = 0.03;
  prm.height = 0.05;
  prm.cell = {0.003, 0.01, 0.002 / 16};
  Fluid f(prm);
  run_to_steady(f, 2e-3, 80);
  const Grid& g = f.grid();
  const double w = prm.width;
  const int jm = g.ny / 2, im = g.nx / 2;
  double mean = 0.0;
  for (int k = 0; k < g.nz; ++k) mean += f.face_u(im, jm, k) / g.nz;
  double worst = 0.0;
  for (int k = 0; k < g.nz; ++k) {
    const double zeta = g.centre(2, k) - (prm.z_min + 0.5 * w);
    const double exact = 1.5 * mean * (1.0 - 4.0 * zeta * zeta / (w * w));
    worst = std::max(worst, std::abs(f.face_u(im, jm, k) - exact) / (1.5 * mean));
  }
  EXPECT_LT(worst, 0.02);
  const auto p = f.dynamic_pressure();
  const double dpdx = (p[g.index(im + 2, jm, 0)] - p[g.index(im - 2, jm, 0)]) / (4 * g.spacing[0]);
  EXPECT_NEAR(-dpdx / (12.0 * mu * mean / (w * w)), 1.0, 0.02);
}

// The paper's two cells across the gap: the wall shear acts half a cell (w/4) from each cell
// centre, so the discrete slot passes 1.5× the flow for a given gradient: dp/dx is 2/3 of exact.
TEST(ThreeDSlot, PaperGridTwoCellsUnderestimatesPressureDrop) {
  const double mu = 0.02, U = 0.05;
  FluidParams prm = slot(FluidModel::k3d, mu, U);
  prm.length = 0.03;
  prm.height = 0.05;
  prm.cell = {0.003, 0.01, 0.001};
  Fluid f(prm);
  run_to_steady(f, 2e-3, 80);
  const Grid& g = f.grid();
  const double w = prm.width;
  const int jm = g.ny / 2, im = g.nx / 2;
  const double mean = 0.5 * (f.face_u(im, jm, 0) + f.face_u(im, jm, 1));
  const auto p = f.dynamic_pressure();
  const double dpdx = (p[g.index(im + 2, jm, 0)] - p[g.index(im - 2, jm, 0)]) / (4 * g.spacing[0]);
  const double ratio = -dpdx / (12.0 * mu * mean / (w * w));
  RecordProperty("paper_grid_dpdx_ratio", std::to_string(ratio));
  EXPECT_NEAR(ratio, 2.0 / 3.0, 0.01);
}

// A partial inlet span (cut through a cell) and a rate change: the outlet passes exactly the
// inlet's flux.
TEST(DepthAveragedSlot, PartialInletSpanFluxIsExact) {
  FluidParams prm = slot(FluidModel::kDepthAveraged, 0.02, 0.2);
  prm.length = 0.03;
  prm.inlet_y_min = 0.0;
  prm.inlet_y_max = 0.025;  // 12.5 cells of 2 mm
  Fluid f(prm);
  run_to_steady(f, 5e-3, 10);
  const double expected = 0.2 * 0.025 / 0.06;
  EXPECT_NEAR(f.face_flux_x(0), expected, 1e-12);
  EXPECT_NEAR(f.face_flux_x(f.grid().nx), expected, 1e-9 * expected);
  f.set_inlet_velocity(0.1);
  run_to_steady(f, 5e-3, 2);
  EXPECT_NEAR(f.face_flux_x(f.grid().nx), 0.5 * expected, 1e-9 * expected);
}

// The design's fluid model "none" is a dry scene: there is no fluid to build.
TEST(FluidModelNone, IsRefused) {
  FluidParams prm = slot(FluidModel::kNone, 0.02, 0.1);
  EXPECT_THROW(Fluid{prm}, fracopt::InputError);
}

}  // namespace
}  // namespace fracopt::cfd
