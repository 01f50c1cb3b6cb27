// Coating adhesion in the integrated system: equilibrium overlap, coating off, clusters under
// gravity.
#include <cmath>

#include <gtest/gtest.h>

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

}  // namespace

TEST(Adhesion, ClusterHoldsAgainstGravityOnlyWhenPullOffExceedsWeight) {
  EXPECT_EQ(hanging_chain(5, 3.0), 6u);  // the whole chain stays stuck to the anchor
  EXPECT_LT(hanging_chain(5, 0.5), 6u);  // the top contact gives way
}
