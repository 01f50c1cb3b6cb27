// The adhesive step rule (issue 15, lever 4b; docs/dem.md "The adhesive step rule"): how many
// steps per resting adhesive contact the integrator needs, pinned by the stability of the
// fastest mode an adhered contact has, and what a resting cluster does at 4, 3, 2 and 1.5 steps.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/timestep.hpp"

#include "test_scenes.hpp"

namespace fd = fracopt::dem;
namespace ph = fracopt::physics;
using namespace fracopt::dem::testing;

namespace {

constexpr double kK =
    6.37e6;  // F_vis,max = 1e-4 N at δ_n,max = 0.05 µm, paper area: the calibration's

fd::Adhesion calibrated_coating() {
  fd::Adhesion a;
  a.enabled = true;
  a.k = kK;
  a.softening = false;  // full softening, P = P_max: the stiffest resting contact
  return a;
}

// δ_eq of a pair: Hertz 4/3 E*√R* δ^{3/2} balances the coating K π R* δ (bisection on the full
// force law; closed form (3 K π √R* / (4 E*))²).
double equilibrium_overlap(double e_star, double r_star) {
  double lo = 1e-12, hi = 1e-5;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    const double net = ph::hertz_elastic_force(e_star, r_star, mid) -
                       ph::paper_adhesion_force(kK, r_star, mid, 1.0);
    (net < 0 ? lo : hi) = mid;
  }
  return lo;
}

double g_star_pp() {
  const double g = 1e8, nu = 0.25;  // test_scenes' grains: E 2.5e8, ν 0.25
  return g / (2.0 * (2.0 - nu));
}

// The DEM step at `n` steps per resting adhesive contact for the test grains and coating, the
// impact and Rayleigh limits out of the way.
double step_at(double n) {
  fd::Params q;
  q.adhesion = calibrated_coating();
  return fd::choose_time_step(q, kR, 1e-3, 1e3, 1e-3, n).chosen_s;
}

}  // namespace

// 0 (the presets) is steps_per_contact to the last bit, with and without a coating and with wall
// adhesion: the presets' step, and so every preset run, is the one it was before the knob.
TEST(AdhesiveStep, UnsetIsStepsPerContactToTheLastBit) {
  for (const bool adhesion : {false, true})
    for (const bool wall : {false, true})
      for (const double v : {0.05, 0.4, 3.0})
        for (const double n : {4.0, 6.0, 20.0}) {
          fd::Params q;
          q.adhesion = calibrated_coating();
          q.adhesion.enabled = adhesion;
          q.adhesion.wall = wall;
          const auto a = fd::choose_time_step(q, kR, v, 0.93, n);
          const auto b = fd::choose_time_step(q, kR, v, 0.93, n, 0.0);
          const auto c = fd::choose_time_step(q, kR, v, 0.93, n, n);
          EXPECT_EQ(a.chosen_s,
                    std::min(0.93 * a.rayleigh_s, std::min(a.hertz_s, a.adhesion_s) / n));
          EXPECT_EQ(a.chosen_s, b.chosen_s);
          EXPECT_EQ(a.chosen_s, c.chosen_s);
        }
  // Set, it acts on the adhesive limit alone.
  fd::Params q;
  q.adhesion = calibrated_coating();
  const auto lim = fd::choose_time_step(q, kR, 0.4, 0.93, 4, 2);
  ASSERT_LT(lim.adhesion_s / 2, lim.hertz_s / 4);
  EXPECT_EQ(lim.chosen_s, std::min(0.93 * lim.rayleigh_s, lim.adhesion_s / 2));
  EXPECT_EQ(fd::choose_time_step(q, kR, 0.4, 0.93, 4, 1e-3).chosen_s,
            std::min(0.93 * lim.rayleigh_s, lim.hertz_s / 4));
}

