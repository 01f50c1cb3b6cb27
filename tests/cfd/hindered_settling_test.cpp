// Hindered settling of a uniform suspension (a periodic, unbounded one: no wall friction on the
// return flow), through the void-fraction kernel and the drag closures: the fitted
// Richardson–Zaki exponent, and what Gidaspow's switch at ε = 0.8 does to it.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/cfd/coupling.hpp"
#include "fracopt/physics/implicit_drag.hpp"

namespace fracopt::cfd {
namespace {

constexpr double kD = 4e-4, kRhoP = 2200.0, kRhoF = 1000.0, kMu = 0.06, kG = 9.81;

// Steady batch settling at void fraction eps: zero net volume flux, εu + (1 − ε)v = 0, and the
// mixture's weight carried by the pressure, ∇p = ρ_mix g. The particle is relaxed with the
// semi-implicit update until its velocity is steady. Returns the settling speed [m/s].
double hindered_speed(double eps, physics::DragLaw law) {
  const double vp = std::numbers::pi * kD * kD * kD / 6.0;
  const double m = kRhoP * vp;
  const double rho_mix = eps * kRhoF + (1.0 - eps) * kRhoP;
  const double force = -m * kG + vp * rho_mix * kG;  // weight and −V_p ∇p
  double v = 0.0;
  const double dt = 3e-6;
  for (int it = 0; it < 20000; ++it) {
    const double u = -(1.0 - eps) * v / eps;
    const double k = physics::drag_coefficient(law, {eps, std::abs(u - v), kD, kRhoF, kMu});
    v = physics::implicit_drag_velocity(v, u, force, k, m, dt);
  }
  return -v;
}

// A lattice of particles, n × n in every cell of a depth-averaged grid, through the kernel.
double lattice_void_fraction(int n) {
  FluidParams fp;
  fp.length = 0.03;
  fp.height = 0.02;
  Fluid fluid(fp);
  const Grid& g = fluid.grid();
  std::vector<double> x, y, z, zero, r;
  const double ax = g.spacing[0] / n, ay = g.spacing[1] / n;
  for (int j = 0; j < g.ny * n; ++j) {
    for (int i = 0; i < g.nx * n; ++i) {
      x.push_back((i + 0.5) * ax);
      y.push_back((j + 0.5) * ay);
      z.push_back(0.0);
      zero.push_back(0.0);
      r.push_back(0.5 * kD);
    }
  }
  Coupling coupling(fluid, {physics::DragLaw::kGidaspow, 0.35, kRhoF, kMu});
  std::vector<double> eps;
  coupling.void_fraction({x, y, z, zero, zero, zero, r}, eps);
  const double nominal = 1.0 - n * n * std::numbers::pi * kD * kD * kD / 6.0 / g.cell_volume();
  // A uniform lattice whose spacing divides the cell is spread exactly uniformly.
  for (double e : eps) EXPECT_NEAR(e, nominal, 1e-12);
  return eps[g.index(g.nx / 2, g.ny / 2, 0)];
}

double fitted_exponent(const std::vector<int>& lattice, physics::DragLaw law) {
  const double vt = hindered_speed(1.0, law);
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int n : lattice) {
    const double eps = lattice_void_fraction(n);
    const double lx = std::log(eps), ly = std::log(hindered_speed(eps, law) / vt);
    sx += lx;
    sy += ly;
    sxx += lx * lx;
    sxy += lx * ly;
  }
  const double c = static_cast<double>(lattice.size());
  return (c * sxy - sx * sy) / (c * sxx - sx * sx);
}

TEST(HinderedSettling, RichardsonZakiExponentGidaspow) {
  // 3×3 … 8×8 per 3×2×2 mm cell: ε from 0.975 to 0.82, Wen–Yu's branch; Re ≈ 0.01.
  const double n = fitted_exponent({3, 4, 5, 6, 7, 8}, physics::DragLaw::kGidaspow);
  ::testing::Test::RecordProperty("rz_exponent", std::to_string(n));
  EXPECT_NEAR(n / 4.65, 1.0, 0.10);
}

TEST(HinderedSettling, RichardsonZakiExponentBlendAndDiFelice) {
  const double nb = fitted_exponent({3, 4, 5, 6, 7}, physics::DragLaw::kGidaspowBlend);
  const double nd = fitted_exponent({3, 4, 5, 6, 7, 8}, physics::DragLaw::kDiFelice);
  ::testing::Test::RecordProperty("rz_exponent_blend", std::to_string(nb));
  ::testing::Test::RecordProperty("rz_exponent_di_felice", std::to_string(nd));
  EXPECT_NEAR(nb / 4.65, 1.0, 0.10);
  EXPECT_NEAR(nd / 4.65, 1.0, 0.10);
}

// A bank at ε ≈ 0.8 settles about 15 % faster just above the switch than just below it: the same
// suspension, two velocities. The blend is continuous there.
TEST(HinderedSettling, GidaspowJumpAtPointEight) {
  const double below = hindered_speed(0.8 - 1e-6, physics::DragLaw::kGidaspow);
  const double above = hindered_speed(0.8 + 1e-6, physics::DragLaw::kGidaspow);
  ::testing::Test::RecordProperty("gidaspow_speed_jump", std::to_string(above / below - 1.0));
  EXPECT_GT(above / below, 1.10);
  const double bb = hindered_speed(0.8 - 1e-6, physics::DragLaw::kGidaspowBlend);
  const double ba = hindered_speed(0.8 + 1e-6, physics::DragLaw::kGidaspowBlend);
  EXPECT_NEAR(ba / bb, 1.0, 1e-4);
}

}  // namespace
}  // namespace fracopt::cfd
