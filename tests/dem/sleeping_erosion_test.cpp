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
  double eroded_kg = 0;      // mass of grains carried more than two diameters downstream
  double height = 0;         // mean grain height when the flow was raised [m]
  std::size_t asleep = 0;    // sleepers when the flow was raised
  std::uint64_t wakes = 0;   // wakes under the flow
  std::uint64_t settle = 0;  // steps in still water before the raise
};

// 400 grains settle in still water, then the fluid over the bed runs at u(y) = u_top y / L_y for
// 0.03 s, its velocity at each grain refreshed every 100 steps (a fluid step of 3e-4 s, as the
// coupled loop does). The slept bed settles for 0.09 s and then on, 0.006 s at a time, until
// half of it is asleep (at most 0.27 s): how many are asleep at a given step is chaotic in the
// round-off, since sleepers wake in groups (one debug build had 20 of 400 asleep at 0.09 s where
// release had 214), and the test is about a slept bed. The never-slept bed of the same seed
// settles for as many steps (`settle`).
Erosion erode(std::uint64_t seed, bool sleep, std::uint64_t settle = 0) {
  fd::System s(bed_params(sleep));
  settle_bed(s, 400, seed, 30000);
  std::uint64_t steps = 30000;
  if (sleep) {
    while (s.asleep_count() < 400 / 2 && steps < 90000) {
      s.run(2000);
      steps += 2000;
    }
  } else if (settle > steps) {
    s.run(settle - steps);
    steps = settle;
  }
  Erosion e;
  e.settle = steps;
  e.asleep = s.asleep_count();
  for (std::size_t i = 0; i < s.particles().size(); ++i) e.height += s.particles().y[i];
  e.height /= static_cast<double>(s.particles().size());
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
  std::vector<double> slept, never, h_slept, h_never;
  for (std::uint64_t seed : {1, 2, 3}) {
    const Erosion a = erode(seed, true);
    const Erosion b = erode(seed, false, a.settle);
    std::printf(
        "seed %llu: eroded slept %.4g kg (asleep %zu at the raise, %llu wakes), never "
        "slept %.4g kg; bed height at the raise (after %llu steps) slept %.2f um, never slept "
        "%.2f um\n",
        static_cast<unsigned long long>(seed), a.eroded_kg, a.asleep,
        static_cast<unsigned long long>(a.wakes), b.eroded_kg,
        static_cast<unsigned long long>(a.settle), a.height * 1e6, b.height * 1e6);
    EXPECT_GE(a.asleep, 400u / 2) << "half of the bed was asleep when the flow rose (after "
                                  << a.settle << " steps)";
    EXPECT_GT(a.wakes, 0u) << "the flow woke grains";
    EXPECT_EQ(b.asleep, 0u);
    slept.push_back(a.eroded_kg);
    never.push_back(b.eroded_kg);
    h_slept.push_back(a.height);
    h_never.push_back(b.height);
  }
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
  // The bed the flow met: its mean height, slept or not, within the never-slept seeds' span
  // (release: 2.6 µm apart against a 15 µm span).
  const auto [hlo, hhi] = std::minmax_element(h_never.begin(), h_never.end());
  EXPECT_LE(std::abs(mean(h_slept) - mean(h_never)), *hhi - *hlo)
      << "slept " << mean(h_slept) << " m never slept " << mean(h_never) << " m";
}
