#include "fracopt/metrics/settle_tracker.hpp"

#include <cmath>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

namespace fracopt::metrics {
namespace {

// Times are multiples of 1/64 s so the dwell comparisons are exact.
constexpr double kDt = 1.0 / 64;

TEST(SettleTracker, SettlesAfterTheDwellAndNotBefore) {
  SettleTracker tracker({1e-3, 4 * kDt});
  const std::vector<std::int64_t> ids = {7, 3};
  const std::vector<double> vx = {0.5e-3, 2e-3}, vy = {-0.5e-3, 0.0}, vz = {0.0, 0.0};
  std::vector<std::uint8_t> settled(2);
  for (int k = 0; k < 4; ++k) {
    EXPECT_EQ(tracker.update(k * kDt, ids, vx, vy, vz, settled), 0u) << k;
  }
  EXPECT_EQ(tracker.update(4 * kDt, ids, vx, vy, vz, settled), 1u);
  EXPECT_EQ(settled[0], 1);  // |v| = 0.71 mm/s for 4/64 s
  EXPECT_EQ(settled[1], 0);  // 2 mm/s never settles
}

TEST(SettleTracker, OneFastSampleRestartsTheDwell) {
  SettleTracker tracker({1e-3, 2 * kDt});
  const std::vector<std::uint32_t> ids = {0};
  std::vector<std::uint8_t> s(1);
  const std::vector<double> slow = {0.0}, fast = {1e-3}, zero = {0.0};
  tracker.update(0 * kDt, ids, slow, zero, zero, s);
  tracker.update(1 * kDt, ids, fast, zero, zero, s);  // exactly the threshold is not slow
  tracker.update(2 * kDt, ids, slow, zero, zero, s);
  tracker.update(3 * kDt, ids, slow, zero, zero, s);
  EXPECT_EQ(s[0], 0);
  tracker.update(4 * kDt, ids, slow, zero, zero, s);
  EXPECT_EQ(s[0], 1);
}

TEST(SettleTracker, StateFollowsIdsThroughReorderingAndRemoval) {
  SettleTracker tracker({1e-3, kDt});
  std::vector<std::uint8_t> s(2);
  const std::vector<double> z2 = {0.0, 0.0};
  tracker.update(0, std::vector<std::int64_t>{1, 2}, z2, z2, z2, s);
  tracker.update(kDt, std::vector<std::int64_t>{2, 1}, z2, z2, z2, s);
  EXPECT_EQ(s, (std::vector<std::uint8_t>{1, 1}));
  std::vector<std::uint8_t> s1(1);
  const std::vector<double> z1 = {0.0};
  tracker.update(2 * kDt, std::vector<std::int64_t>{2}, z1, z1, z1, s1);    // 1 removed
  tracker.update(3 * kDt, std::vector<std::int64_t>{1, 2}, z2, z2, z2, s);  // id 1 reused
  EXPECT_EQ(s, (std::vector<std::uint8_t>{0, 1}));
  tracker.update(4 * kDt, std::vector<std::int64_t>{1, 2}, z2, z2, z2, s);
  EXPECT_EQ(s, (std::vector<std::uint8_t>{1, 1}));
}

TEST(SettleTracker, AcceptsTheUsualIdTypes) {
  const std::vector<double> z = {0.0};
  std::vector<std::uint8_t> s(1);
  SettleTracker a({1e-3, 0.0}), b({1e-3, 0.0}), c({1e-3, 0.0});
  EXPECT_EQ(a.update(0, std::vector<std::uint64_t>{5}, z, z, z, s), 1u);  // zero dwell
  EXPECT_EQ(b.update(0, std::vector<std::int32_t>{5}, z, z, z, s), 1u);
  EXPECT_THROW(c.update(0, std::vector<std::int32_t>{-5}, z, z, z, s), std::invalid_argument);
}

TEST(SettleTracker, RejectsBadInput) {
  EXPECT_THROW(SettleTracker({0.0, 0.05}), std::invalid_argument);
  EXPECT_THROW(SettleTracker({1e-3, -1.0}), std::invalid_argument);
  SettleTracker tracker;
  std::vector<std::uint8_t> s(1);
  const std::vector<double> z = {0.0};
  EXPECT_THROW(tracker.update(0, std::vector<std::int64_t>{-1}, z, z, z, s), std::invalid_argument);
  EXPECT_THROW(tracker.update(0, std::vector<std::int64_t>{1LL << 40}, z, z, z, s),
               std::invalid_argument);
  tracker.update(1.0, std::vector<std::int64_t>{0}, z, z, z, s);
  EXPECT_THROW(tracker.update(0.5, std::vector<std::int64_t>{0}, z, z, z, s),
               std::invalid_argument);
  EXPECT_THROW(tracker.update(2.0, std::vector<std::int64_t>{0, 1}, z, z, z, s),
               std::invalid_argument);
}

// The displacement rule: δ = 0.2 mm over W = 16/64 s (a creep threshold of 0.8 mm/s).
SettleCriterion by_displacement() {
  SettleCriterion c;
  c.rule = SettleRule::kDisplacement;
  c.displacement_m = 0.2e-3;
  c.window_s = 16 * kDt;
  return c;
}

// Samples every 1/64 s of particles moving x(t) = x0 + f(t); returns the settled flags per sample.
template <class Motion>
std::vector<std::vector<std::uint8_t>> track(SettleTracker& tracker, int samples, Motion motion,
                                             std::size_t n = 1) {
  std::vector<std::vector<std::uint8_t>> out;
  const std::vector<double> zero(n, 0.0);
  std::vector<std::int64_t> ids(n);
  for (std::size_t i = 0; i < n; ++i) ids[i] = static_cast<std::int64_t>(i);
  for (int k = 0; k < samples; ++k) {
    const double t = k * kDt;
    std::vector<double> x(n), v(n);
    for (std::size_t i = 0; i < n; ++i) std::tie(x[i], v[i]) = motion(i, t);
    std::vector<std::uint8_t> s(n);
    tracker.update(t, ids, Positions{x, zero, zero}, v, zero, zero, s);
    out.push_back(s);
  }
  return out;
}

TEST(SettleTrackerDisplacement, AStillGrainSettlesOneWindowAfterItAppears) {
  SettleTracker tracker(by_displacement());
  const auto s = track(tracker, 40, [](std::size_t, double) { return std::pair{0.1, 0.0}; });
  for (int k = 0; k < 16; ++k) EXPECT_EQ(s[k][0], 0) << k;
  for (int k = 16; k < 40; ++k) EXPECT_EQ(s[k][0], 1) << k;
}

// A grain rattling in its pore at 10 mm/s with a 0.05 mm amplitude is settled by displacement;
// the speed rule never settles it.
TEST(SettleTrackerDisplacement, JitterBelowTheDistanceIsSettledWhereTheSpeedRuleIsNot) {
  auto rattle = [](std::size_t, double t) {
    const int k = static_cast<int>(std::lround(t / kDt));
    return std::pair{0.1 + (k % 2 ? 0.05e-3 : -0.05e-3), 10e-3};
  };
  SettleTracker disp(by_displacement());
  SettleCriterion speed = by_displacement();
  speed.rule = SettleRule::kSpeed;
  SettleTracker spd(speed);
  const auto a = track(disp, 40, rattle);
  const auto b = track(spd, 40, rattle);
  EXPECT_EQ(a.back()[0], 1);
  EXPECT_EQ(b.back()[0], 0);
}

// Steady creep: below δ/W the grain is settled at every sample after the first window (no
// flicker), above it never.
TEST(SettleTrackerDisplacement, SteadyCreepSettlesBelowTheThresholdSpeedOnly) {
  SettleTracker tracker(by_displacement());
  const double slow = 0.5e-3, fast = 1.2e-3;  // threshold 0.2 mm / 0.25 s = 0.8 mm/s
  const auto s = track(
      tracker, 100,
      [&](std::size_t i, double t) {
        const double v = i == 0 ? slow : fast;
        return std::pair{0.1 + v * t, v};
      },
      2);
  for (int k = 20; k < 100; ++k) {
    EXPECT_EQ(s[k][0], 1) << k;
    EXPECT_EQ(s[k][1], 0) << k;
  }
}

TEST(SettleTrackerDisplacement, AReturningIdStartsAfreshAndPositionsAreRequired) {
  SettleTracker tracker(by_displacement());
  const std::vector<double> x = {0.1}, z = {0.0};
  std::vector<std::uint8_t> s(1);
  const std::vector<std::int64_t> one = {1}, other = {2};
  for (int k = 0; k <= 16; ++k) tracker.update(k * kDt, one, Positions{x, z, z}, z, z, z, s);
  EXPECT_EQ(s[0], 1);
  tracker.update(17 * kDt, other, Positions{x, z, z}, z, z, z, s);  // id 1 absent
  tracker.update(18 * kDt, one, Positions{x, z, z}, z, z, z, s);    // back: a new particle
  EXPECT_EQ(s[0], 0);
  EXPECT_THROW(tracker.update(19 * kDt, one, z, z, z, s), std::invalid_argument);
  const std::vector<double> none;
  EXPECT_THROW(tracker.update(19 * kDt, one, Positions{none, z, z}, z, z, z, s),
               std::invalid_argument);
  SettleCriterion bad = by_displacement();
  bad.window_s = 0.0;
  EXPECT_THROW(SettleTracker{bad}, std::invalid_argument);
  bad = by_displacement();
  bad.displacement_m = -1.0;
  EXPECT_THROW(SettleTracker{bad}, std::invalid_argument);
}

}  // namespace
}  // namespace fracopt::metrics
