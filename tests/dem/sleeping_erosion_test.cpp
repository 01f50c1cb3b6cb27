// The acceptance test for sleeping (issue 15, item 3): a bed that settled and fell asleep
// in still water, then put under a raised flow, erodes like the same bed never slept: the eroded
// mass lies within the seed scatter of the never-slept runs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>
#include <numeric>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/system.hpp"

#include "sleep_scenes.hpp"

namespace fd = fracopt::dem;
using namespace fracopt::dem::testing;

namespace {

struct Erosion {
  double eroded_kg = 0;     // mass of grains carried more than two diameters downstream
  std::size_t asleep = 0;   // sleepers when the flow was raised
  std::uint64_t wakes = 0;  // wakes under the flow
};

// 400 grains settle for 0.09 s in still water; then the fluid over the bed runs at
// u(y) = u_top y / L_y for 0.03 s, its velocity at each grain refreshed every 100 steps (a fluid
// step of 3e-4 s, as the coupled loop does).
Erosion erode(std::uint64_t seed, bool sleep) {
  fd::System s(bed_params(sleep));
  settle_bed(s, 400, seed, 30000);
  Erosion e;
  e.asleep = s.asleep_count();
  const std::uint64_t wakes0 = s.wakes();
  std::map<std::uint64_t, double> x0;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    x0[s.particles().id[i]] = s.particles().x[i];
  constexpr double kUTop = 0.5;
  for (int k = 0; k < 100; ++k) {
    set_fluid(s, kUTop);
    s.run(100);
  }
  const auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.x[i] - x0.at(pa.id[i]) > 4 * pa.radius[i]) e.eroded_kg += pa.mass[i];
  e.wakes = s.wakes() - wakes0;
  return e;
}

}  // namespace

TEST(SleepingErosion, SleptBedUnderARaisedFlowErodesLikeANeverSleptBed) {
  std::vector<double> slept, never;
  std::size_t asleep_total = 0;
  for (std::uint64_t seed : {1, 2, 3}) {
    const Erosion a = erode(seed, true);
    const Erosion b = erode(seed, false);
    std::printf(
        "seed %llu: eroded slept %.4g kg (asleep %zu at the raise, %llu wakes), never "
        "slept %.4g kg\n",
        static_cast<unsigned long long>(seed), a.eroded_kg, a.asleep,
        static_cast<unsigned long long>(a.wakes), b.eroded_kg);
    // How many fall asleep in 0.09 s is chaotic in the round-off: the release and debug builds
    // (FMA contraction or not) gave 307 and 159 of 400 on seed 1. Each seed's bed must be largely
    // asleep, and the three together mostly.
    EXPECT_GT(a.asleep, 400u / 4) << "a large part of the bed was asleep when the flow rose";
    asleep_total += a.asleep;
    EXPECT_GT(a.wakes, 0u) << "the flow woke grains";
    EXPECT_EQ(b.asleep, 0u);
    slept.push_back(a.eroded_kg);
    never.push_back(b.eroded_kg);
  }
  EXPECT_GT(asleep_total, 3u * 400u / 2) << "most of the three beds was asleep when the flow rose";
  const auto mean = [](const std::vector<double>& v) {
    return std::accumulate(v.begin(), v.end(), 0.0) / static_cast<double>(v.size());
  };
  const auto [lo, hi] = std::minmax_element(never.begin(), never.end());
  const double scatter = *hi - *lo;
  EXPECT_GT(mean(never), 0.0) << "the flow erodes the bed";
  // The slept runs' mean lies within the never-slept runs' scatter about their mean.
  EXPECT_LE(std::abs(mean(slept) - mean(never)), std::max(scatter, 0.1 * mean(never)))
      << "slept mean " << mean(slept) << " never-slept mean " << mean(never) << " scatter "
      << scatter;
}