// The fastest mode of an adhered pair is not the normal one but the shear of the contact with the
// grains' rotation: the tangential spring k_t = 8 G* √(R* δ_eq) on the relative tangential motion
// at the contact point, whose inverse mass is 2/m + 2 R²/I = 7/m, so ω_t² = 7 k_t / m. With
// δ_eq from the balance, k_t = 6 (G*/E*) K π R*, and against the step's resting-contact frequency
// ω_S² = 1.5 K π R* / m* (physics::adhesive_contact_time) that is ω_t² = 14 (G*/E*) ω_S² = 3 ω_S²
// at ν = 0.25 (the normal mode's net stiffness is a third of S, ω_n² = ω_S²/3). Symplectic Euler
// on an undamped mode is stable for ω dt < 2: the pair's floor in steps per adhesive contact
// (dt = t_adh/(√6 n), t_adh = π/ω_S) is n > π √3 / (2 √6) = π/(2√2) ≈ 1.11, and a grain with z such
// contacts has modes up to √z times faster (Gershgorin), n > 2.72 at z = 6. The test runs the
// undamped pair 5 % either side of 2/ω_t: below it the shear stays bounded, above it grows
// without bound. Measured, not assumed: the stability limit the knob's floor stands on.
TEST(AdhesiveStep, AdheredPairShearModeGoesUnstableWhereSymplecticEulerSays) {
  const double r_star = kR / 2;
  const double d_eq = equilibrium_overlap(e_star_pp(), r_star);
  const double kt = 8.0 * g_star_pp() * std::sqrt(r_star * d_eq);
  const double omega_t = std::sqrt(7.0 * kt / particle_mass());
  const double t_adh_per_sqrt6 =
      ph::adhesive_contact_time(kK, M_PI * r_star, 0.5 * particle_mass()) / std::sqrt(6.0);
  const double n_crit = t_adh_per_sqrt6 / (2.0 / omega_t);
  EXPECT_NEAR(n_crit, M_PI / (2.0 * std::sqrt(2.0)), 2e-3 * n_crit);

  // Largest relative tangential speed at the contact over `steps`, relative to the start.
  const auto shear_growth = [&](double n, int steps, double restitution, bool implicit = false) {
    fd::Params p = free_space(step_at(n));
    p.implicit_damping = implicit;
    p.pp.restitution = restitution;  // 1: undamped, the textbook limit 2/ω
    p.pp.static_friction = 1e6;      // no sliding: the spring's mode, not the cap's
    p.adhesion = calibrated_coating();
    fd::System s(p);
    const double v0 = 1e-6;  // m/s, opposite along y: shear of the contact
    s.add_particle(at(0.005 - kR + 0.5 * d_eq, 0.005, 0.005, 0, v0));
    s.add_particle(at(0.005 + kR - 0.5 * d_eq, 0.005, 0.005, 0, -v0));
    double peak = 0.0;
    for (int k = 0; k < steps; ++k) {
      s.step();
      const auto& pa = s.particles();
      // v_t at the contact: relative y-velocity plus the rims' spin about z.
      const double vt = (pa.vy[0] - pa.vy[1]) + kR * (pa.wz[0] + pa.wz[1]);
      peak = std::max(peak, std::fabs(vt));
      if (!std::isfinite(vt) || peak > 1e6 * 2 * v0) break;
    }
    return peak / (2 * v0);
  };
  // The first step's kick sets the velocity amplitude of the stable oscillation,
  // 1/√(1 − (ω dt/2)²) ≈ 3.2 at ω dt = 1.9.
  EXPECT_LT(shear_growth(1.05 * n_crit, 4000, 1.0), 10.0);
  EXPECT_GT(shear_growth(0.95 * n_crit, 200, 1.0), 1e4);

  // With the presets' damping the same mode goes unstable earlier. The tangential dashpot is
  // c_t = 2√(5/6)|β| √(k_t m*) with m* = m/2 (contact_law), on a mode of mass m/7: damping ratio
  // ζ = √(5/6)|β| √3.5, 0.611 at e = 0.3. Symplectic Euler with the damping force taken at the
  // step's start velocities is stable for ω dt < 2(√(1 + ζ²) − ζ) = 1.122, so the pair's floor
  // rises to 1.98 steps per adhesive contact.
  const double beta = std::log(0.3) / std::sqrt(std::log(0.3) * std::log(0.3) + M_PI * M_PI);
  const double zeta = std::sqrt(5.0 / 6.0) * std::fabs(beta) * std::sqrt(3.5);
  const double n_damped = n_crit * 2.0 / (2.0 * (std::sqrt(1.0 + zeta * zeta) - zeta));
  EXPECT_NEAR(n_damped, 1.98, 0.01);
  EXPECT_LT(shear_growth(1.05 * n_damped, 4000, 0.3), 10.0);
  EXPECT_GT(shear_growth(0.95 * n_damped, 400, 0.3), 1e4);

  // With the dashpots implicit (fd::Params::implicit_damping) the damped mode keeps the undamped
  // limit: the step divides the contact's whole force by 1 + dt c/2, c = c_t · 7/m the mode's
  // damping rate, and the map's trace (2 − (ω dt)²)/(1 + a) over its determinant (1 − a)/(1 + a)
  // is stable for ω dt < 2 whatever a is (docs/dem.md "Implicit contact damping").
  EXPECT_LT(shear_growth(1.05 * n_crit, 4000, 0.3, true), 10.0);
  EXPECT_GT(shear_growth(0.95 * n_crit, 400, 0.3, true), 1e4);
}

