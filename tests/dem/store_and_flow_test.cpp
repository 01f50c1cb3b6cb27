// The particle store, contact history across re-sorting and removal, determinism, walls,
// injection, outlet, drag coupling and energy.
#include <cmath>
#include <cstdio>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/physics/implicit_drag.hpp"

#include "test_scenes.hpp"

namespace fd = fracopt::dem;
namespace ph = fracopt::physics;
using namespace fracopt::dem::testing;

namespace {

fd::Params small_slot(int threads) {
  fd::Params p;
  p.box = {0.01, 0.01, 0.002};
  p.dt = 1e-6;
  p.threads = threads;
  p.adhesion.enabled = true;
  p.adhesion.k = 3e5;
  p.adhesion.softening = false;
  return p;
}

// Elastic Hertz energy 8/15 E* √R* δ^{5/2} of every contact plus kinetic and potential.
double total_energy(const fd::System& s) {
  const auto& pa = s.particles();
  const auto d = s.diagnostics();
  double e = d.kinetic_energy + d.rotational_energy;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    e += pa.mass[i] * 9.81 * pa.y[i];
    const double dist[6] = {pa.x[i],        0.01 - pa.x[i], pa.y[i],
                            0.01 - pa.y[i], pa.z[i],        0.002 - pa.z[i]};
    for (double w : dist)
      if (w < pa.radius[i])
        e += 8.0 / 15.0 * e_star_pw() * std::sqrt(pa.radius[i]) * std::pow(pa.radius[i] - w, 2.5);
  }
  for (const auto& c : s.contacts())
    e += 8.0 / 15.0 * e_star_pp() * std::sqrt(kR / 2) * std::pow(c.overlap, 2.5);
  return e;
}

}  // namespace

TEST(Store, ArraysAreContiguousAlignedAndOffPageAligned) {
  fd::System s(small_slot(1));
  s.add_particle(at(0.005, 0.005, 0.001));
  const auto& pa = s.particles();
  const auto off = [](const double* p) { return reinterpret_cast<std::uintptr_t>(p) % 4096; };
  EXPECT_EQ(reinterpret_cast<std::uintptr_t>(pa.x.data()) % 64, 0u);
  EXPECT_NE(off(pa.x.data()), off(pa.vx.data()));
  EXPECT_NE(off(pa.vx.data()), off(pa.fx.data()));
  EXPECT_EQ(pa.drag_k[0], 0.0);
  EXPECT_EQ(pa.fext_y[0], 0.0);
}

TEST(Store, TangentialHistorySurvivesResortAndRemoval) {
  // An oblique, sticking contact; a far particle is added and removed mid-contact, which
  // re-indexes and re-sorts. The pair's history and motion must be unchanged.
  auto run = [](bool disturb) {
    fd::Params p = free_space(2e-8);
    p.pp.static_friction = 10.0;  // stick
    fd::System s(p);
    s.add_particle(at(0.0050, 0.005, 0.005, 0.02, 0.01, 0));
    s.add_particle(at(0.0050 + 2 * kR + 1e-9, 0.005 + 1e-5, 0.005, -0.02, 0.0, 0));
    if (disturb) s.add_particle(at(0.001, 0.001, 0.001));
    s.run(200);
    std::array<double, 3> h_mid = s.contact_history(0, 1);
    if (disturb) {
      s.add_particle(at(0.0015, 0.001, 0.001));
      for (std::uint32_t i = 0; i < s.particles().size(); ++i)
        if (s.particles().id[i] == 2) s.remove_particles({i});
    }
    EXPECT_EQ(s.contact_history(0, 1), h_mid);
    s.run(200);
    std::array<double, 4> out{};
    for (std::uint32_t i = 0; i < s.particles().size(); ++i)
      if (s.particles().id[i] == 0)
        out = {s.particles().x[i], s.particles().vx[i], s.particles().vy[i], s.particles().wz[i]};
    const auto h = s.contact_history(0, 1);
    EXPECT_NE(h[1], 0.0);
    return out;
  };
  const auto a = run(false), b = run(true);
  for (int c = 0; c < 4; ++c) EXPECT_DOUBLE_EQ(a[c], b[c]);
}

