// Co-kriging on Forrester's two-tier function (Forrester, Sóbester & Keane 2007):
//   f_hi(x) = (6x - 2)^2 sin(12x - 4),  f_lo(x) = 0.5 f_hi(x) + 10 (x - 0.5) - 5,
// so f_hi = 2 f_lo - 20 (x - 0.5) + 10: rho = 2 and a linear discrepancy. And its 4-D analogue
// (test_functions.hpp: the multimodal function against a tilted copy, rho = 1.25).
#include "fracopt/optimize/multi_fidelity_gp.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "fracopt/optimize/latin_hypercube.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

double forrester_hi(double x) {
  return (6 * x - 2) * (6 * x - 2) * std::sin(12 * x - 4);
}
double forrester_lo(double x) {
  return 0.5 * forrester_hi(x) + 10 * (x - 0.5) - 5;
}

Eigen::MatrixXd column(const std::vector<double>& v) {
  Eigen::MatrixXd m(v.size(), 1);
  for (std::size_t i = 0; i < v.size(); ++i) m(i, 0) = v[i];
  return m;
}

template <class F>
Eigen::VectorXd apply(const Eigen::MatrixXd& x, F f) {
  Eigen::VectorXd y(x.rows());
  for (int i = 0; i < x.rows(); ++i) y[i] = f(x(i, 0));
  return y;
}

// RMS error of the high-tier mean on a 101-point grid.
template <class Model>
double rms_error_1d(const Model& m) {
  double ss = 0;
  for (int i = 0; i <= 100; ++i) {
    Eigen::VectorXd v(1);
    v << i / 100.0;
    const double e = m.predict(v).mean - forrester_hi(v[0]);
    ss += e * e;
  }
  return std::sqrt(ss / 101);
}

}  // namespace

TEST(MultiFidelityGp, ForresterRecoversRhoAndBeatsTheHighTierAlone) {
  // The paper's design (11 low points, high at 0, 0.4, 0.6, 1) with its Gaussian kernel.
  std::vector<double> lo_pts, hi_pts = {0.0, 0.4, 0.6, 1.0};
  for (int i = 0; i <= 10; ++i) lo_pts.push_back(i / 10.0);
  const Eigen::MatrixXd x_lo = column(lo_pts), x_hi = column(hi_pts);
  fo::MultiFidelityGp mf;
  mf.fit(x_lo, apply(x_lo, forrester_lo), x_hi, apply(x_hi, forrester_hi),
         fo::Kernel::kSquaredExponential);
  EXPECT_NEAR(mf.rho(), 2.0, 0.15);
  fo::GaussianProcess hi_only;
  hi_only.fit(x_hi, apply(x_hi, forrester_hi), fo::Kernel::kSquaredExponential);
  const double e_mf = rms_error_1d(mf), e_hi = rms_error_1d(hi_only);
  // f_hi spans about -6..16: the co-kriging error is a small fraction of that and at most a
  // fifth of the high-only GP's.
  EXPECT_LT(e_mf, 0.5);
  EXPECT_LT(e_mf, 0.2 * e_hi) << "co-kriging " << e_mf << ", high tier alone " << e_hi;
  // Interpolates the high points (noise fitted small) and is sure there.
  for (double x : hi_pts) {
    Eigen::VectorXd v(1);
    v << x;
    EXPECT_NEAR(mf.predict(v).mean, forrester_hi(x), 0.05);
    EXPECT_LT(mf.predict(v).std_dev, 0.1);
  }
}

