// Collisions, friction and rolling integrated by dem::System, against closed forms, a fine-step
// integration of the same force law, and LIGGGHTS 3.8 measurements (peers/liggghts/NOTES.md).
#include <cmath>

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

// Head-on pair at relative speed v; the contact lasts the steps with δ > 0.
Impact pair_impact(double e, double v, double dt) {
  fd::Params p = free_space(dt);
  p.pp.restitution = e;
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

TEST(WallImpact, RestitutionWithinThreePercent) {
  const double v = 0.1;
  const double m = particle_mass();
  const double tc = ph::hertz_contact_time(e_star_pw(), kR, m, v);
  fd::Params p = free_space(tc / 50);
  p.open[static_cast<int>(fd::Face::kYMin)] = false;
  fd::System s(p);
  s.add_particle(at(0.005, kR + 1e-7, 0.005, 0, -v, 0));
  bool touched = false;
  for (int k = 0; k < 100000; ++k) {
    s.step();
    const bool c = s.diagnostics().wall_contacts > 0;
    touched |= c;
    if (touched && !c) break;
  }
  EXPECT_NEAR(s.particles().vy[0] / v, 0.24, 0.03 * 0.24);
  EXPECT_NEAR(s.particles().vx[0], 0.0, 1e-15);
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