TEST(Store, FillIsNonOverlappingInsideTheBox) {
  fd::System s(small_slot(1));
  fd::FillSpec f;
  f.count = 600;
  f.lo = {0, 0, 0};
  f.hi = {0.01, 0.004, 0.002};
  f.seed = 7;
  ASSERT_EQ(s.fill_random(f), 600u);
  const auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_GE(pa.y[i], kR);
    ASSERT_LE(pa.y[i], 0.004 - kR);
    for (std::size_t j = i + 1; j < pa.size(); ++j) {
      const double dx = pa.x[i] - pa.x[j], dy = pa.y[i] - pa.y[j], dz = pa.z[i] - pa.z[j];
      ASSERT_GE(dx * dx + dy * dy + dz * dz, 4 * kR * kR);
    }
  }
}

// A settling pack (coating off) never gains energy: kinetic + potential + elastic only falls.
TEST(Energy, SettlingPackGainsNoEnergy) {
  fd::Params p = small_slot(1);
  p.adhesion.enabled = false;
  fd::System s(p);
  fd::FillSpec f;
  f.count = 400;
  f.lo = {0, 0, 0};
  f.hi = {0.01, 0.006, 0.002};
  s.fill_random(f);
  const double e0 = total_energy(s);
  double prev = e0;
  for (int k = 0; k < 30; ++k) {
    s.run(500);
    const double e = total_energy(s);
    EXPECT_LE(e, prev + 1e-4 * e0) << "block " << k;
    prev = e;
  }
  EXPECT_LT(prev, e0);
  EXPECT_TRUE(s.diagnostics().finite);
}

// The same with sleeping on (issue 15): putting a grain to sleep takes its kinetic energy, a
// sleeper is a fixed obstacle to its awake partners, and a woken one gets only the impulse of
// the force change that woke it, so the total still only falls. The pack is filled lower (3 mm)
// and run longer (60 ms) than above so that it lands and a good part of it falls asleep.
TEST(Energy, SettlingPackWithSleepingOnGainsNoEnergy) {
  fd::Params p = small_slot(1);
  p.adhesion.enabled = false;
  p.sleep.enabled = true;
  fd::System s(p);
  fd::FillSpec f;
  f.count = 400;
  f.lo = {0, 0, 0};
  f.hi = {0.01, 0.003, 0.002};
  s.fill_random(f);
  const double e0 = total_energy(s);
  double prev = e0;
  for (int k = 0; k < 30; ++k) {
    s.run(2000);
    const double e = total_energy(s);
    EXPECT_LE(e, prev + 1e-4 * e0) << "block " << k << ", asleep " << s.asleep_count();
    prev = e;
  }
  EXPECT_LT(prev, e0);
  EXPECT_TRUE(s.diagnostics().finite);
  std::printf("asleep %zu of 400 at 60 ms, %llu sleeps\n", s.asleep_count(),
              static_cast<unsigned long long>(s.sleeps()));
  // Sleeping was exercised: in release 954 sleeps and 109 asleep at the end; the counts are
  // chaotic in the round-off (a debug build differs), so the bars leave a factor of 2–5.
  EXPECT_GT(s.sleeps(), 400u / 2);
  EXPECT_GT(s.asleep_count(), 400u / 20);
}

// A dense layer on the floor, stirred: many collisions, and with blocks of 48 particles five
// force blocks, so that forces cross block boundaries.
fd::System stirred_layer(int threads, std::size_t block_particles, bool implicit = false) {
  fd::Params p = small_slot(threads);
  p.block_particles = block_particles;
  p.implicit_damping = implicit;
  fd::System s(p);
  fd::FillSpec f;
  f.count = 250;
  f.hi = {0.01, 0.0015, 0.002};
  s.fill_random(f);
  auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    pa.vx[i] = 0.05 * std::sin(1.0 + i);
    pa.vy[i] = 0.05 * std::cos(2.0 * i);
    pa.vz[i] = 0.05 * std::sin(3.0 * i);
  }
  return s;
}