namespace {

struct ClusterRun {
  double ke0 = 0;            // kinetic energy at the start [J]
  double ke_peak = 0;        // largest over the run [J]
  double ke_end = 0;         // at the end [J]
  double speed_median = 0;   // grain speed at the end [m/s]
  double speed_p90 = 0;      // [m/s]
  double overlap_ratio = 0;  // mean contact overlap / δ_eq at the end
  std::size_t contacts = 0;
  bool finite = true;
};

// A resting adhesive cluster in still fluid: a 6 × 6 × 4 simple-cubic block of the test grains
// (144 grains, inner coordination 6, the packing the step's √6 is sized for), every contact at the
// pair's δ_eq, so the block is at its adhesion equilibrium; Stokes drag of a 20 mPa·s fluid at
// rest, no gravity (a cluster held in the slot). Each grain starts with a random velocity of
// 1 mm/s (the jolt of a neighbour's arrival) and the block is run for `periods` resting-contact
// times at `n` steps per adhesive contact, the presets' damping (e = 0.3) and epsd2 rolling.
ClusterRun resting_cluster(double n, double periods, double restitution = 0.3,
                           ph::RollingModel rolling = ph::RollingModel::kEpsd2,
                           bool implicit = false) {
  const double r_star = kR / 2;
  const double d_eq = equilibrium_overlap(e_star_pp(), r_star);
  const double dt = step_at(n);
  fd::Params p = free_space(dt);
  p.adhesion = calibrated_coating();
  p.rolling = rolling;
  p.pp.restitution = restitution;
  p.implicit_damping = implicit;
  fd::System s(p);
  const double a = 2 * kR - d_eq;
  std::mt19937_64 rng(7);
  std::normal_distribution<double> jolt(0.0, 1e-3 / std::sqrt(3.0));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 4; ++k)
        s.add_particle(
            at(0.003 + i * a, 0.003 + j * a, 0.004 + k * a, jolt(rng), jolt(rng), jolt(rng)));
  s.set_coupling(true);
  auto& pa = s.particles();
  // The jolt is internal: the block's own drift taken out, so what is left at the end is jitter.
  double mx = 0, my = 0, mz = 0;
  for (std::size_t i = 0; i < pa.size(); ++i) {
    mx += pa.vx[i] / pa.size();
    my += pa.vy[i] / pa.size();
    mz += pa.vz[i] / pa.size();
  }
  for (std::size_t i = 0; i < pa.size(); ++i) {
    pa.vx[i] -= mx;
    pa.vy[i] -= my;
    pa.vz[i] -= mz;
    pa.drag_k[i] = 6.0 * M_PI * 0.02 * kR;
  }
  const auto energy = [&] {
    const auto d = s.diagnostics();
    return d.kinetic_energy + d.rotational_energy;
  };
  ClusterRun out;
  out.ke0 = energy();
  const double t_end =
      periods * ph::adhesive_contact_time(kK, M_PI * r_star, 0.5 * particle_mass());
  const auto steps = static_cast<int>(std::ceil(t_end / dt));
  for (int k = 0; k < steps; ++k) {
    s.step();
    const double e = energy();
    if (!std::isfinite(e)) {
      out.finite = false;
      return out;
    }
    out.ke_peak = std::max(out.ke_peak, e);
  }
  out.ke_end = energy();
  std::vector<double> speed;
  for (std::size_t i = 0; i < pa.size(); ++i)
    speed.push_back(std::sqrt(pa.vx[i] * pa.vx[i] + pa.vy[i] * pa.vy[i] + pa.vz[i] * pa.vz[i]));
  std::sort(speed.begin(), speed.end());
  out.speed_median = speed[speed.size() / 2];
  out.speed_p90 = speed[speed.size() * 9 / 10];
  const auto contacts = s.contacts();
  double sum = 0;
  for (const auto& c : contacts) sum += c.overlap;
  out.contacts = contacts.size();
  out.overlap_ratio = contacts.empty() ? 0.0 : sum / contacts.size() / d_eq;
  return out;
}

}  // namespace

