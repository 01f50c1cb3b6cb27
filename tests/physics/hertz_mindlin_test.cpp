// Hertz–Mindlin, adhesion and softening laws against their closed forms and LIGGGHTS values.
#include "fracopt/physics/hertz_mindlin.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/rolling.hpp"
#include "fracopt/physics/softening.hpp"

namespace ph = fracopt::physics;

namespace {
// Table 1 proppant: G = 100 MPa, ν = 0.25 → E = 250 MPa; d = 0.4 mm.
const double kE = ph::youngs_from_shear(1e8, 0.25);
const double kEs = ph::effective_youngs(kE, 0.25, kE, 0.25);
const double kGs = ph::effective_shear(kE, 0.25, kE, 0.25);
const double kR = 2e-4;
}  // namespace

TEST(HertzMindlin, EffectiveModuliMatchLiggghtsConvention) {
  EXPECT_DOUBLE_EQ(kE, 2.5e8);
  EXPECT_NEAR(kEs, 2.5e8 / (2 * (1 - 0.0625)), 1e-6);
  EXPECT_NEAR(kGs, 2.5e8 / (4 * 1.75 * 1.25), 1e-6);
}

TEST(HertzMindlin, ForceOverlapCurveIsThreeHalvesPowerWithStiffnessSn) {
  const double rs = kR / 2;
  for (double d : {1e-9, 1e-8, 1e-7, 1e-6}) {
    const auto c = ph::hertz_mindlin(kEs, kGs, rs, 1e-8, 0.0, d);
    EXPECT_NEAR(c.kn * d, 4.0 / 3.0 * kEs * std::sqrt(rs) * std::pow(d, 1.5), 1e-12 * c.kn * d);
    // S_n = 2E*√(R*δ) is the tangent stiffness dF/dδ of the elastic force.
    const double h = d * 1e-5;
    const double dfdd =
        (ph::hertz_elastic_force(kEs, rs, d + h) - ph::hertz_elastic_force(kEs, rs, d - h)) /
        (2 * h);
    EXPECT_NEAR(dfdd, 2.0 * kEs * std::sqrt(rs * d), 1e-6 * dfdd);
    EXPECT_DOUBLE_EQ(c.kt, 8.0 * kGs * std::sqrt(rs * d));
    EXPECT_EQ(c.cn, 0.0);  // e = 1: no damping
  }
  // Doubling the overlap multiplies the force by 2^{3/2}.
  EXPECT_NEAR(ph::hertz_elastic_force(kEs, rs, 2e-7) / ph::hertz_elastic_force(kEs, rs, 1e-7),
              std::pow(2.0, 1.5), 1e-12);
}

TEST(HertzMindlin, BetaFromRestitution) {
  EXPECT_DOUBLE_EQ(ph::restitution_beta(1.0), 0.0);
  const double b = ph::restitution_beta(0.3);
  EXPECT_NEAR(b, std::log(0.3) / std::sqrt(std::log(0.3) * std::log(0.3) + M_PI * M_PI), 1e-15);
  EXPECT_LT(b, 0.0);
}

TEST(HertzMindlin, CoulombCapIsExactAndHistoryRescaled) {
  const auto c = ph::hertz_mindlin(kEs, kGs, 1e-4, 1e-8, ph::restitution_beta(0.3), 1e-7);
  double xi[3] = {1e-6, -2e-6, 0.0};
  const double vt[3] = {0.01, 0.0, 0.0};
  double ft[3];
  const double fn = 1e-5;
  ASSERT_TRUE(ph::tangential_force(c, xi, vt, fn, 0.5, ft));
  EXPECT_NEAR(std::hypot(ft[0], ft[1], ft[2]), 0.5 * fn, 1e-18);
  // The displacement is rescaled onto the cap: −kt ξ = F_t.
  EXPECT_NEAR(-c.kt * xi[0], ft[0], 1e-18);
  // Below the cap: spring plus damping.
  double xi2[3] = {1e-12, 0, 0};
  ASSERT_FALSE(ph::tangential_force(c, xi2, vt, fn, 0.5, ft));
  EXPECT_NEAR(ft[0], -c.kt * 1e-12 - c.ct * 0.01, 1e-18);
}

TEST(HertzMindlin, ContactTimeAndRayleighTimeOfThePaperProppant) {
  const double m = 2200 * 4.0 / 3.0 * M_PI * kR * kR * kR;
  // LIGGGHTS NOTES: elastic Hertz time at 0.1 m/s is 17.15 µs; T_R = 3.2e-6 s.
  EXPECT_NEAR(ph::hertz_contact_time(kEs, kR / 2, m / 2, 0.1), 17.15e-6, 0.05e-6);
  EXPECT_NEAR(ph::rayleigh_time(kR, 2200, 1e8, 0.25), 3.23e-6, 0.03e-6);
}

TEST(Adhesion, SjkrLensEqualsPaperFormWithRForEqualSpheres) {
  for (double d : {1e-8, 1e-7, 1e-6}) {
    const double lens = ph::sjkr_lens_area(kR, kR, 2 * kR - d);
    EXPECT_NEAR(lens, M_PI * (kR * d - d * d / 4), 1e-9 * lens);
    // The paper's area uses R* = R/2: half of sjkr to O(δ/R).
    EXPECT_NEAR(ph::paper_adhesion_area(kR / 2, d) / lens, 0.5, d / kR);
  }
  EXPECT_EQ(ph::sjkr_lens_area(kR, kR, 2 * kR + 1e-9), 0.0);
  EXPECT_NEAR(ph::sjkr_wall_area(kR, 1e-7), M_PI * (2 * kR * 1e-7 - 1e-14), 1e-25);
}