TEST(Determinism, TheResultDoesNotDependOnTheThreadCount) {
  // The force blocks depend on the particles only and their boundary buffers are summed in
  // block order, whichever thread computed them and however the threads split the blocks
  // (which follows their measured times): 1, 2 and 3 threads give the same bits. So do implicit
  // damping's augmentations, summed through their own boundary buffers.
  for (const bool implicit : {false, true}) {
    auto run = [implicit](int threads) {
      fd::System s = stirred_layer(threads, 48, implicit);
      s.run(1000);
      std::vector<double> y(s.particles().y.data(), s.particles().y.data() + s.particles().size());
      return std::make_pair(y, s.contact_count());
    };
    const auto a = run(1), b = run(2);
    EXPECT_GT(a.second, 0u) << implicit;  // collisions happened
    EXPECT_EQ(a.first, b.first) << implicit;
    if (!implicit) {
      EXPECT_EQ(a.first, run(3).first);
      EXPECT_EQ(b.first, run(2).first);
    }
  }
}

TEST(Determinism, ForceBlocksChangeTheForceSumsInTheRoundOffOnly) {
  // One block against five from the same state: each particle's force and torque are the same
  // sums in another order, so they agree to round-off. A partner's force put in the wrong
  // block's buffer, or at the wrong place in it, would move whole contact forces.
  // A slightly overlapping lattice (spacing 1.95 R): neighbour pairs touch at the first step.
  auto lattice = [](std::size_t block_particles, bool implicit = false) {
    fd::Params p = small_slot(2);
    p.block_particles = block_particles;
    p.implicit_damping = implicit;
    fd::System s(p);
    const int nx = 10, ny = 5, nz = 5;
    const double h = 1.95 * kR;
    // Jittered by up to 0.02 R, so that the force sums are not exact in any order.
    for (int k = 0; k < nx * ny * nz; ++k) {
      const double e = 0.02 * kR;
      s.add_particle(at(kR + h * (k % nx) + e * std::sin(1.0 + k),
                        kR + h * ((k / nx) % ny) + e * std::sin(2.0 + 3.0 * k),
                        kR + h * (k / (nx * ny)) + e * std::sin(3.0 + 7.0 * k)));
    }
    s.step();
    return s;
  };
  const fd::System one = lattice(1u << 20), five = lattice(48);
  const auto& a = one.particles();
  const auto& b = five.particles();
  ASSERT_EQ(a.size(), b.size());
  const double* fa[6] = {a.fx.data(), a.fy.data(), a.fz.data(),
                         a.tx.data(), a.ty.data(), a.tz.data()};
  const double* fb[6] = {b.fx.data(), b.fy.data(), b.fz.data(),
                         b.tx.data(), b.ty.data(), b.tz.data()};
  double largest[2] = {0, 0}, worst[2] = {0, 0};
  for (int c = 0; c < 6; ++c)
    for (std::size_t i = 0; i < a.size(); ++i) {
      ASSERT_EQ(a.id[i], b.id[i]);  // the same sort: blocks do not move particles
      largest[c / 3] = std::max(largest[c / 3], std::fabs(fa[c][i]));
      worst[c / 3] = std::max(worst[c / 3], std::fabs(fa[c][i] - fb[c][i]));
    }
  ASSERT_GT(largest[0], 0.0);
  EXPECT_GT(five.contact_count(), 100u);  // enough contacts that some cross block boundaries
  EXPECT_LT(worst[0], 1e-12 * largest[0]);
  EXPECT_LE(worst[1], 1e-12 * largest[1]);
  // ... and at least one sum did change order (else the test would not see the buffers).
  bool differs = false;
  for (std::size_t i = 0; i < a.size(); ++i)
    differs |= fa[0][i] != fb[0][i] || fa[1][i] != fb[1][i];
  EXPECT_TRUE(differs);
  // Implicit damping: the step's velocities hang on each particle's augmentation, whose sums
  // cross the block boundaries the same way; one block and five agree to round-off, and the
  // augmentation did act (the velocities differ from the explicit step's).
  const fd::System one_i = lattice(1u << 20, true), five_i = lattice(48, true);
  const auto& ai = one_i.particles();
  const auto& bi = five_i.particles();
  double vmax = 0, vworst = 0, vgap = 0;
  for (std::size_t i = 0; i < ai.size(); ++i)
    for (const auto& [u, w, x] :
         {std::tuple{ai.vx[i], bi.vx[i], b.vx[i]}, std::tuple{ai.vy[i], bi.vy[i], b.vy[i]},
          std::tuple{ai.vz[i], bi.vz[i], b.vz[i]}}) {
      vmax = std::max(vmax, std::fabs(u));
      vworst = std::max(vworst, std::fabs(u - w));
      vgap = std::max(vgap, std::fabs(w - x));
    }
  ASSERT_GT(vmax, 0.0);
  EXPECT_LT(vworst, 1e-12 * vmax);
  EXPECT_GT(vgap, 1e-3 * vmax);
}