// The block at the resolution of reference (20), standard (6), screening (5; 4 until
// 2026-12-24) and the lever (3, 2, 1.5), with the presets' damping (e = 0.3), and undamped. The
// printed table is the jitter measurement of docs/dem.md "The adhesive step rule". Undamped, the
// block is stable down to 2 steps (between the pair's floor 1.11 and the Gershgorin bound 2.72 of
// the test above). Damped, it is stable down to 4.45 steps and blows up from 4.40 (measured in
// steps of 0.05): the contact damping, explicit in the step, lowers the limit from ω dt < 2 to ω dt
// < 2(√(1 + ζ²) − ζ), and the faster modes of a packing are the more damped ones (each contact's
// dashpot grows as the square root of its stiffness). So the floor is a property of the packing and
// its damping: for this one it is above screening's former 4, which is why screening now takes 5.
// Where it is stable the block keeps all 348 contacts, holds the equilibrium overlap within 0.1 %
// and its kinetic energy never exceeds the jolt's.
TEST(AdhesiveStep, RestingClusterIsStableDownToItsDampedFloorAndJittersBelowIt) {
  const std::size_t bonds = 5 * 6 * 4 * 2 + 6 * 6 * 3;  // x and y bonds, then z bonds
  std::printf(
      "e    steps/adh  dt [s]     KE_end/KE0  KE_peak/KE0  median |v| [m/s]  p90 [m/s]  "
      "overlap/d_eq  contacts\n");
  for (const double e : {0.3, 1.0})
    for (const double n : {20.0, 6.0, 5.0, 4.5, 4.0, 3.0, 2.0, 1.5}) {
      const ClusterRun r = resting_cluster(n, 40.0, e);
      std::printf("%.1f  %9.1f  %.3e  %10.3g  %11.3g  %16.3g  %9.3g  %12.5f  %8zu%s\n", e, n,
                  step_at(n), r.ke_end / r.ke0, r.ke_peak / r.ke0, r.speed_median, r.speed_p90,
                  r.overlap_ratio, r.contacts, r.finite ? "" : "  (not finite)");
      const bool stable = e == 1.0 ? n >= 2.0 : n >= 4.5;
      if (stable) {
        EXPECT_TRUE(r.finite) << e << " " << n;
        EXPECT_EQ(r.contacts, bonds) << e << " " << n;
        EXPECT_NEAR(r.overlap_ratio, 1.0, 1e-3) << e << " " << n;
        EXPECT_LT(r.ke_peak, r.ke0) << e << " " << n;  // never gains energy
        if (e < 1.0) {
          EXPECT_LT(r.ke_end, 1e-2 * r.ke0) << e << " " << n;
        }
      } else if (e < 1.0 && n >= 2.0) {
        EXPECT_GT(r.ke_end, 1e2 * r.ke0) << e << " " << n;  // below the floor: it blows up
      }
    }
}

