#include "fracopt/physics/drag.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

namespace fracopt::physics {
namespace {

constexpr double kPi = std::numbers::pi;

DragInput input(double eps, double slip, double d = 4e-4, double rho = 1000.0, double mu = 0.02) {
  return {eps, slip, d, rho, mu};
}

TEST(Drag, DiluteGidaspowIsStokesTimesVoidageCorrection) {
  // Re → 0, ε → 1: k → 3 π μ d (Stokes); Wen–Yu multiplies by ε^{−2.65} (the ε in Re included).
  const double d = 4e-4, mu = 0.06;
  const double k1 = drag_coefficient(DragLaw::kGidaspow, input(1.0, 1e-9, d, 1000.0, mu));
  EXPECT_NEAR(k1 / (3.0 * kPi * mu * d), 1.0, 1e-6);
  const double k9 = drag_coefficient(DragLaw::kGidaspow, input(0.9, 1e-9, d, 1000.0, mu));
  EXPECT_NEAR(k9 / k1, std::pow(0.9, -2.65), 1e-6);
}

TEST(Drag, SchillerNaumannCorrectionAndNewtonRegime) {
  const double d = 1e-3, rho = 1000.0, mu = 1e-3;
  const double slip = 0.1;  // Re = 100
  const DragInput in = input(1.0, slip, d, rho, mu);
  EXPECT_NEAR(particle_reynolds(in), 100.0, 1e-9);
  const double k = drag_coefficient(DragLaw::kGidaspow, in);
  EXPECT_NEAR(k / (3.0 * kPi * mu * d), 1.0 + 0.15 * std::pow(100.0, 0.687), 1e-9);
  // Above Re 1000 C_D = 0.44: F = ½ C_D ρ (π d²/4) U².
  const double fast = 2.0;  // Re = 2000
  const double kf = drag_coefficient(DragLaw::kGidaspow, input(1.0, fast, d, rho, mu));
  EXPECT_NEAR(kf * fast / (0.5 * 0.44 * rho * kPi * d * d / 4.0 * fast * fast), 1.0, 1e-9);
}

TEST(Drag, ErgunBranchBelowPointEight) {
  const double d = 4e-4, mu = 0.06, rho = 1000.0, eps = 0.4, slip = 1e-3;
  const double beta = drag_beta(DragLaw::kGidaspow, input(eps, slip, d, rho, mu));
  const double ergun = 150.0 * 0.36 * mu / (eps * d * d) + 1.75 * 0.6 * rho * slip / d;
  EXPECT_NEAR(beta / ergun, 1.0, 1e-12);
}

TEST(Drag, GidaspowJumpsAtPointEightAndTheBlendDoesNot) {
  const double d = 4e-4, mu = 0.02, slip = 1e-3;
  const double below = drag_coefficient(DragLaw::kGidaspow, input(0.8 - 1e-9, slip, d, 1000, mu));
  const double above = drag_coefficient(DragLaw::kGidaspow, input(0.8 + 1e-9, slip, d, 1000, mu));
  // Stokes limit: Ergun gives 150·0.2/0.8 = 37.5 μ/d², Wen–Yu 18·0.8^{−2.65} = 32.5 μ/d².
  EXPECT_GT(below / above, 1.12);
  EXPECT_LT(below / above, 1.18);
  const double bb = drag_coefficient(DragLaw::kGidaspowBlend, input(0.8 - 1e-9, slip, d, 1000, mu));
  const double ba = drag_coefficient(DragLaw::kGidaspowBlend, input(0.8 + 1e-9, slip, d, 1000, mu));
  EXPECT_NEAR(bb / ba, 1.0, 1e-6);
  // Far from the switch the blend is the branch itself.
  EXPECT_NEAR(drag_coefficient(DragLaw::kGidaspowBlend, input(0.5, slip, d, 1000, mu)) /
                  drag_coefficient(DragLaw::kGidaspow, input(0.5, slip, d, 1000, mu)),
              1.0, 0.01);
  EXPECT_NEAR(drag_coefficient(DragLaw::kGidaspowBlend, input(0.95, slip, d, 1000, mu)) /
                  drag_coefficient(DragLaw::kGidaspow, input(0.95, slip, d, 1000, mu)),
              1.0, 0.01);
}

TEST(Drag, DiFeliceDiluteLowReynolds) {
  // C_D0 → 4.8²/Re = 23.04/Re: k → 0.96 · 3 π μ d; χ → 3.7 so k ∝ ε^{2 − 3.7 − 1}.
  const double d = 4e-4, mu = 0.06;
  const double k1 = drag_coefficient(DragLaw::kDiFelice, input(1.0, 1e-9, d, 1000.0, mu));
  EXPECT_NEAR(k1 / (3.0 * kPi * mu * d), 0.96, 1e-3);
  const double k9 = drag_coefficient(DragLaw::kDiFelice, input(0.9, 1e-9, d, 1000.0, mu));
  EXPECT_NEAR(k9 / k1, std::pow(0.9, -2.7), 1e-3);
}

TEST(Drag, FaxenMidplaneFactorAtPointTwo) {
  EXPECT_NEAR(faxen_midplane_factor(0.2), 0.803, 1e-3);
  EXPECT_DOUBLE_EQ(faxen_midplane_factor(0.0), 1.0);
}

}  // namespace
}  // namespace fracopt::physics
