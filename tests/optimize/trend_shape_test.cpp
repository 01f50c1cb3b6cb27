// The shape tests of a one-variable study (issue 16): rise, fall and an interior maximum against
// twice the standard error of a difference of means, the scatter pooled over the points. Every
// number below is by hand.
#include "fracopt/optimize/trend_shape.hpp"

#include <cmath>
#include <limits>

#include <gtest/gtest.h>

namespace {

using fracopt::optimize::trend_shape;
using fracopt::optimize::TrendPoint;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

}  // namespace

// Four velocities, three seeds each, every sample std 0.02: s_p = 0.02 on 8 dof and the 2 SE of a
// difference of two means 2 · 0.02 · √(2/3) = 0.032660. The peak at 0.25 (0.60) stands 0.10
// above the first and 0.15 above the last; the last is 0.05 below the first: a hump that falls.
TEST(TrendShape, HumpAboveBothEndsIsAnInteriorMaximum) {
  const auto t = trend_shape(
      "pore_score", "velocity_m_s",
      {{0.2, 3, 0.50, 0.02}, {0.25, 3, 0.60, 0.02}, {0.3, 3, 0.58, 0.02}, {0.35, 3, 0.45, 0.02}});
  EXPECT_TRUE(t.not_tested.empty());
  EXPECT_NEAR(t.pooled_std_dev, 0.02, 1e-15);
  EXPECT_EQ(t.dof, 8);
  ASSERT_TRUE(t.peak_x);
  EXPECT_DOUBLE_EQ(*t.peak_x, 0.25);
  EXPECT_NEAR(t.peak_above_first.difference, 0.10, 1e-12);
  EXPECT_NEAR(t.peak_above_last.difference, 0.15, 1e-12);
  EXPECT_NEAR(t.peak_above_first.two_se, 0.0326599, 1e-7);
  EXPECT_NEAR(t.end_change.difference, -0.05, 1e-12);
  EXPECT_TRUE(t.interior_maximum());
  EXPECT_TRUE(t.falls());
  EXPECT_FALSE(t.rises());
  EXPECT_EQ(t.verdict(), "interior maximum and fall");
  EXPECT_NE(t.describe().find("interior peak at 0.25: above the first +0.1 (2 SE 0.03266)"),
            std::string::npos)
      << t.describe();
}

// The same shape inside the scatter: std 0.05 gives 2 SE = 0.08165 against differences of at
// most 0.02.
TEST(TrendShape, DifferencesInsideTheScatterAreFlat) {
  const auto t = trend_shape("pore_volume_ratio", "gap_s",
                             {{0.1, 3, 0.50, 0.05}, {0.5, 3, 0.52, 0.05}, {1.0, 3, 0.51, 0.05}});
  EXPECT_NEAR(t.end_change.two_se, 0.0816497, 1e-7);
  EXPECT_FALSE(t.interior_maximum());
  EXPECT_FALSE(t.rises());
  EXPECT_FALSE(t.falls());
  EXPECT_EQ(t.verdict(), "flat within the scatter");
}

// Unequal replicas, given out of order, and a failed point. Pooled over the replicated points:
// (2 · 0.01² + 1 · 0.03²) / 3 = 3.6667e-4, s_p = 0.019149; the single replica at x = 3 counts in
// the means, not in the scatter. Rise 0.2 − 0.1 = 0.1 against 2 s_p √(1/3 + 1) = 0.0442217; the
// peak 0.3 at x = 2 above the first by 0.2 (2 SE 2 s_p √(1/3 + 1/2) = 0.034960) and above the
// last by 0.1 (2 s_p √(1/2 + 1) = 0.046904).
TEST(TrendShape, PoolsTheReplicatedPointsAndSortsByTheVariable) {
  const auto t = trend_shape(
      "pore_score", "viscosity_mPa_s",
      {{3.0, 1, 0.2, kNaN}, {2.0, 2, 0.3, 0.03}, {4.0, 0, kNaN, kNaN}, {1.0, 3, 0.1, 0.01}});
  EXPECT_EQ(t.dof, 3);
  EXPECT_NEAR(t.pooled_std_dev, 0.0191485, 1e-7);
  EXPECT_DOUBLE_EQ(t.first_x, 1.0);
  EXPECT_DOUBLE_EQ(t.last_x, 3.0);
  EXPECT_NEAR(t.end_change.difference, 0.1, 1e-12);
  EXPECT_NEAR(t.end_change.two_se, 0.0442217, 1e-7);
  EXPECT_NEAR(t.peak_above_first.two_se, 0.0349603, 1e-7);
  EXPECT_NEAR(t.peak_above_last.two_se, 0.0469042, 1e-7);
  EXPECT_EQ(t.verdict(), "interior maximum and rise");
}

// Nothing to test against: one point, or no point with two successful replicas.
TEST(TrendShape, WithoutScatterOrASecondPointItIsNotTested) {
  const auto one = trend_shape("pore_score", "gap_s", {{0.5, 3, 0.4, 0.01}});
  EXPECT_EQ(one.verdict(), "not tested (fewer than two points with a successful replica)");
  EXPECT_FALSE(one.rises() || one.falls() || one.interior_maximum());
  const auto single =
      trend_shape("pore_score", "gap_s", {{0.1, 1, 0.4, kNaN}, {0.5, 1, 0.9, kNaN}});
  EXPECT_EQ(single.verdict(),
            "not tested (no point has two successful replicas: no scatter to test against)");
  EXPECT_FALSE(single.rises());
}
