// Collisions, friction and rolling integrated by dem::System, against closed forms, a fine-step
// integration of the same force law, and LIGGGHTS 3.8 measurements (peers/liggghts/NOTES.md).
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/timestep.hpp"

#include "test_scenes.hpp"

namespace fd = fracopt::dem;
namespace ph = fracopt::physics;
using namespace fracopt::dem::testing;

namespace {

struct Impact {
  double contact_time = 0;  // s
  double restitution = 0;
  double momentum_error = 0;  // max |Σ m v − initial| / (m v0)
};

// Head-on pair at relative speed v; the contact lasts the steps with δ > 0. `implicit`: the
// dashpots implicit (fd::Params::implicit_damping).
Impact pair_impact(double e, double v, double dt, bool implicit = false) {
  fd::Params p = free_space(dt);
  p.pp.restitution = e;
  p.implicit_damping = implicit;
  fd::System s(p);
  const double gap = 1e-7;
  s.add_particle(at(0.005 - kR - gap, 0.005, 0.005, 0.5 * v));
  s.add_particle(at(0.005 + kR + gap, 0.005, 0.005, -0.5 * v));
  Impact out;
  const double m = particle_mass();
  int in_contact = 0;
  bool touched = false;
  for (int k = 0; k < 200000; ++k) {
    s.step();
    const bool c = s.contact_count() > 0;
    if (c) ++in_contact, touched = true;
    const auto& pa = s.particles();
    const double px = m * pa.vx[0] + m * pa.vx[1];
    out.momentum_error = std::max(out.momentum_error, std::fabs(px) / (m * v));
    if (touched && !c) break;
  }
  const auto& pa = s.particles();
  // Ids 0 and 1 may have been re-sorted: relative velocity sign from positions.
  const double vrel = (pa.x[0] < pa.x[1]) ? pa.vx[1] - pa.vx[0] : pa.vx[0] - pa.vx[1];
  out.restitution = vrel / v;
  out.contact_time = in_contact * dt;
  return out;
}

// RK4 of m* δ'' = −(kn δ − cn v_n) with the same Hertz–Mindlin coefficients, fine steps.
Impact fine_reference(double e, double v) {
  const double es = e_star_pp(), rs = kR / 2, ms = particle_mass() / 2;
  const double beta = ph::restitution_beta(e);
  auto acc = [&](double d, double vn) {  // vn = dδ/dt with sign: approaching > 0 here
    if (d <= 0) return 0.0;
    const auto c = ph::hertz_mindlin(es, 1.0, rs, ms, beta, d);
    return -(c.kn * d + c.cn * vn) / ms;
  };
  const double tc = ph::hertz_contact_time(es, rs, ms, v);
  const double h = tc / 200000;
  double d = 0, u = v, t = 0;
  while (true) {
    const double k1d = u, k1u = acc(d, u);
    const double k2d = u + 0.5 * h * k1u, k2u = acc(d + 0.5 * h * k1d, u + 0.5 * h * k1u);
    const double k3d = u + 0.5 * h * k2u, k3u = acc(d + 0.5 * h * k2d, u + 0.5 * h * k2u);
    const double k4d = u + h * k3u, k4u = acc(d + h * k3d, u + h * k3u);
    d += h / 6 * (k1d + 2 * k2d + 2 * k3d + k4d);
    u += h / 6 * (k1u + 2 * k2u + 2 * k3u + k4u);
    t += h;
    if (d < 0) break;
  }
  return {t, -u / v, 0};
}

double elastic_tc(double v) {
  return ph::hertz_contact_time(e_star_pp(), kR / 2, particle_mass() / 2, v);
}

}  // namespace

TEST(PairImpact, ElasticContactDurationMatchesHertzWithinTwoPercent) {
  for (double v : {0.01, 0.1, 1.0}) {
    const double tc = elastic_tc(v);
    const Impact r = pair_impact(1.0, v, tc / 60);
    EXPECT_NEAR(r.contact_time / tc, 1.0, 0.02) << "v = " << v;
    EXPECT_NEAR(r.restitution, 1.0, 0.01);
  }
}

