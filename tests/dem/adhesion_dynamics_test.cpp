// Coating adhesion in the integrated system: equilibrium overlap, coating off, clusters under
// gravity.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/timestep.hpp"

#include "test_scenes.hpp"

namespace fd = fracopt::dem;
namespace ph = fracopt::physics;
using namespace fracopt::dem::testing;

namespace {

// Two particles touching at rest, adhesion on; returns the overlap after the damped approach.
double settled_overlap(fd::Adhesion adh, double start_overlap, int steps, double dt) {
  fd::Params p = free_space(dt);
  p.adhesion = adh;
  fd::System s(p);
  s.add_particle(at(0.005 - kR + 0.5 * start_overlap, 0.005, 0.005));
  s.add_particle(at(0.005 + kR - 0.5 * start_overlap, 0.005, 0.005));
  s.run(steps);
  const auto& pa = s.particles();
  return 2 * kR - std::fabs(pa.x[1] - pa.x[0]);
}

double closed_form_sjkr_overlap(double k) {
  double lo = 1e-12, hi = 1e-4;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    const double net = ph::hertz_elastic_force(e_star_pp(), kR / 2, mid) -
                       k * ph::sjkr_lens_area(kR, kR, 2 * kR - mid);
    (net < 0 ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

// LIGGGHTS sjkr k = 1e6 Pa: δ_eq = 1.249e-7 m (NOTES.md); the paper form with K = 2k agrees to
// O(δ/R).
TEST(Adhesion, EquilibriumOverlapMatchesClosedFormAndLiggghts) {
  const double dt = 1e-7;
  fd::Adhesion sjkr;
  sjkr.enabled = true;
  sjkr.k = 1e6;
  sjkr.area = ph::AdhesionArea::kSjkrLens;
  sjkr.softening = false;
  const double d_sjkr = settled_overlap(sjkr, 1e-9, 4000, dt);
  EXPECT_NEAR(d_sjkr / 1.249e-7, 1.0, 0.005);
  EXPECT_NEAR(d_sjkr / closed_form_sjkr_overlap(1e6), 1.0, 1e-3);
  fd::Adhesion paper = sjkr;
  paper.area = ph::AdhesionArea::kPaper;
  paper.k = 2e6;
  EXPECT_NEAR(settled_overlap(paper, 1e-9, 4000, dt) / 1.249e-7, 1.0, 0.005);
  // Softening halves the pull: P/P_max = 1/2 at the pair.
  paper.softening = true;
  paper.law.time_scale = 0.0;
  paper.law.age_at_inlet_min = std::exp((0.5 * 39.96218 - 22.435) / 7.6118);
  const double half = settled_overlap(paper, 1e-9, 4000, dt);
  EXPECT_NEAR(half / closed_form_sjkr_overlap(0.5e6), 1.0, 0.01);
}

TEST(Adhesion, CoatingOffSeparates) {
  fd::Adhesion off;
  off.enabled = false;
  off.k = 1e6;
  // Start at the adhesive equilibrium overlap: without the coating Hertz pushes them apart.
  EXPECT_LT(settled_overlap(off, 1.249e-7, 4000, 1e-7), 0.0);
  fd::Adhesion on = off;
  on.enabled = true;
  on.area = ph::AdhesionArea::kSjkrLens;
  on.softening = false;
  EXPECT_GT(settled_overlap(on, 1.249e-7, 4000, 1e-7), 0.0);
}

namespace {

// A vertical chain of n particles hanging under an anchored (sleeping) particle. The pull-off
// force of one contact, max over δ of KπR*δ − 4/3 E*√R* δ^{3/2}, is 4 (KπR*)³ / (27 c²) with
// c = 4/3 E* √R*; the top contact carries n m g.
std::size_t hanging_chain(int n, double pull_off_over_weight) {
  const double m = particle_mass();
  const double c = 4.0 / 3.0 * e_star_pp() * std::sqrt(kR / 2);
  const double f_po = pull_off_over_weight * n * m * 9.81;
  const double a = std::cbrt(27.0 * c * c * f_po / 4.0);  // KπR*
  fd::Params p = free_space(5e-8);
  p.gravity = {0, -9.81, 0};
  p.adhesion.enabled = true;
  p.adhesion.k = a / (M_PI * kR / 2);
  p.adhesion.softening = false;
  fd::System s(p);
  const double d_eq = std::pow(a / c, 2);  // adhesive equilibrium without load
  for (int i = 0; i <= n; ++i) s.add_particle(at(0.005, 0.008 - i * (2 * kR - d_eq), 0.005));
  s.particles().sleeping[0] = 1;
  s.run(20000);  // 1 ms: far longer than the contact oscillation (~µs)
  const auto cl = s.clusters();
  return cl.sizes[cl.label[0]];
}

// The "resting" reading (issue 16, docs/dem.md): K from δ_n,max = the adhesive equilibrium of the
// pair, F_vis,max = 1e-5 N as in designs/paper-base-case.json, at full softening (ages past the
// 10-minute saturation, so P/P_max = 1).
fd::Adhesion resting_coating(double f_vis_max) {
  fd::Adhesion a;
  a.enabled = true;
  const double r_star = kR / 2;
  a.k = ph::adhesion_k_from_max(f_vis_max, r_star,
                                ph::resting_reference_overlap(f_vis_max, e_star_pp(), r_star));
  a.softening = true;
  a.law.age_at_inlet_min = 20;
  return a;
}

// A chain of n under an anchored grain, the coating above, gravity g_eff.
std::size_t hanging_resting_chain(int n, double g_eff) {
  fd::Params p = free_space(5e-8);
  p.gravity = {0, -g_eff, 0};
  p.adhesion = resting_coating(1e-5);
  fd::System s(p);
  const double d_eq = ph::resting_reference_overlap(1e-5, e_star_pp(), kR / 2);
  for (int i = 0; i <= n; ++i) s.add_particle(at(0.005, 0.008 - i * (2 * kR - d_eq), 0.005));
  s.particles().sleeping[0] = 1;
  s.run(20000);  // 1 ms against a contact period of about 30 µs
  const auto cl = s.clusters();
  return cl.sizes[cl.label[0]];
}

}  // namespace

// The reading's own definition: a pair left to rest at full softening settles at δ_n,max, where
// the adhesion acting is F_vis,max. Hand: δ_n,max = (3e-5 / (4 · 1.3333e8 · √1e-4))^{2/3}
// = 3.163e-8 m (physics AdhesionResting.*).
TEST(Adhesion, PairAtRestUnderTheRestingReadingFeelsTheMaximumForce) {
  const fd::Adhesion a = resting_coating(1e-5);
  const double d = settled_overlap(a, 1e-9, 20000, 1e-7);
  EXPECT_NEAR(d / 3.1629e-8, 1.0, 0.005);
  EXPECT_NEAR(ph::paper_adhesion_force(a.k, kR / 2, d, 1.0) / 1e-5, 1.0, 0.005);
}

// docs/dem.md: the bond's pull-off is 4/27 F_vis,max = 1.48e-6 N, 3.76 submerged grain weights
// (3.94e-7 N in water). Submerged weight is the weight under g (ρ_p − ρ_f)/ρ_p = 5.351 m/s²: one
// bond holds a chain of three (pull-off 1.25 × their weight) and lets a chain of four go (0.94 ×),
// so pull-off / W lies in (3, 4).
TEST(Adhesion, RestingBondHoldsAboutFourSubmergedGrainWeights) {
  const double g_submerged = 9.81 * (2200.0 - 1000.0) / 2200.0;
  EXPECT_EQ(hanging_resting_chain(3, g_submerged), 4u);
  EXPECT_LT(hanging_resting_chain(4, g_submerged), 5u);
}

TEST(Adhesion, ClusterHoldsAgainstGravityOnlyWhenPullOffExceedsWeight) {
  EXPECT_EQ(hanging_chain(5, 3.0), 6u);  // the whole chain stays stuck to the anchor
  EXPECT_LT(hanging_chain(5, 0.5), 6u);  // the top contact gives way
}

// A strong coating makes the resting contact stiff: the pair oscillates about δ_eq with the net
// stiffness S − Kc = 0.5 K c (S = 1.5 K c, the Hertz stiffness there), whatever E* is. The
// measured period pins physics::adhesive_contact_time (π √(m*/S)), and choose_time_step must then
// take the step from it, not from the impact.
// cdt's torque is μ_r times the elastic Hertz force, and an adhered contact carries the Hertz force
// that balances the coating at δ_eq, thousands of grain weights. The spin a resting adhered pair
// keeps is then the torque's one-step kick, α dt with α = μ_r F_H R* / I: at F_vis,max = 1e-4 N,
// μ_r = 0.1 and the automatic step that is a grain surface speed of millimetres per second, so a
// packing never falls under the 1 mm/s settle speed (docs/calibration.md). A pair started with a
// small spin: cdt pumps it up to the kick; epsd2's spring (no dashpot) keeps the small spin.
TEST(Adhesion, AdheredPairChattersUnderCdtAtTheAdhesiveLoadAndRestsUnderEpsd2) {
  const double k = 6.37e6;  // F_vis,max = 1e-4 N
  const double r_star = kR / 2;
  double lo = 1e-12, hi = 1e-5;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    const double net = ph::hertz_elastic_force(e_star_pp(), r_star, mid) -
                       ph::paper_adhesion_force(k, r_star, mid, 1.0);
    (net < 0 ? lo : hi) = mid;
  }
  const double f_hertz = ph::hertz_elastic_force(e_star_pp(), r_star, lo);
  const double weight = particle_mass() * 9.81;
  EXPECT_GT(f_hertz / weight, 1000.0);

  fd::Params q;
  q.adhesion.enabled = true;
  q.adhesion.k = k;
  const double dt = fd::choose_time_step(q, kR, 0.4, 0.93, 6).chosen_s;
  const double inertia = 0.4 * particle_mass() * kR * kR;
  const double mu_r = 0.1;
  const double kick = mu_r * f_hertz * r_star / inertia * dt;  // spin change per step [rad/s]

  const double spin0 = 0.05 * kick;
  auto late_spin = [&](ph::RollingModel model) {
    fd::Params p = free_space(dt);
    p.adhesion = q.adhesion;
    p.adhesion.softening = false;
    p.rolling = model;
    p.pp.rolling_friction = mu_r;
    fd::System s(p);
    s.add_particle(at(0.005 - kR + 0.5 * lo, 0.005, 0.005));
    s.add_particle(at(0.005 + kR - 0.5 * lo, 0.005, 0.005));
    s.particles().wz[0] = spin0;  // rolling on each other, no slip at the contact
    s.particles().wz[1] = -spin0;
    double spin = 0.0;
    for (int step = 0; step < 20000; ++step) {
      s.step();
      if (step >= 18000) spin = std::max(spin, std::fabs(s.particles().wz[0]));
    }
    return spin;
  };
  const double cdt = late_spin(ph::RollingModel::kCdt);
  const double epsd2 = late_spin(ph::RollingModel::kEpsd2);
  EXPECT_GT(cdt, 0.3 * kick);
  EXPECT_LT(cdt, 2.0 * kick);
  EXPECT_GT(cdt * kR, 1e-3) << "surface speed of the chatter [m/s]";
  EXPECT_LE(epsd2, 1.01 * spin0);
}

TEST(Adhesion, StrongCoatingOscillatesAtItsStiffnessAndSetsTheStep) {
  const double k = 6.37e6;  // F_vis,max = 1e-4 N at δ_n,max = 0.05 µm, paper area
  const double c = M_PI * kR / 2;
  const double m_star = particle_mass() / 2;
  const double t_adh = ph::adhesive_contact_time(k, c, m_star);
  const double dt = t_adh / 200;
  fd::Params p = free_space(dt);
  p.pp.restitution = 1.0;  // undamped, to time the oscillation
  p.adhesion.enabled = true;
  p.adhesion.k = k;
  p.adhesion.softening = false;
  // δ_eq by bisection on the full force law, then start 5 % above it.
  double lo = 1e-12, hi = 1e-5;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    const double net = ph::hertz_elastic_force(e_star_pp(), kR / 2, mid) -
                       ph::paper_adhesion_force(k, kR / 2, mid, 1.0);
    (net < 0 ? lo : hi) = mid;
  }
  const double d_eq = lo;
  const double d0 = 1.05 * d_eq;
  fd::System s(p);
  s.add_particle(at(0.005 - kR + 0.5 * d0, 0.005, 0.005));
  s.add_particle(at(0.005 + kR - 0.5 * d0, 0.005, 0.005));
  // Time the first two upward crossings of δ_eq (one full period).
  std::vector<double> crossings;
  double prev = d0 - d_eq;
  for (int step = 1; step < 4000 && crossings.size() < 3; ++step) {
    s.step();
    const auto& pa = s.particles();
    const double now = (2 * kR - std::fabs(pa.x[1] - pa.x[0])) - d_eq;
    if (prev < 0 && now >= 0) crossings.push_back(step * dt);
    prev = now;
  }
  ASSERT_EQ(crossings.size(), 3u);
  const double period = crossings[2] - crossings[1];
  const double predicted = 2 * M_PI * std::sqrt(m_star / (0.5 * k * c));
  EXPECT_NEAR(period / predicted, 1.0, 0.03);
  EXPECT_NEAR(t_adh, predicted / (2 * std::sqrt(3.0)), 1e-12 * predicted);

  fd::Params q;
  q.adhesion = p.adhesion;
  const auto lim = fd::choose_time_step(q, kR, 0.4, 0.93, 6);
  EXPECT_LT(lim.adhesion_s, lim.hertz_s);
  EXPECT_NEAR(lim.chosen_s, std::min(0.93 * lim.rayleigh_s, lim.adhesion_s / 6), 1e-18);
  EXPECT_NEAR(lim.adhesion_s, t_adh / std::sqrt(6.0), 1e-15);
  q.adhesion.enabled = false;
  EXPECT_TRUE(std::isinf(fd::choose_time_step(q, kR, 0.4).adhesion_s));
}
