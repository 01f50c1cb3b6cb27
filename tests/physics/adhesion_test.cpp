// The "resting" reading of eq (9) (issue 16): δ_n,max is the adhesive equilibrium overlap, so
// F_vis,max is the adhesion of a resting contact; its pull-off, and both under the fidelity's
// stiffness scaling. Numbers by hand for the paper's base case (designs/paper-base-case.json:
// 0.4 mm grains, G = 100 MPa, ν = 0.25, F_vis,max = 1e-5 N, 2200 kg/m³ in water).
#include "fracopt/physics/adhesion.hpp"

#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fracopt/physics/hertz_mindlin.hpp"

namespace ph = fracopt::physics;

namespace {

// E = 2G(1 + ν) = 250 MPa; E* = E / (2 (1 − ν²)) = 250 / 1.875 = 133.333 MPa; R* = R/2 = 0.1 mm.
constexpr double kEStar = 250e6 / 1.875;
constexpr double kRStar = 1e-4;
constexpr double kFMax = 1e-5;

// The overlap where Hertz (E*, R*) balances the paper's adhesion K π (R*δ − δ²/4), by bisection
// on a log scale: an independent check of the closed forms.
double rest_overlap_by_bisection(double e_star, double r_star, double k) {
  double lo = 1e-12, hi = 1e-5;
  for (int it = 0; it < 200; ++it) {
    const double mid = std::sqrt(lo * hi);
    const bool attract = ph::hertz_elastic_force(e_star, r_star, mid) <
                         ph::paper_adhesion_force(k, r_star, mid, 1.0);
    (attract ? lo : hi) = mid;
  }
  return lo;
}

}  // namespace

// δ_n,max = (3F / (4 E* √R*))^{2/3} = (3e-5 / (4 · 1.33333e8 · 0.01))^{2/3} = (5.625e-12)^{2/3}
// = 3.16287e-8 m (0.0316 µm, where the schema's fixed choice was 0.05 µm).
TEST(AdhesionResting, ReferenceOverlapIsTheAdhesiveEquilibrium) {
  const double d = ph::resting_reference_overlap(kFMax, kEStar, kRStar);
  EXPECT_NEAR(d, 3.16287e-8, 1e-12);
  // Hertz balances F_vis,max there exactly, and K of eq (9) makes the adhesion F_vis,max there.
  EXPECT_NEAR(ph::hertz_elastic_force(kEStar, kRStar, d) / kFMax, 1.0, 1e-12);
  const double k = ph::adhesion_k_from_max(kFMax, kRStar, d);
  EXPECT_NEAR(k, 1.006475e6, 1.0);  // 1e-5 / (π (1e-4 · 3.16287e-8 − δ²/4)) Pa
  EXPECT_NEAR(ph::paper_adhesion_force(k, kRStar, d, 1.0) / kFMax, 1.0, 1e-12);
  // It is the only positive root of Hertz − adhesion: attractive below, repulsive above.
  auto net = [&](double x) {
    return ph::hertz_elastic_force(kEStar, kRStar, x) - ph::paper_adhesion_force(k, kRStar, x, 1);
  };
  EXPECT_LT(net(0.99 * d), 0.0);
  EXPECT_GT(net(1.01 * d), 0.0);
}

// With K from the resting reading, K c = F/δ and 4/3 E*√R* = F/δ^{3/2}, so the pull-off
// 4 (Kc)³ / (27 (4/3 E*√R*)²) = (4/27) F_vis,max = 1.4815e-6 N whatever the materials. A grain's
// submerged weight 4/3 π (2e-4)³ · 1200 · 9.81 = 3.9448e-7 N: the bond holds 3.76 grain weights
// (docs/dem.md), where the fixed 0.05 µm held 0.95 (docs/calibration.md's table).
TEST(AdhesionResting, PullOffIsFourTwentySeventhsOfTheMaximumForce) {
  const double d = ph::resting_reference_overlap(kFMax, kEStar, kRStar);
  const double k = ph::adhesion_k_from_max(kFMax, kRStar, d);
  const double pull_off = ph::adhesive_pull_off_force(k, kRStar, kEStar);
  EXPECT_NEAR(pull_off / kFMax, 4.0 / 27.0, 1e-3);  // to O(δ/R*) = 3e-4
  // The largest tension of the law itself, scanned: the closed form is its maximum.
  double scanned = 0.0;
  for (int i = 1; i < 20000; ++i) {
    const double x = d * i / 10000.0;
    scanned = std::max(scanned, ph::paper_adhesion_force(k, kRStar, x, 1.0) -
                                    ph::hertz_elastic_force(kEStar, kRStar, x));
  }
  EXPECT_NEAR(scanned / pull_off, 1.0, 1e-3);
  const double weight = 4.0 / 3.0 * std::numbers::pi * 8e-12 * 1200.0 * 9.81;
  EXPECT_NEAR(weight, 3.9448e-7, 1e-11);
  EXPECT_NEAR(pull_off / weight, 3.756, 0.005);
  // The old fixed 0.05 µm at the same force: K = 6.367e5 Pa, pull-off 0.951 grain weights.
  const double k_old = ph::adhesion_k_from_max(kFMax, kRStar, 0.05e-6);
  EXPECT_NEAR(ph::adhesive_pull_off_force(k_old, kRStar, kEStar) / weight, 0.951, 0.002);
}

