#include "fracopt/physics/implicit_drag.hpp"

#include <cmath>

#include <gtest/gtest.h>

namespace fracopt::physics {
namespace {

TEST(ImplicitDrag, MatchesClosedFormRelaxation) {
  // m dv/dt = k (u − v) + F from rest: v(t) = (u + F/k)(1 − e^{−kt/m}).
  const double m = 2.0, k = 3.0, u = 0.5, F = -1.2, t = 0.7;
  const double v = implicit_drag_velocity(0.0, u, F, k, m, t);
  EXPECT_NEAR(v, (u + F / k) * (1.0 - std::exp(-k * t / m)), 1e-14);
}

TEST(ImplicitDrag, StaysBoundedForStiffDrag) {
  // Relaxation time m/k is 1e-6 of the step: an explicit update would give v of order 1e6.
  const double v = implicit_drag_velocity(1.0, 0.0, 0.0, 1e6, 1.0, 1.0);
  EXPECT_NEAR(v, 0.0, 1e-12);
}

TEST(ImplicitDrag, ZeroDragIsPlainNewton) {
  EXPECT_DOUBLE_EQ(implicit_drag_velocity(1.0, 5.0, 2.0, 0.0, 4.0, 0.5), 1.0 + 2.0 * 0.5 / 4.0);
}

TEST(ImplicitDrag, SubstepsComposeToOneStep) {
  // The update is exact for constant coefficients, so two half steps equal one full step.
  const double m = 1e-9, k = 3e-6, u = 0.1, F = -2e-8, dt = 1e-3;
  const double half =
      implicit_drag_velocity(implicit_drag_velocity(0.02, u, F, k, m, dt / 2), u, F, k, m, dt / 2);
  EXPECT_NEAR(half, implicit_drag_velocity(0.02, u, F, k, m, dt), 1e-12);
}

}  // namespace
}  // namespace fracopt::physics