TEST(Determinism, CellSortAndListDoNotDependOnTheThreadCount) {
  // The rebuild's counting sort (threads own cell ranges), column moves and list build are
  // threaded; from the same positions they must give the same order and list for any count.
  auto first_step = [](int threads) {
    fd::System s(small_slot(threads));
    // A slightly overlapping lattice (spacing 1.95 R), added in scrambled order so that the
    // sort moves nearly everything; 2500 particles, enough for several build threads.
    const int nx = 25, ny = 20, nz = 5, count = nx * ny * nz;
    for (int q = 0; q < count; ++q) {
      const int k = static_cast<int>((static_cast<long>(q) * 7919) % count);
      const double h = 1.95 * kR;
      s.add_particle(at(kR + h * (k % nx), kR + h * ((k / nx) % ny), kR + h * (k / (nx * ny))));
    }
    s.step();
    const auto& pa = s.particles();
    std::vector<std::uint64_t> ids(pa.id.data(), pa.id.data() + pa.size());
    std::vector<std::array<double, 3>> c;
    for (const auto& ci : s.contacts()) c.push_back({double(ci.i), double(ci.j), ci.overlap});
    return std::make_pair(ids, c);
  };
  const auto a = first_step(1), b = first_step(2), c = first_step(3);
  EXPECT_GT(a.second.size(), 100u);
  EXPECT_EQ(a.first, b.first);
  EXPECT_EQ(a.first, c.first);
  EXPECT_EQ(a.second, b.second);
  EXPECT_EQ(a.second, c.second);
}

TEST(Injector, ContinuousRateVelocityAndSpan) {
  fd::Params p = small_slot(1);
  p.box = {0.05, 0.01, 0.002};
  p.gravity = {0, 0, 0};
  p.adhesion.enabled = false;
  fd::System s(p);
  fd::InjectorSpec in;
  in.velocity = 0.2;
  in.concentration = 0.05;
  in.y_min = 0.002;
  in.y_max = 0.008;
  in.duration_s = 0.02;
  s.set_injector(in);
  const double rate = s.injection_rate(in);
  EXPECT_NEAR(rate, 0.05 * 0.2 * 0.006 * 0.002 / (4.0 / 3.0 * M_PI * 8e-12), 1e-9 * rate);
  s.run(20000);  // 0.02 s
  // Batches every 2R/v: the count lags the schedule by at most one batch.
  const double expected = rate * 0.02;
  const double batch = rate * 2 * kR / 0.2;
  EXPECT_LE(static_cast<double>(s.flow().injected), expected + 1);
  EXPECT_GE(static_cast<double>(s.flow().injected), expected - batch - 1);
  const auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i) {
    ASSERT_GE(pa.y[i], 0.002 + kR - 1e-6);
    ASSERT_LE(pa.y[i], 0.008 - kR + 1e-6);
    ASSERT_NEAR(pa.vx[i], 0.2, 0.05);  // they may have touched a neighbour
  }
}