TEST(MultiFidelityGp, ForresterWithBothKernels) {
  // High points evenly spread (0, 1/3, 2/3, 1). With 0, 0.4, 0.6, 1 the Matérn likelihood
  // itself prefers rho ~ 1 (4 points cannot tell a rough discrepancy from a scale): measured,
  // not an optimiser failure, so that design is held to the Gaussian kernel above.
  std::vector<double> lo_pts, hi_pts = {0.0, 1.0 / 3, 2.0 / 3, 1.0};
  for (int i = 0; i <= 10; ++i) lo_pts.push_back(i / 10.0);
  const Eigen::MatrixXd x_lo = column(lo_pts), x_hi = column(hi_pts);
  for (auto k : {fo::Kernel::kSquaredExponential, fo::Kernel::kMatern52}) {
    fo::MultiFidelityGp mf;
    mf.fit(x_lo, apply(x_lo, forrester_lo), x_hi, apply(x_hi, forrester_hi), k);
    EXPECT_NEAR(mf.rho(), 2.0, 0.15) << fo::to_string(k);
    fo::GaussianProcess hi_only;
    hi_only.fit(x_hi, apply(x_hi, forrester_hi), k);
    EXPECT_LT(rms_error_1d(mf), 0.1 * rms_error_1d(hi_only)) << fo::to_string(k);
  }
}

TEST(MultiFidelityGp, NoisyForresterLearnsEachTiersNoise) {
  // 40 low points with sigma 0.5, 8 high ones with sigma 0.1.
  std::mt19937_64 g(3);
  std::normal_distribution<double> n01(0.0, 1.0);
  const auto lo_u = fo::latin_hypercube(40, 1, 5), hi_u = fo::latin_hypercube(8, 1, 6);
  Eigen::MatrixXd x_lo(40, 1), x_hi(8, 1);
  Eigen::VectorXd y_lo(40), y_hi(8);
  for (int i = 0; i < 40; ++i)
    x_lo(i, 0) = lo_u[i][0], y_lo[i] = forrester_lo(lo_u[i][0]) + 0.5 * n01(g);
  for (int i = 0; i < 8; ++i)
    x_hi(i, 0) = hi_u[i][0], y_hi[i] = forrester_hi(hi_u[i][0]) + 0.1 * n01(g);
  fo::MultiFidelityGp mf;
  mf.fit(x_lo, y_lo, x_hi, y_hi, fo::Kernel::kMatern52);
  EXPECT_NEAR(mf.rho(), 2.0, 0.3);
  EXPECT_GT(mf.noise_std_dev(0), 0.3);
  EXPECT_LT(mf.noise_std_dev(0), 0.8);
  EXPECT_LT(mf.noise_std_dev(1), 0.4);
  fo::GaussianProcess hi_only;
  hi_only.fit(x_hi, y_hi, fo::Kernel::kMatern52);
  EXPECT_LT(rms_error_1d(mf), 0.6 * rms_error_1d(hi_only));
}

// The two-tier test function from 80 low and 6 high Latin-hypercube points (noise-free): rho
// within `rho_tol` of 1.25 and an RMS error of the high tier below `ratio` times the high-only
// GP's. In 4-D the low model resolves the ripple only roughly, and rho is less well identified
// (measured: 1.25 here, 0.89 from 10 high points): the tolerance says so.
void expect_two_tier_fit(int d, double rho_tol, double ratio) {
  const auto f = ft::make_two_tier_function(d, 0.0, 0.0);
  const int n_lo = 80, n_hi = 6;
  const auto lo_u = fo::latin_hypercube(n_lo, d, 11), hi_u = fo::latin_hypercube(n_hi, d, 12);
  auto to_x = [&](const std::vector<double>& u) {
    std::vector<double> x(d);
    for (int j = 0; j < d; ++j)
      x[j] = f.variables[j].lo + u[j] * (f.variables[j].hi - f.variables[j].lo);
    return x;
  };
  Eigen::MatrixXd x_lo(n_lo, d), x_hi(n_hi, d);
  Eigen::VectorXd y_lo(n_lo), y_hi(n_hi);
  for (int i = 0; i < n_lo; ++i) {
    for (int j = 0; j < d; ++j) x_lo(i, j) = lo_u[i][j];
    y_lo[i] = f.true_low(to_x(lo_u[i]));
  }
  for (int i = 0; i < n_hi; ++i) {
    for (int j = 0; j < d; ++j) x_hi(i, j) = hi_u[i][j];
    y_hi[i] = f.true_high(to_x(hi_u[i]));
  }
  fo::MultiFidelityGp mf;
  mf.fit(x_lo, y_lo, x_hi, y_hi, fo::Kernel::kMatern52);
  EXPECT_NEAR(mf.rho(), f.rho, rho_tol) << d << "-D";
  fo::GaussianProcess hi_only;
  hi_only.fit(x_hi, y_hi, fo::Kernel::kMatern52);
  const auto test_u = fo::latin_hypercube(200, d, 13);
  double e_mf = 0, e_hi = 0;
  for (const auto& u : test_u) {
    const Eigen::Map<const Eigen::VectorXd> v(u.data(), d);
    const double t = f.true_high(to_x(u));
    e_mf += std::pow(mf.predict(v).mean - t, 2);
    e_hi += std::pow(hi_only.predict(v).mean - t, 2);
  }
  e_mf = std::sqrt(e_mf / 200), e_hi = std::sqrt(e_hi / 200);
  EXPECT_LT(e_mf, ratio * e_hi) << d << "-D: co-kriging " << e_mf << ", high tier alone " << e_hi;
}

