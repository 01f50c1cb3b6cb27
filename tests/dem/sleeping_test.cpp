// Sleeping of grains at rest (Params::sleep, docs/dem.md "Sleeping").
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <tuple>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/system.hpp"
#include "fracopt/design/errors.hpp"

#include "checkpoint_round_trip.hpp"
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
  // How many are asleep at a given step is chaotic in the round-off (release and debug differ):
  // 183–292 of 300 were measured at 45 000–47 000 steps over seeds 7–9 and hysteresis 1–2
  // (docs/dem.md "Sleeping"); the bar asks for most of the bed.
  EXPECT_GT(late, 300u / 2) << "asleep " << late << " of 300";
  EXPECT_GT(s.sleeps(), 0u);

  // Sleepers do not move; their velocity is held at zero. Only the grains asleep at every step
  // are compared: one woken and asleep again in between (a dwell is 167 steps) has moved.
  const State before = state(s);
  std::set<std::uint64_t> sleepers;
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    if (s.particles().sleeping[i] == fd::kAsleep) sleepers.insert(s.particles().id[i]);
  const std::size_t asleep_before = sleepers.size();
  for (int n = 0; n < 2000; ++n) {
    s.step();
    for (std::size_t i = 0; i < s.particles().size(); ++i)
      if (s.particles().sleeping[i] != fd::kAsleep) sleepers.erase(s.particles().id[i]);
  }
  const State after = state(s);
  for (const auto id : sleepers) {
    const auto& a = before.by_id.at(id);
    const auto& b = after.by_id.at(id);
    for (int c = 0; c < 3; ++c) EXPECT_EQ(a[c], b[c]);
    for (int c = 3; c < 6; ++c) EXPECT_EQ(b[c], 0.0);
  }
  std::printf("asleep %zu of 300 at 0.135 s, %zu of them asleep throughout the next 6 ms\n",
              asleep_before, sleepers.size());
  EXPECT_GT(sleepers.size(), asleep_before / 2);

  // The same bed never slept: the same mean height within the seed scatter. Never slept, seeds
  // 7, 8, 9 settle to mean heights spanning 0.029 R; slept minus never slept, seed by seed, was
  // +0.030, −0.005, +0.015 R under the speed-scaled rule and +0.011, +0.008, −0.008 R under the
  // weight rule (release, 47 000 steps): one seed cannot be held closer than the scatter of the
  // seeds, so the bar is 0.05 R, and sleeping_erosion_test compares three seeds' means.
  fd::System ref(bed_params(false));
  settle_bed(ref, 300, 7, 47000);
  EXPECT_NEAR(mean_height(s), mean_height(ref), 0.05 * kR);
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

// A checkpoint (docs/robustness.md "Checkpoints") of a bed with sleepers, woken grains and
// grains part way through their dwell, read into a fresh System, continues bit for bit: the
// sleep state (flags, quiet steps, restless marks, force references, the rebase flag and the
// counters) is all in System::checkpoint_fields; the thresholds are Params, from the design.
TEST(Sleeping, CheckpointOfASleepingBedContinuesBitForBit) {
  fd::System a(bed_params(true));
  settle_bed(a, 120, 11, 8000);
  set_fluid(a, 0.3);  // a flow that wakes part of the bed
  a.run(200);
  ASSERT_GT(a.asleep_count(), 0u);
  ASSERT_GT(a.wakes(), 0u);
  fd::System b(bed_params(true));
  checkpoint_round_trip(a, b, "sleeping-bed");
  EXPECT_EQ(b.asleep_count(), a.asleep_count());
  a.run(1000);
  b.run(1000);
  EXPECT_EQ(a.asleep_count(), b.asleep_count());
  EXPECT_EQ(a.sleeps(), b.sleeps());
  EXPECT_EQ(a.wakes(), b.wakes());
  EXPECT_TRUE(state(a).by_id == state(b).by_id);

  // The rule is part of the identity: a bed slept under the weight rule is not continued under
  // the speed-scaled one.
  fd::Params pw = bed_params(true);
  pw.sleep = pw.sleep.weight_rule();
  fd::System c(pw);
  c.add_particle(at(0.004, kR, 0.001));
  fd::System d(bed_params(true));
  try {
    checkpoint_round_trip(c, d, "weight-rule");
    ADD_FAILURE() << "a weight-rule checkpoint was read by a speed-rule System";
  } catch (const fracopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("under the speed-scaled rule (2): 2"), std::string::npos)
        << e.what();
  }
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

namespace {

std::size_t index_of(const fd::System& s, std::uint64_t id) {
  const auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i)
    if (pa.id[i] == id) return i;
  ADD_FAILURE() << "no particle " << id;
  return 0;
}

