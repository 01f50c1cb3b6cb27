#include "fracopt/optimize/gaussian_process.hpp"

#include <cmath>
#include <numbers>
#include <random>

#include <gtest/gtest.h>

#include "fracopt/optimize/latin_hypercube.hpp"

namespace fo = fracopt::optimize;

TEST(LatinHypercube, OnePointPerStratumOnEveryAxisAndSeeded) {
  const int n = 17, d = 4;
  const auto p = fo::latin_hypercube(n, d, 42);
  ASSERT_EQ(p.size(), static_cast<std::size_t>(n));
  for (int j = 0; j < d; ++j) {
    std::vector<int> count(n, 0);
    for (const auto& x : p) {
      ASSERT_GE(x[j], 0.0);
      ASSERT_LT(x[j], 1.0);
      ++count[static_cast<int>(x[j] * n)];
    }
    for (int c : count) EXPECT_EQ(c, 1);
  }
  EXPECT_EQ(fo::latin_hypercube(n, d, 42), p);
  EXPECT_NE(fo::latin_hypercube(n, d, 43), p);
}

TEST(ExpectedImprovement, ClosedFormValues) {
  // At mean == best with s = 1: EI = phi(0) = 1/sqrt(2 pi).
  EXPECT_NEAR(fo::expected_improvement({0.0, 1.0}, 0.0, 0.0), 1.0 / std::sqrt(2 * std::numbers::pi),
              1e-12);
  // z = 1, s = 2: EI = 2 (Phi(1) + phi(1)) = 2 (0.841344746 + 0.241970725).
  EXPECT_NEAR(fo::expected_improvement({3.0, 2.0}, 1.0, 0.0), 2.0 * (0.8413447461 + 0.2419707245),
              1e-9);
  EXPECT_DOUBLE_EQ(fo::expected_improvement({0.5, 0.0}, 0.2, 0.1), 0.2);
  EXPECT_DOUBLE_EQ(fo::expected_improvement({0.1, 0.0}, 0.2, 0.0), 0.0);
}

TEST(GaussianProcess, LogMarginalLikelihoodMatchesHandComputation) {
  // Two points at distance 0.5, squared exponential with l = 0.5, s2 = 1, sn2 = 0.1.
  Eigen::MatrixXd x(2, 1);
  x << 0.0, 0.5;
  Eigen::VectorXd y(2);
  y << 1.0, -1.0;  // already standardised (mean 0, variance 1)
  fo::GaussianProcess gp;
  gp.fit(x, y, fo::Kernel::kSquaredExponential);
  Eigen::VectorXd t(3);
  t << std::log(0.5), 0.0, std::log(0.1);
  const double k12 = std::exp(-0.5);
  const double a = 1.1 + 1e-10, det = a * a - k12 * k12;
  // y^T K^-1 y for y = (1, -1): (a + a + 2 k12) / det.
  const double quad = (2 * a + 2 * k12) / det;
  const double expected = -0.5 * quad - 0.5 * std::log(det) - std::log(2 * std::numbers::pi);
  EXPECT_NEAR(gp.log_marginal_likelihood(t), expected, 1e-10);
}

TEST(GaussianProcess, InterpolatesSmoothFunction) {
  const auto pts = fo::latin_hypercube(30, 2, 3);
  Eigen::MatrixXd x(30, 2);
  Eigen::VectorXd y(30);
  auto f = [](double a, double b) { return std::sin(3 * a) + std::cos(2 * b) * a; };
  for (int i = 0; i < 30; ++i) {
    x(i, 0) = pts[i][0], x(i, 1) = pts[i][1];
    y[i] = f(pts[i][0], pts[i][1]);
  }
  for (auto k : {fo::Kernel::kMatern52, fo::Kernel::kSquaredExponential}) {
    fo::GaussianProcess gp;
    gp.fit(x, y, k);
    double worst = 0;
    for (double a = 0.1; a < 0.95; a += 0.2)
      for (double b = 0.1; b < 0.95; b += 0.2) {
        Eigen::Vector2d v(a, b);
        worst = std::max(worst, std::abs(gp.predict(v).mean - f(a, b)));
      }
    EXPECT_LT(worst, 0.02) << fo::to_string(k);
    EXPECT_LT(gp.noise_std_dev(), 0.01) << fo::to_string(k);
  }
}

TEST(GaussianProcess, LearnsTheNoiseLevel) {
  const int n = 80;
  const auto pts = fo::latin_hypercube(n, 1, 9);
  std::mt19937_64 g(5);
  std::normal_distribution<double> noise(0.0, 0.1);
  Eigen::MatrixXd x(n, 1);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    x(i, 0) = pts[i][0];
    y[i] = std::sin(4 * pts[i][0]) + noise(g);
  }
  fo::GaussianProcess gp;
  gp.fit(x, y, fo::Kernel::kMatern52);
  EXPECT_GT(gp.noise_std_dev(), 0.07);
  EXPECT_LT(gp.noise_std_dev(), 0.14);
  Eigen::VectorXd v(1);
  v << 0.4;
  EXPECT_NEAR(gp.predict(v).mean, std::sin(1.6), 0.06);
}