TEST(PairImpact, DampedContactTimeMatchesFineIntegrationAndLiggghts) {
  const Impact ref = fine_reference(0.3, 0.1);
  EXPECT_NEAR(ref.restitution, 0.3, 1e-3);          // the law gives e exactly
  EXPECT_NEAR(ref.contact_time, 20.5e-6, 0.25e-6);  // LIGGGHTS: 20.5 µs
  const Impact r = pair_impact(0.3, 0.1, elastic_tc(0.1) / 60);
  EXPECT_NEAR(r.contact_time / ref.contact_time, 1.0, 0.02);
  EXPECT_GT(r.contact_time, 1.1 * elastic_tc(0.1));  // damping lengthens the contact
}

TEST(PairImpact, RestitutionWithinThreePercentAtFiftyStepsPerContact) {
  for (double v : {0.01, 0.1, 1.0}) {
    const Impact r = pair_impact(0.3, v, elastic_tc(v) / 50);
    EXPECT_NEAR(r.restitution, 0.3, 0.03 * 0.3) << "v = " << v;
  }
}

TEST(PairImpact, MomentumConservedToRoundOff) {
  const Impact r = pair_impact(0.3, 0.5, elastic_tc(0.5) / 50);
  EXPECT_LT(r.momentum_error, 1e-13);
}

namespace {

double wall_contact_time(double v) {
  return ph::hertz_contact_time(e_star_pw(), kR, particle_mass(), v);
}

// A grain dropped normally onto the floor at v; its rebound speed over v, and the tangential
// speed it picked up (none in a normal impact).
std::pair<double, double> wall_impact(double v, double dt, bool implicit = false) {
  fd::Params p = free_space(dt);
  p.open[static_cast<int>(fd::Face::kYMin)] = false;
  p.implicit_damping = implicit;
  fd::System s(p);
  s.add_particle(at(0.005, kR + 1e-7, 0.005, 0, -v, 0));
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    s.step();
    const bool c = s.diagnostics().wall_contacts > 0;
    touched |= c;
    if (touched && !c) break;
  }
  return {s.particles().vy[0] / v, s.particles().vx[0]};
}

}  // namespace

TEST(WallImpact, RestitutionWithinThreePercent) {
  const auto [e, vx] = wall_impact(0.1, wall_contact_time(0.1) / 50);
  EXPECT_NEAR(e, 0.24, 0.03 * 0.24);
  EXPECT_NEAR(vx, 0.0, 1e-15);
}

// Implicit damping (docs/dem.md "Implicit contact damping") at the same resolutions: the head-on
// pair and the wall impact within 3 % of their restitution at 50 steps per contact, as the explicit
// dashpot is, and momentum conserved to round-off (both grains of a pair share the contact's
// augmentation). The table beside it is the restitution at the presets' impact resolutions
// (screening 4, standard 6, reference 20) at 0.4 m/s, explicit against implicit (docs/dem.md):
// from 6 steps on, both within 0.02 of e; at 4 the implicit pair rebounds at 0.35 (explicit 0.29)
// and the wall at 0.31 (explicit 0.30); at 3 the explicit pair and wall gain energy (0.52, 1.07)
// and the implicit ones do not (0.35, 0.31).
TEST(ImplicitDamping, ImpactsKeepTheirRestitution) {
  for (double v : {0.01, 0.1, 1.0}) {
    const Impact r = pair_impact(0.3, v, elastic_tc(v) / 50, true);
    EXPECT_NEAR(r.restitution, 0.3, 0.03 * 0.3) << "v = " << v;
    EXPECT_LT(r.momentum_error, 1e-13) << "v = " << v;
    EXPECT_NEAR(wall_impact(v, wall_contact_time(v) / 50, true).first, 0.24, 0.03 * 0.24)
        << "v = " << v;
  }
  std::printf("steps/contact  pair e explicit  implicit  wall e explicit  implicit\n");
  for (const double n : {50.0, 20.0, 6.0, 4.0, 3.0}) {
    const double v = 0.4;
    const double pe = pair_impact(0.3, v, elastic_tc(v) / n).restitution;
    const double pi = pair_impact(0.3, v, elastic_tc(v) / n, true).restitution;
    const double we = wall_impact(v, wall_contact_time(v) / n).first;
    const double wi = wall_impact(v, wall_contact_time(v) / n, true).first;
    std::printf("%13g  %15.4f  %8.4f  %15.4f  %8.4f\n", n, pe, pi, we, wi);
    const double tol = n >= 6.0 ? 0.02 : 0.07;
    EXPECT_NEAR(pi, 0.3, tol) << n;
    EXPECT_NEAR(wi, 0.24, tol) << n;
    if (n >= 6.0) {
      EXPECT_NEAR(pe, 0.3, tol) << n;
      EXPECT_NEAR(we, 0.24, tol) << n;
    }
  }
}