TEST(MultiFidelityGp, TwoDimensionalAnalogueRecoversRhoAndBeatsTheHighTierAlone) {
  expect_two_tier_fit(2, 0.1, 0.2);
}

TEST(MultiFidelityGp, FourDimensionalAnalogueBeatsTheHighTierAlone) {
  expect_two_tier_fit(4, 0.15, 0.5);
}

TEST(MultiFidelityGp, VarianceReductionIsLargestWhereTheTierIsUnknown) {
  std::vector<double> lo_pts, hi_pts = {0.0, 0.4, 0.6, 1.0};
  for (int i = 0; i <= 10; ++i) lo_pts.push_back(i / 10.0);
  const Eigen::MatrixXd x_lo = column(lo_pts), x_hi = column(hi_pts);
  fo::MultiFidelityGp mf;
  mf.fit(x_lo, apply(x_lo, forrester_lo), x_hi, apply(x_hi, forrester_hi),
         fo::Kernel::kSquaredExponential);
  auto at = [](double x) {
    Eigen::VectorXd v(1);
    v << x;
    return v;
  };
  // A low evaluation teaches more between low points than on one; a high one more away from
  // the high points than on one.
  EXPECT_GT(mf.variance_reduction(at(0.85), 0), mf.variance_reduction(at(0.8), 0));
  EXPECT_GT(mf.variance_reduction(at(0.8), 1), mf.variance_reduction(at(0.4), 1));
  // Never more than the high tier's variance there, never negative.
  for (double x : {0.05, 0.4, 0.8, 0.85}) {
    const double v = std::pow(mf.predict(at(x)).std_dev, 2);
    for (int tier : {0, 1}) {
      EXPECT_LE(mf.variance_reduction(at(x), tier), v * (1 + 1e-9) + 1e-15) << x;
      EXPECT_GE(mf.variance_reduction(at(x), tier), 0.0) << x;
    }
  }
}

TEST(MultiFidelityGp, RejectsTooFewPoints) {
  fo::MultiFidelityGp mf;
  const Eigen::MatrixXd one = Eigen::MatrixXd::Zero(1, 1), two = Eigen::MatrixXd::Zero(2, 1);
  EXPECT_THROW(
      mf.fit(one, Eigen::VectorXd::Zero(1), two, Eigen::VectorXd::Zero(2), fo::Kernel::kMatern52),
      std::invalid_argument);
  EXPECT_THROW(
      mf.fit(two, Eigen::VectorXd::Zero(2), one, Eigen::VectorXd::Zero(1), fo::Kernel::kMatern52),
      std::invalid_argument);
}