// The contact-force wake rule in isolation: grain A rests asleep on the floor under grain B,
// which the test holds (kHeld: never integrated, so never restless) pressing on it. Lowering B
// changes only the one contact force A's partners apply (A's floor contact is frozen), by an
// amount the test reads back; B's velocity stays zero, so no damping enters. Returns whether A
// woke on a change of `fraction` × the wake threshold, and the change it saw over the threshold.
struct ForceCase {
  bool slept = false, woke = false;
  double seen = 0.0;  // |ΔF| seen by A over sp.wake_force(m, g)
};
ForceCase force_change_case(const fd::Sleep& sp, double fraction) {
  fd::Params p = bed_params(true);
  p.sleep = sp;
  fd::System s(p);
  const double y0 = kR;
  const auto a = s.add_particle(at(0.004, y0, 0.001));
  // B overlaps A by 0.1 µm: a contact force of about 80 grain weights, as on a buried grain.
  const auto b = s.add_particle(at(0.004, y0 + 2 * kR - 1e-7, 0.001));
  s.particles().sleeping[index_of(s, b)] = fd::kHeld;
  s.run(4000);  // 12 ms: A at rest on the floor, asleep
  ForceCase out;
  std::size_t ia = index_of(s, a);
  out.slept = s.particles().sleeping[ia] == fd::kAsleep;
  const double m = s.particles().mass[ia];
  const double thr = sp.wake_force(m, 9.81);
  const auto force = [&] {
    const auto& pa = s.particles();
    const std::size_t i = index_of(s, a);
    return std::array<double, 3>{pa.fx[i], pa.fy[i], pa.fz[i]};
  };
  const auto f0 = force();
  // The contact stiffness dF/dδ from a probe far below any threshold, then B lowered so that the
  // change is `fraction` × the threshold (linear: the move is under 1 % of the overlap).
  const double probe = 1e-13;
  s.particles().y[index_of(s, b)] -= probe;
  s.step();
  const double k = std::abs(force()[1] - f0[1]) / probe;
  const std::uint64_t wakes0 = s.wakes();
  s.particles().y[index_of(s, b)] -= fraction * thr / k - probe;
  for (int n = 0; n < 400 && s.wakes() == wakes0; ++n) s.step();  // two dwells
  const auto f1 = force();
  out.seen = std::hypot(f1[0] - f0[0], f1[1] - f0[1], f1[2] - f0[2]) / thr;
  out.woke = s.wakes() > wakes0;
  return out;
}

}  // namespace

// The wake threshold scales with the sleep speed: m v_sleep / dwell (× force_change ×
// hysteresis). A change of 0.8 of it leaves the sleeper asleep, 1.25 of it wakes it; doubling
// v_sleep doubles the threshold (the 1.25 change of before is then 0.625 and does not wake),
// and the weight rule of the first sleeping commit (0.1 m|g|, no hysteresis) is still stated.
TEST(Sleeping, ContactForceWakeThresholdScalesWithTheSleepSpeed) {
  fd::Sleep sp;
  sp.enabled = true;
  const double m = particle_mass(), g = 9.81;
  EXPECT_NEAR(sp.wake_force(m, g), sp.hysteresis * sp.force_change * m * sp.speed / sp.dwell_s,
              1e-12 * m * g);
  const fd::Sleep w = sp.weight_rule();
  EXPECT_NEAR(w.wake_force(m, g), 0.1 * m * g, 1e-12 * m * g);
  EXPECT_EQ(w.wake_speed(), w.speed);

  for (const fd::Sleep& rule : {sp, w}) {
    SCOPED_TRACE(rule.force_unit == fd::SleepForceUnit::kWeight ? "weight rule" : "speed rule");
    const ForceCase below = force_change_case(rule, 0.8);
    ASSERT_TRUE(below.slept);
    EXPECT_NEAR(below.seen, 0.8, 0.02);
    EXPECT_FALSE(below.woke);
    const ForceCase above = force_change_case(rule, 1.25);
    ASSERT_TRUE(above.slept);
    EXPECT_NEAR(above.seen, 1.25, 0.03);
    EXPECT_TRUE(above.woke);
  }
  fd::Sleep fast = sp;
  fast.speed = 2 * sp.speed;
  const ForceCase c = force_change_case(fast, 0.625);  // 1.25 of the slower rule's threshold
  ASSERT_TRUE(c.slept);
  EXPECT_FALSE(c.woke);
  EXPECT_TRUE(force_change_case(fast, 1.25).woke);
}

// Hysteresis: a sleeper is woken only beyond `hysteresis` × the thresholds it fell asleep
// under. A contact-force change of 1.5 × the sleep threshold wakes it without hysteresis (1) and
// not with 2; so does an awake neighbour passing within the wake margin at 1.5 v_sleep.
TEST(Sleeping, WakeThresholdsAreHysteresisTimesTheSleepThresholds) {
  fd::Sleep h2;
  h2.enabled = true;
  h2.hysteresis = 2.0;
  fd::Sleep h1 = h2;
  h1.hysteresis = 1.0;
  fd::Sleep bad = h2;
  bad.hysteresis = 0.5;  // waking below the sleep threshold: refused
  EXPECT_THROW(fd::System{[&] {
                 fd::Params p = bed_params(true);
                 p.sleep = bad;
                 return p;
               }()},
               std::invalid_argument);
  EXPECT_FALSE(force_change_case(h2, 1.5 / 2.0).woke);
  EXPECT_TRUE(force_change_case(h1, 1.5).woke);

  // No gravity: A at rest alone falls asleep after one dwell; B drifts past it at 1.5 v_sleep,
  // 1 µm from contact (the margin is 0.1 × skin = 5 µm), touching nothing, so its acceleration
  // is zero and its speed is all that can make it restless.
  const auto neighbour = [](const fd::Sleep& sp) {
    fd::Params p = free_space(kBedDt);
    p.sleep = sp;
    fd::System s(p);
    s.add_particle(at(0.005, 0.005, 0.005));
    s.add_particle(at(0.005, 0.005 + 2 * kR + 1e-6, 0.005, 1.5 * sp.speed, 0, 0));
    s.run(600);  // 3.6 dwells of 167 steps; B moves 0.27 µm
    return std::make_pair(s.asleep_count(), s.wakes());
  };
  const auto [asleep2, wakes2] = neighbour(h2);
  EXPECT_EQ(asleep2, 1u);
  EXPECT_EQ(wakes2, 0u);
  const auto [asleep1, wakes1] = neighbour(h1);
  EXPECT_GT(wakes1, 0u) << "asleep " << asleep1;
}