// A grain touching nothing has the identity for its augmented mass: its flight, dry or under
// drag, is the explicit one to the last bit. And a grain resting on the floor under gravity rests
// at the same overlap: implicit damping changes how a contact moves, never where it is at rest.
TEST(ImplicitDamping, FreeFlightIsUnchangedAndRestIsTheSameRest) {
  const auto fly = [](bool implicit, bool coupled) {
    fd::Params p = free_space(1e-6);
    p.gravity = {0, -9.81, 0};
    p.implicit_damping = implicit;
    fd::System s(p);
    s.add_particle(at(0.005, 0.005, 0.005, 0.1, 0.02, -0.03));
    s.particles().wz[0] = 3.0;
    if (coupled) {
      s.set_coupling(true);
      s.particles().drag_k[0] = 6.0 * M_PI * 0.02 * kR;
      s.particles().ufx[0] = 0.27;
    }
    for (int k = 0; k < 2000; ++k) s.step();
    const auto& pa = s.particles();
    return std::vector<double>{pa.x[0],  pa.y[0],  pa.z[0],  pa.vx[0], pa.vy[0],
                               pa.vz[0], pa.wz[0], pa.jx[0], pa.jy[0]};
  };
  for (const bool coupled : {false, true}) EXPECT_EQ(fly(true, coupled), fly(false, coupled));

  const auto rest = [](bool implicit) {
    fd::Params p = free_space(2e-7);
    p.gravity = {0, -9.81, 0};
    p.open[static_cast<int>(fd::Face::kYMin)] = false;
    p.rolling = ph::RollingModel::kEpsd2;
    p.implicit_damping = implicit;
    fd::System s(p);
    s.add_particle(at(0.005, kR + 1e-7, 0.005, 0, -0.01, 0));
    for (int k = 0; k < 200000; ++k) s.step();
    return std::pair{kR - s.particles().y[0], std::fabs(s.particles().vy[0])};
  };
  const auto [d_explicit, v_explicit] = rest(false);
  const auto [d_implicit, v_implicit] = rest(true);
  // Hertz at rest: 4/3 E* √R δ^{3/2} = m g.
  const double d_hertz =
      std::pow(0.75 * particle_mass() * 9.81 / (e_star_pw() * std::sqrt(kR)), 2.0 / 3.0);
  EXPECT_NEAR(d_explicit / d_hertz, 1.0, 1e-6);
  EXPECT_NEAR(d_implicit / d_hertz, 1.0, 1e-6);
  EXPECT_LT(v_explicit, 1e-9);
  EXPECT_LT(v_implicit, 1e-9);
}