TEST(Injector, PulsedScheduleInjectsOnlyInPulses) {
  fd::InjectorSpec in;
  in.pulsed = true;
  in.pulse_s = 0.5;
  in.gap_s = 0.25;
  in.duration_s = 2.0;
  EXPECT_TRUE(fd::System::injector_active(in, 0.1));
  EXPECT_FALSE(fd::System::injector_active(in, 0.6));
  EXPECT_TRUE(fd::System::injector_active(in, 0.8));
  EXPECT_FALSE(fd::System::injector_active(in, 2.1));
  fd::Params p = small_slot(1);
  p.box = {0.05, 0.01, 0.002};
  p.gravity = {0, 0, 0};
  fd::System s(p);
  in.pulse_s = 0.005;
  in.gap_s = 0.005;
  in.duration_s = 0.02;
  in.velocity = 0.2;
  in.concentration = 0.05;
  in.y_min = 0.0;
  in.y_max = 0.01;
  s.set_injector(in);
  const double batch = s.injection_rate(in) * 2 * kR / 0.2 + 1;
  s.run(5000);
  const auto after_pulse = s.flow().injected;
  EXPECT_GT(after_pulse, 0u);
  s.run(4500);  // inside the gap (5 ms to 9.5 ms): at most the pulse's last batch
  const auto after_gap = s.flow().injected;
  EXPECT_LE(static_cast<double>(after_gap), after_pulse + batch);
  s.run(10500);  // a second pulse and gap
  const double per_pulse = s.injection_rate(in) * 0.005;
  EXPECT_NEAR(static_cast<double>(s.flow().injected), 2 * per_pulse, batch);
}

TEST(Outlet, OpenFaceRemovesAndCountsParticles) {
  fd::Params p = small_slot(1);
  p.open[static_cast<int>(fd::Face::kXMax)] = true;
  p.gravity = {0, 0, 0};
  fd::System s(p);
  for (int i = 0; i < 5; ++i) s.add_particle(at(0.009, 0.001 + 0.0015 * i, 0.001, 0.5, 0, 0));
  s.add_particle(at(0.002, 0.005, 0.001, -0.01, 0, 0));
  s.run(4000);
  EXPECT_EQ(s.flow().exited[static_cast<int>(fd::Face::kXMax)], 5u);
  s.flush_removals();
  EXPECT_EQ(s.particles().size(), 1u);
  EXPECT_EQ(s.leaving_count(), 0u);
}

// remove_outside checks only the particles the last build saw near an open face (the watch list)
// until someone has moved half the skin; a particle must still leave on the very step it crosses,
// wherever it started and whichever particle triggered the builds in between.
TEST(Outlet, ParticleLeavesOnTheStepItCrossesWhereverTheLastBuildSawIt) {
  fd::Params p = small_slot(1);
  p.adhesion.enabled = false;
  p.open[static_cast<int>(fd::Face::kXMax)] = true;
  p.gravity = {0, 0, 0};
  fd::System s(p);
  const double dt = s.dt();
  // Starts from 0.1 to 8 mm short of the face (the skin is 0.05 mm), speeds 0.01–0.4 m/s, one
  // row each so that they never touch.
  const double gap_mm[] = {0.1, 0.7, 1.9, 3.3, 5.2, 8.0};
  const double speed[] = {0.013, 0.4, 0.09, 0.27, 0.031, 0.37};
  std::vector<std::uint64_t> expected_step;
  for (int i = 0; i < 6; ++i) {
    s.add_particle(at(0.01 - gap_mm[i] * 1e-3, 0.0008 + 0.0015 * i, 0.001, speed[i], 0, 0));
    expected_step.push_back(
        static_cast<std::uint64_t>(std::floor(gap_mm[i] * 1e-3 / (speed[i] * dt))) + 1);
  }
  std::vector<std::uint64_t> left_at(6, 0);
  std::uint64_t counted = 0;
  for (std::uint64_t step = 1; step <= 800000 && s.particles().size() > 0; ++step) {
    s.step();
    // The exit is counted on the step it happens; the grain itself is dropped at the next build
    // (flushed here to see which one it was).
    const std::uint64_t now = s.flow().exited[static_cast<int>(fd::Face::kXMax)];
    if (now == counted) continue;
    counted = now;
    s.flush_removals();
    std::vector<bool> present(6, false);
    for (std::size_t k = 0; k < s.particles().size(); ++k) present[s.particles().id[k]] = true;
    for (int i = 0; i < 6; ++i)
      if (!present[i] && left_at[i] == 0) left_at[i] = step;
  }
  for (int i = 0; i < 6; ++i) {
    SCOPED_TRACE(i);
    // ±1: x accumulates v·dt per step, so a crossing within round-off of a step may go either way.
    EXPECT_NEAR(static_cast<double>(left_at[i]), static_cast<double>(expected_step[i]), 1.0);
  }
  EXPECT_EQ(s.flow().exited[static_cast<int>(fd::Face::kXMax)], 6u);
}

