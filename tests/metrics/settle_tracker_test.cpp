#include "fracopt/metrics/settle_tracker.hpp"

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

}  // namespace
}  // namespace fracopt::metrics