// A particle sliding on the floor: the friction force equals μ_w F_n exactly while it slides.
TEST(Coulomb, SlidingParticleFeelsExactlyMuTimesNormalForce) {
  const double m = particle_mass();
  const double tc = ph::hertz_contact_time(e_star_pw(), kR, m, 0.1);
  fd::Params p = free_space(tc / 50);
  p.open[static_cast<int>(fd::Face::kYMin)] = false;
  p.gravity = {0, -9.81, 0};
  fd::System s(p);
  // Resting overlap under gravity, sliding at 0.05 m/s without spin.
  const double d0 = std::pow(m * 9.81 / (4.0 / 3.0 * e_star_pw() * std::sqrt(kR)), 2.0 / 3.0);
  s.add_particle(at(0.002, kR - d0, 0.005, 0.05, 0, 0));
  int sliding_steps = 0;
  for (int k = 0; k < 200; ++k) {
    s.step();
    const auto& pa = s.particles();
    const double slip = pa.vx[0] + pa.wz[0] * (kR - (kR - pa.y[0]));  // contact point speed
    if (std::fabs(slip) > 1e-3) {
      ++sliding_steps;
      EXPECT_NEAR(std::fabs(pa.fx[0]), 0.194 * std::fabs(pa.fy[0]), 1e-12 * std::fabs(pa.fy[0]));
    }
  }
  EXPECT_GT(sliding_steps, 100);
  // The friction decelerates at μ g (plus spin-up: dv/dt = −μ g while sliding).
}

// A sphere rolling on the floor with cdt stops after d = 0.7 v0² / (μ_r g): its kinetic energy
// (1/2 + 1/5) m v0² is spent by the torque μ_r F_n R over the angle d / R.
TEST(Rolling, CdtStopDistanceMatchesTheTorqueLaw) {
  const double m = particle_mass();
  const double tc = ph::hertz_contact_time(e_star_pw(), kR, m, 0.1);
  fd::Params p = free_space(tc / 20);
  p.open[static_cast<int>(fd::Face::kYMin)] = false;
  p.gravity = {0, -9.81, 0};
  p.rolling = ph::RollingModel::kCdt;
  p.pw.rolling_friction = 0.05;
  fd::System s(p);
  const double d0 = std::pow(m * 9.81 / (4.0 / 3.0 * e_star_pw() * std::sqrt(kR)), 2.0 / 3.0);
  const double v0 = 0.01;
  auto pi = at(0.001, kR - d0, 0.005, v0, 0, 0);
  fd::ParticleInit q = pi;
  s.add_particle(q);
  s.particles().wz[0] = -v0 / (kR - d0);  // rolling without slip
  const double x0 = s.particles().x[0];
  for (int k = 0; k < 400000 && std::fabs(s.particles().vx[0]) > 1e-6 * v0; ++k) {
    s.step();
    if (k > 10 && s.particles().vx[0] <= 0) break;
  }
  const double expected = 0.7 * v0 * v0 / (0.05 * 9.81);
  EXPECT_NEAR((s.particles().x[0] - x0) / expected, 1.0, 0.03);
}

// At rest on the floor with a little spin, cdt flips the spin every step and never settles;
// epsd2's spring brings it to rest.
TEST(Rolling, CdtChattersAtRestAndEpsd2DoesNot) {
  auto chatter = [](ph::RollingModel model, double* late_spin) {
    const double m = particle_mass();
    const double tc = ph::hertz_contact_time(e_star_pw(), kR, m, 0.1);
    fd::Params p = free_space(tc / 20);
    p.open[static_cast<int>(fd::Face::kYMin)] = false;
    p.gravity = {0, -9.81, 0};
    p.rolling = model;
    p.pw.rolling_friction = 0.1;
    fd::System s(p);
    const double d0 = std::pow(m * 9.81 / (4.0 / 3.0 * e_star_pw() * std::sqrt(kR)), 2.0 / 3.0);
    s.add_particle(at(0.005, kR - d0, 0.005));
    s.particles().wx[0] = 0.5;  // spin about the x axis, rolling along z
    int flips = 0;
    double prev = s.particles().wx[0];
    *late_spin = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
      s.step();
      const double w = s.particles().wx[0];
      if (k >= n - 2000) {
        if (w * prev < 0) ++flips;
        *late_spin = std::max(*late_spin, std::fabs(w));
      }
      prev = w;
    }
    return flips;
  };
  double w_cdt = 0, w_epsd2 = 0;
  const int f_cdt = chatter(ph::RollingModel::kCdt, &w_cdt);
  const int f_epsd2 = chatter(ph::RollingModel::kEpsd2, &w_epsd2);
  EXPECT_GT(f_cdt, 1000);   // flips nearly every step
  EXPECT_LT(f_epsd2, 100);  // a smooth, decaying oscillation
  EXPECT_LT(w_epsd2, 0.1 * w_cdt);
}

