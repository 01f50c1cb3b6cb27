// Sleeping of grains at rest (Params::sleep, docs/dem.md "Sleeping").
#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/system.hpp"

#include "sleep_scenes.hpp"
#include "test_scenes.hpp"

namespace fd = fracopt::dem;
using namespace fracopt::dem::testing;

namespace {

struct State {
  std::map<std::uint64_t, std::array<double, 6>> by_id;  // x, y, z, vx, vy, vz
};

State state(const fd::System& s) {
  State out;
  const auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i)
    out.by_id[pa.id[i]] = {pa.x[i], pa.y[i], pa.z[i], pa.vx[i], pa.vy[i], pa.vz[i]};
  return out;
}

double mean_height(const fd::System& s) {
  const auto& pa = s.particles();
  double h = 0.0;
  for (std::size_t i = 0; i < pa.size(); ++i) h += pa.y[i];
  return h / static_cast<double>(pa.size());
}

}  // namespace

// (1) A bed settling in still water falls asleep: the sleeping count rises to most of the bed,
// sleepers stay exactly where they are, and the bed is the one a never-slept run settles to.
TEST(Sleeping, SettledBedFallsAsleepAndStaysPut) {
  fd::System s(bed_params(true));
  settle_bed(s, 300, 7, 20000);  // 0.06 s: the grains have landed
  const std::size_t early = s.asleep_count();
  s.run(25000);  // 0.135 s
  const std::size_t late = s.asleep_count();
  EXPECT_GT(late, early);
  EXPECT_GT(late, 300u * 8 / 10) << "asleep " << late << " of 300";
  EXPECT_GT(s.sleeps(), 0u);

  // Sleepers do not move; their velocity is held at zero.
  const State before = state(s);
  std::set<std::uint64_t> sleepers;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (s.particles().sleeping[i] == fd::kAsleep) sleepers.insert(s.particles().id[i]);
  s.run(2000);
  const State after = state(s);
  std::size_t still_asleep = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) {
    const auto id = s.particles().id[i];
    if (s.particles().sleeping[i] != fd::kAsleep || !sleepers.count(id)) continue;
    ++still_asleep;
    const auto& a = before.by_id.at(id);
    const auto& b = after.by_id.at(id);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], b[c]);
    for (int c = 3; c < 6; ++c) EXPECT_EQ(b[c], 0.0);
  }
  EXPECT_GT(still_asleep, sleepers.size() * 9 / 10);

  // The same bed never slept: same mean height within a hundredth of a grain radius.
  fd::System ref(bed_params(false));
  settle_bed(ref, 300, 7, 47000);
  EXPECT_NEAR(mean_height(s), mean_height(ref), 0.02 * kR);
  EXPECT_EQ(ref.asleep_count(), 0u);
}

// (2) Two grains resting on the floor fall asleep with their contact history frozen; a third
// grain hits them. Slept or never slept, the three end up the same.
TEST(Sleeping, SleptPairWokenByAnImpactBehavesLikeANeverSleptOne) {
  const auto run = [](bool sleep, std::vector<std::array<double, 6>>& out, bool& was_asleep,
                      std::array<double, 3>& h_asleep, std::array<double, 3>& h_later) {
    fd::Params p = bed_params(sleep);
    p.adhesion.enabled = true;  // an adhered pair: a non-zero spring state to carry
    p.adhesion.k = 3e5;
    p.adhesion.softening = false;
    fd::System s(p);
    const double y0 = kR;
    const auto a = s.add_particle(at(0.004, y0, 0.001));
    const auto b = s.add_particle(at(0.004 + 2 * kR - 1e-8, y0, 0.001));
    s.run(4000);  // 12 ms: at rest, asleep when sleeping is on
    was_asleep = s.asleep_count() == 2;
    h_asleep = s.contact_history(a, b);
    s.run(1000);
    h_later = s.contact_history(a, b);
    // The impactor: from the left, at 0.1 m/s along the pair's line, just above the floor.
    auto imp = at(0.004 - 2 * kR - 2e-5, y0, 0.001, 0.1, 0, 0);
    s.add_particle(imp);
    s.run(3000);  // 9 ms: the impact and the pair's answer
    out.clear();
    const auto& pa = s.particles();
    std::map<std::uint64_t, std::size_t> by_id;
    for (std::size_t i = 0; i < pa.size(); ++i) by_id[pa.id[i]] = i;
    for (const auto& [id, i] : by_id)
      out.push_back({pa.x[i], pa.y[i], pa.z[i], pa.vx[i], pa.vy[i], pa.vz[i]});
  };
  std::vector<std::array<double, 6>> slept, never;
  bool asleep = false, asleep_ref = true;
  std::array<double, 3> h0{}, h1{}, r0{}, r1{};
  run(true, slept, asleep, h0, h1);
  run(false, never, asleep_ref, r0, r1);
  EXPECT_TRUE(asleep);
  EXPECT_FALSE(asleep_ref);
  EXPECT_EQ(h0, h1) << "a slept pair's history is frozen";
  ASSERT_EQ(slept.size(), 3u);
  for (std::size_t k = 0; k < 3; ++k) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(slept[k][c], never[k][c], 1e-3 * kR) << k << c;
    for (int c = 3; c < 6; ++c) EXPECT_NEAR(slept[k][c], never[k][c], 2e-3 * 0.1) << k << c;
  }
  // The impact moved the pair (it was woken).
  EXPECT_GT(std::abs(slept[1][0] - 0.004), 1e-3 * kR);
}

// (4) Same seed and thread count: the same sleepers, wakes and trajectories, bit for bit.
TEST(Sleeping, SameSeedAndThreadsGiveIdenticalResults) {
  const auto run = [](int threads) {
    fd::System s(bed_params(true, threads));
    settle_bed(s, 120, 11, 8000);
    set_fluid(s, 0.3);  // a flow that wakes part of the bed
    s.run(1000);
    return std::make_tuple(state(s).by_id, s.asleep_count(), s.sleeps(), s.wakes());
  };
  const auto a = run(2), b = run(2);
  EXPECT_EQ(std::get<1>(a), std::get<1>(b));
  EXPECT_EQ(std::get<2>(a), std::get<2>(b));
  EXPECT_EQ(std::get<3>(a), std::get<3>(b));
  EXPECT_GT(std::get<2>(a), 0u);
  EXPECT_TRUE(std::get<0>(a) == std::get<0>(b));
}

// Switching sleeping off wakes the engine's sleepers and leaves the caller's held grains held.
TEST(Sleeping, SwitchingOffWakesSleepersButNotHeldGrains) {
  fd::System s(bed_params(true));
  s.add_particle(at(0.004, kR, 0.001));
  s.add_particle(at(0.006, kR, 0.001));
  s.run(2000);
  ASSERT_EQ(s.asleep_count(), 2u);
  s.particles().sleeping[0] = fd::kHeld;
  fd::Sleep off = s.params().sleep;
  off.enabled = false;
  s.set_sleep(off);
  EXPECT_EQ(s.asleep_count(), 0u);
  EXPECT_EQ(s.particles().sleeping[0], fd::kHeld);
  EXPECT_EQ(s.particles().sleeping[1], fd::kAwake);
}