// The fidelity's soft contacts: E* → s E*, K → s^{2/3} K keep the force at the adhesive
// equilibrium and the pull-off; the overlap grows by s^{−2/3}.
TEST(AdhesionResting, ForceAtRestAndPullOffSurviveStiffnessScaling) {
  const double d = ph::resting_reference_overlap(kFMax, kEStar, kRStar);
  const double k = ph::adhesion_k_from_max(kFMax, kRStar, d);
  for (double s : {1.0, 0.25, 0.1}) {  // to O(s^{-2/3} δ/R*): 4e-4 at s = 0.1
    const double e = kEStar * s;
    const double ks = k * std::pow(s, 2.0 / 3.0);
    // The equilibrium of the scaled pair, by bisection.
    const double lo = rest_overlap_by_bisection(e, kRStar, ks);
    EXPECT_NEAR(lo / (d * std::pow(s, -2.0 / 3.0)), 1.0, 1e-3) << s;
    EXPECT_NEAR(ph::paper_adhesion_force(ks, kRStar, lo, 1.0) / kFMax, 1.0, 1e-3) << s;
    EXPECT_NEAR(ph::adhesive_pull_off_force(ks, kRStar, e) / (4.0 / 27.0 * kFMax), 1.0, 1e-3) << s;
  }
}

// The resting overlap of any adhesive contact: for the pair with K from the resting reading it
// is δ_n,max itself, and for a face (the paper's area with R* = R, the wall's E*) the
// overlap where Hertz and the adhesion balance, checked against the residual and a bisection.
// The paper's fracture model (G 7850 MPa, ν 0.12): E_w = 17 584 MPa, E* = 1 / ((1 − 0.25²) /
// 250 MPa + (1 − 0.12²) / 17 584 MPa) = 262.7 MPa. To O(δ/R) a contact rests at
// F = K π c δ with √δ = 3 K π c / (4 E* √R*), F = 9 K³ π³ c² / (16 E*²) (c = R*): the face's
// R twice R* and its E* about twice the pair's nearly cancel, F_face / F_vis,max =
// (R / R*)² (E*_pair / E*_face)² = 4 (133.33 / 262.7)² = 1.0304.
TEST(AdhesionResting, RestOverlapOfAPairIsTheReferenceAndAFaceBalances) {
  const double d = ph::resting_reference_overlap(kFMax, kEStar, kRStar);
  const double k = ph::adhesion_k_from_max(kFMax, kRStar, d);
  EXPECT_NEAR(ph::adhesive_rest_overlap(k, kRStar, kEStar, kRStar, 0.25) / d, 1.0, 1e-12);

  const double e_wall = 2.0 * 7850e6 * 1.12;
  const double e_star_wall = 1.0 / ((1.0 - 0.25 * 0.25) / 250e6 + (1.0 - 0.12 * 0.12) / e_wall);
  EXPECT_NEAR(e_star_wall, 262.7e6, 0.1e6);
  const double r = 2e-4;
  const double face = ph::adhesive_rest_overlap(k, r, e_star_wall, r, 0.25);
  const double hertz = ph::hertz_elastic_force(e_star_wall, r, face);
  EXPECT_NEAR(hertz / ph::paper_adhesion_force(k, r, face, 1.0), 1.0, 1e-12);
  EXPECT_NEAR(hertz / kFMax, 4.0 * std::pow(kEStar / e_star_wall, 2.0), 1e-3);
  EXPECT_NEAR(face / rest_overlap_by_bisection(e_star_wall, r, k), 1.0, 1e-9);

  // sjkr's wall area π (2Rδ − δ²): c = 2R, q = 1.
  const double lens = ph::adhesive_rest_overlap(k, r, e_star_wall, 2.0 * r, 1.0);
  EXPECT_NEAR(ph::hertz_elastic_force(e_star_wall, r, lens) / (k * ph::sjkr_wall_area(r, lens)),
              1.0, 1e-12);
}

// eq (9)'s law depends on K alone, so a coating given by F_vis,max at a fixed δ_n,max is the
// resting reading at the force its pair rests under. The quarter calibration (1e-4 N at 0.05 µm,
// docs/calibration.md): K = 1e-4 / (π (1e-4 · 5e-8 − (5e-8)²/4)) = 6.36699e6 Pa, resting at
// 1.25799 µm under 2.50838e-3 N; the resting reading at that force gives the same K.
TEST(AdhesionResting, AFixedReferenceOverlapIsTheRestingReadingAtItsRestingForce) {
  const double k = ph::adhesion_k_from_max(1e-4, kRStar, 0.05e-6);
  EXPECT_NEAR(k, 6.36699e6, 10.0);
  const double rest = ph::adhesive_rest_overlap(k, kRStar, kEStar, kRStar, 0.25);
  EXPECT_NEAR(rest, 1.25799e-6, 1e-11);
  const double f = ph::hertz_elastic_force(kEStar, kRStar, rest);
  EXPECT_NEAR(f, 2.50838e-3, 1e-8);
  const double d = ph::resting_reference_overlap(f, kEStar, kRStar);
  EXPECT_NEAR(d / rest, 1.0, 1e-12);
  EXPECT_NEAR(ph::adhesion_k_from_max(f, kRStar, d) / k, 1.0, 1e-12);
}