TEST(TimeStep, RayleighAndHertzLimits) {
  fd::Params p;
  const auto lim = fd::choose_time_step(p, 2e-4, 1.0);
  EXPECT_NEAR(lim.rayleigh_s, 3.23e-6, 0.03e-6);
  EXPECT_NEAR(lim.chosen_s, std::min(0.3 * lim.rayleigh_s, lim.hertz_s / 10), 1e-18);
  EXPECT_FALSE(lim.fixed);
  p.dt = 3e-6;
  EXPECT_EQ(fd::choose_time_step(p, 2e-4, 1.0).chosen_s, 3e-6);
}

// A coated grain adhered to the floor (the calibration coating's K, face adhesion, full
// softening) and dragged by a 20 mPa·s fluid at 0.27 m/s rolls at 0.0941 m/s with the dashpot
// explicit, the same to 0.1 % from 3 to 40 steps per adhesive contact (at 1.5 the explicit grain
// walks on its jitter, 0.105 m/s). With it implicit it rolls at that speed at every step, 1.5
// included: rolling without slip is the motion the tangential dashpot does not resist, and each
// grain's block (translation and spin coupled through the slip) leaves it alone. The diagonal
// augmentation of 82c80ff held it back at first order in the step (0.0906 m/s at 5 steps, 0.0804
// at 1.5), which moved the calibration scene's transport (docs/dem.md "Implicit contact damping").
TEST(ImplicitDamping, AnAdheredGrainRollingUnderFlowRollsAtTheExplicitSpeed) {
  fd::Adhesion coating;
  coating.enabled = true;
  coating.k = 6.37e6;
  coating.softening = false;
  coating.wall = true;
  const auto roll = [&](double n, bool implicit) {
    fd::Params q;
    q.adhesion = coating;
    fd::Params p = free_space(fd::choose_time_step(q, kR, 1e-3, 1e3, 1e-3, n).chosen_s);
    p.open[static_cast<int>(fd::Face::kYMin)] = false;
    p.adhesion = coating;
    p.rolling = ph::RollingModel::kEpsd2;
    p.pw = {0.24, 0.194, 0.005};
    p.implicit_damping = implicit;
    fd::System s(p);
    s.add_particle(at(0.002, kR - 6.5e-7, 0.005));
    s.set_coupling(true);
    auto& pa = s.particles();
    const auto steps = static_cast<int>(5e-3 / p.dt);
    for (int k = 0; k < steps; ++k) {
      pa.drag_k[0] = 6.0 * M_PI * 0.02 * kR;
      pa.ufx[0] = 0.27;
      s.step();
    }
    return pa.vx[0];
  };
  const double v = roll(5.0, false);
  EXPECT_NEAR(v, 0.0941, 5e-4);
  std::printf("steps/adh  explicit [m/s]  implicit [m/s]\n");
  for (const double n : {40.0, 20.0, 5.0, 3.0, 1.5}) {
    const double ve = roll(n, false), vi = roll(n, true);
    std::printf("%9g  %14.5f  %14.5f\n", n, ve, vi);
    EXPECT_NEAR(vi / v, 1.0, 1e-3) << n;
    if (n >= 3.0) {
      EXPECT_NEAR(ve / v, 1.0, 1e-3) << n;
    }
  }
}