// The block with the dashpots implicit, at the presets' damping (e = 0.3): stable down to 1.5 steps
// per adhesive contact (it blows up at 1.2), far below the explicit dashpot's damped floor of 4.45
// and below the undamped explicit block's 2: each grain's block of its contacts' dashpots bounds
// their damping from above (the spin's part isotropic), which lengthens the springs' fastest
// periods as well; the map is stable for dt²K < 4M + dt(4Ĝ − 2D), Ĝ the blocks and D the dashpots
// (docs/dem.md "Implicit contact damping"). Where it is stable the block rests as the explicit one
// does above its floor: every bond kept, the equilibrium overlap within 0.1 %, the jolt damped to
// under 1 % of its energy (0.4 % at 20 steps, 0.6 % at 1.5), never more energy than the jolt's.
// The printed rows are docs/dem.md's table.
TEST(ImplicitDamping, RestingClusterIsStableFarBelowTheExplicitFloor) {
  const std::size_t bonds = 5 * 6 * 4 * 2 + 6 * 6 * 3;
  std::printf(
      "steps/adh  dt [s]     KE_end/KE0  KE_peak/KE0  median |v| [m/s]  p90 [m/s]  overlap/d_eq  "
      "contacts\n");
  for (const double n : {20.0, 5.0, 4.0, 3.0, 2.5, 2.0, 1.5, 1.2, 0.9}) {
    const ClusterRun r = resting_cluster(n, 40.0, 0.3, ph::RollingModel::kEpsd2, true);
    std::printf("%9.1f  %.3e  %10.3g  %11.3g  %16.3g  %9.3g  %12.5f  %8zu%s\n", n, step_at(n),
                r.ke_end / r.ke0, r.ke_peak / r.ke0, r.speed_median, r.speed_p90, r.overlap_ratio,
                r.contacts, r.finite ? "" : "  (not finite)");
    if (n >= 1.5) {
      EXPECT_TRUE(r.finite) << n;
      EXPECT_EQ(r.contacts, bonds) << n;
      EXPECT_NEAR(r.overlap_ratio, 1.0, 1e-3) << n;
      EXPECT_LT(r.ke_peak, r.ke0) << n;
      EXPECT_LT(r.ke_end, 1e-2 * r.ke0) << n;
    } else {
      EXPECT_FALSE(r.finite && r.ke_end < 1e2 * r.ke0) << n;  // below it: it blows up
    }
  }
}

// What implicit damping still gets wrong, and why no preset takes it (docs/dem.md "Implicit contact
// damping"): each grain's block treats its partners as fixed for the step, so a cluster moving as
// one body is held back. Two grains adhered at δ_eq, falling freely in vacuum, keep their bond and
// fall at exactly g with the dashpot explicit; implicit they fall at 0.93 g at 5 steps per adhesive
// contact and 0.86 g at 2.5, whichever way the bond points (measured: 0.928/0.923 and 0.865/0.857
// for a bond across and along gravity). A scheme that closes this gap has to bring the partners'
// motion into the step.
TEST(ImplicitDamping, AFreeAdheredDoubletFallsSlowerThanGravity) {
  const double d_eq = equilibrium_overlap(e_star_pp(), kR / 2);
  const auto fall = [&](double n, bool implicit, bool along) {
    fd::Params p = free_space(step_at(n));
    p.adhesion = calibrated_coating();
    p.gravity = {0, -9.81, 0};
    p.rolling = ph::RollingModel::kEpsd2;
    p.implicit_damping = implicit;
    fd::System s(p);
    const double h = kR - 0.5 * d_eq;
    s.add_particle(along ? at(0.005, 0.005 - h, 0.005) : at(0.005 - h, 0.005, 0.005));
    s.add_particle(along ? at(0.005, 0.005 + h, 0.005) : at(0.005 + h, 0.005, 0.005));
    const auto steps = static_cast<int>(2e-4 / p.dt);
    for (int k = 0; k < steps; ++k) s.step();
    const auto& pa = s.particles();
    EXPECT_EQ(s.contact_count(), 1u);
    EXPECT_NEAR(pa.vy[0], pa.vy[1], 1e-12);
    return pa.vy[0] / (-9.81 * steps * p.dt);
  };
  for (const bool along : {false, true}) {
    EXPECT_NEAR(fall(5.0, false, along), 1.0, 1e-6) << along;
    EXPECT_NEAR(fall(5.0, true, along), 0.925, 0.01) << along;
    EXPECT_NEAR(fall(2.5, true, along), 0.86, 0.01) << along;
  }
}