TEST(Adhesion, KFromMaximumForceReproducesIt) {
  const double k = ph::adhesion_k_from_max(1e-5, 1e-4, 5e-8);
  EXPECT_NEAR(ph::paper_adhesion_force(k, 1e-4, 5e-8, 1.0), 1e-5, 1e-18);
  EXPECT_NEAR(ph::paper_adhesion_force(k, 1e-4, 5e-8, 0.5), 0.5e-5, 1e-18);
}

// The equilibrium overlap where Hertz repulsion equals sjkr cohesion, against LIGGGHTS 3.8's
// measured values (NOTES.md): root of 4/3 E* √R* δ^1.5 = k π (R δ − δ²/4).
TEST(Adhesion, SjkrEquilibriumOverlapMatchesLiggghts) {
  const struct { double k, delta; } cases[] = {{1e6, 1.249e-7}, {3e6, 1.121e-6}, {1e7, 1.212e-5}};
  for (const auto& c : cases) {
    double lo = 1e-12, hi = 1e-4;
    for (int it = 0; it < 200; ++it) {
      const double mid = std::sqrt(lo * hi);
      const double net = ph::hertz_elastic_force(kEs, kR / 2, mid) -
                         c.k * ph::sjkr_lens_area(kR, kR, 2 * kR - mid);
      (net < 0 ? lo : hi) = mid;
    }
    EXPECT_NEAR(lo, c.delta, 0.002 * c.delta) << "k = " << c.k;
  }
}

TEST(Softening, PenetrationDegreeAtZeroOneTenSixtyMinutes) {
  ph::SofteningLaw s;         // a = 7.6118, b = 22.435, saturation 10 min
  s.time_scale = 1.0 / 60.0;  // one model second = one second of softening
  EXPECT_EQ(ph::penetration_degree(s, 0.0), 0.0);
  EXPECT_NEAR(ph::penetration_degree(s, 60.0), 22.435, 1e-12);
  const double p10 = 7.6118 * std::log(10.0) + 22.435;
  EXPECT_NEAR(p10, 39.962, 1e-3);
  EXPECT_NEAR(ph::penetration_degree(s, 600.0), p10, 1e-12);
  EXPECT_NEAR(ph::penetration_degree(s, 3600.0), p10, 1e-12);  // clamped at P_max
  EXPECT_NEAR(ph::penetration_ratio(s, 3600.0), 1.0, 1e-15);
  // Without the clamp P(60 min) would be 53.60.
  s.saturation_min = 120;
  EXPECT_NEAR(ph::penetration_degree(s, 3600.0), 7.6118 * std::log(60.0) + 22.435, 1e-12);
  // Short times: a ln t + b < 0 below e^{-b/a} ≈ 0.0525 min is clamped to 0.
  EXPECT_EQ(ph::penetration_degree(s, 0.05 * 60.0 * 0.9), 0.0);
  EXPECT_GT(ph::penetration_degree(s, 0.06 * 60.0), 0.0);
}

TEST(Softening, TimeScaleAndInletAge) {
  ph::SofteningLaw s;  // 2 softening minutes per model second
  EXPECT_NEAR(ph::penetration_degree(s, 0.5), 22.435, 1e-12);  // 1 min
  EXPECT_NEAR(ph::penetration_ratio(s, 5.0), 1.0, 1e-15);      // 10 min: saturated
  s.age_at_inlet_min = 10;
  EXPECT_NEAR(ph::penetration_ratio(s, 0.0), 1.0, 1e-15);
}

TEST(Rolling, CdtOpposesSpinAndDropsTorsion) {
  const double en[3] = {0, 1, 0};
  const double wr[3] = {3.0, 5.0, -4.0};  // the torsion part (along e_n) is ignored
  double m[3];
  ph::cdt_torque(wr, en, 2e-6, 0.1, 1e-4, m);
  EXPECT_NEAR(std::hypot(m[0], m[1], m[2]), 0.1 * 2e-6 * 1e-4, 1e-20);
  EXPECT_EQ(m[1], 0.0);
  EXPECT_LT(m[0] * wr[0] + m[2] * wr[2], 0.0);
}

TEST(Rolling, Epsd2SpringIsCappedAtMuRFnR) {
  const double en[3] = {0, 1, 0};
  const double wr[3] = {100.0, 0, 0};
  double h[3] = {0, 0, 0}, m[3];
  ph::epsd2_torque(h, wr, en, 10.0, 1e-5, 0.1, 1e-4, 1e-6, m);
  EXPECT_NEAR(m[0], -10.0 * 1e-8 * 100.0 * 1e-6, 1e-22);  // k_r ω dt below the cap
  for (int i = 0; i < 1000000; ++i) ph::epsd2_torque(h, wr, en, 10.0, 1e-5, 0.1, 1e-4, 1e-6, m);
  EXPECT_NEAR(std::fabs(m[0]), 0.1 * 1e-5 * 1e-4, 1e-22);
}