// A grain that leaves costs no build of its own: it is parked out of every contact and dropped
// with the next build, and from the step it crosses its partner feels nothing of it.
TEST(Outlet, LeavingGrainWaitsForTheNextBuildAndPullsNoMore) {
  fd::Params p = small_slot(1);
  p.open[static_cast<int>(fd::Face::kXMax)] = true;
  p.gravity = {0, 0, 0};
  fd::System s(p);
  // An adhering pair moving out together at 0.02 m/s: the outer one crosses first.
  const double r = 2e-4;
  s.add_particle(at(0.01 - 0.5 * r, 0.005, 0.001, 0.02, 0, 0));
  // Overlap 3 nm: about where adhesion balances the Hertz force at this K.
  s.add_particle(at(0.01 - 2.5 * r + 3e-9, 0.005, 0.001, 0.02, 0, 0));
  std::uint64_t step = 0;
  while (s.flow().exited[static_cast<int>(fd::Face::kXMax)] == 0 && step < 100000) {
    s.step();
    ++step;
  }
  ASSERT_EQ(s.flow().exited[static_cast<int>(fd::Face::kXMax)], 1u);
  ASSERT_EQ(s.contact_count(), 1u);  // they still touched when the outer one crossed
  const std::size_t builds = s.list_builds();
  EXPECT_EQ(s.leaving_count(), 1u);
  EXPECT_EQ(s.particles().size(), 2u);
  const double v_inner = s.particles().vx[s.particles().id[0] == 1 ? 0 : 1];
  s.step();
  // No contact left, and the inner grain keeps its speed exactly: nothing pulls it any more.
  EXPECT_EQ(s.contact_count(), 0u);
  EXPECT_EQ(s.particles().vx[s.particles().id[0] == 1 ? 0 : 1], v_inner);
  EXPECT_EQ(s.list_builds(), builds);
  s.flush_removals();
  EXPECT_EQ(s.particles().size(), 1u);
  EXPECT_EQ(s.particles().id[0], 1u);
  EXPECT_EQ(s.list_builds(), builds + 1);
}

// The velocity update is the exact exponential drag solution; the accumulated impulse
// J = m(v1 − v0) − F dt is what the fluid must receive.
TEST(Coupling, DragImpulseIsExactAndTerminalVelocityReached) {
  fd::Params p = small_slot(1);
  p.adhesion.enabled = false;
  fd::System s(p);
  s.add_particle(at(0.005, 0.008, 0.001));
  const double m = s.particles().mass[0];
  s.particles().drag_k[0] = 1e-4;  // relaxation time m/k ≈ 0.7 ms
  s.particles().ufx[0] = 0.05;
  s.particles().fext_y[0] = 0.3 * m * 9.81;  // buoyancy-like
  s.set_coupling(true);
  const double v0 = s.particles().vy[0];
  s.run(3000);
  const auto& pa = s.particles();
  const double F = -m * 9.81 + 0.3 * m * 9.81;
  EXPECT_NEAR(pa.jy[0], m * (pa.vy[0] - v0) - F * 3000 * s.dt(), 1e-20);
  EXPECT_NEAR(pa.vx[0], 0.05 * (1 - std::exp(-1e-4 * 3e-3 / m)), 1e-12);
  EXPECT_NEAR(pa.vy[0], F / 1e-4 * (1 - std::exp(-1e-4 * 3e-3 / m)), 1e-12);
  // Drag impulse balances: J_x = m v_x (no other x force).
  EXPECT_NEAR(pa.jx[0], m * pa.vx[0], 1e-20);
}

TEST(Coupling, ArraysSetWithoutCouplingOnFailLoudly) {
  fd::System s(small_slot(1));
  s.add_particle(at(0.005, 0.008, 0.001));
  s.particles().drag_k[0] = 1e-4;
  EXPECT_THROW(s.step(), std::logic_error);
}
