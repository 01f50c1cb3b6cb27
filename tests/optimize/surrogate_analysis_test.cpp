// Partial dependence, bound warnings and the run's refitted surrogate (surrogate_analysis.hpp).
#include "fracopt/optimize/surrogate_analysis.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "fracopt/optimize/latin_hypercube.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

// Additive: PD_i(v) = f_i(v) + const exactly.
double f0(double u) {
  return std::sin(3 * u);
}
double f1(double u) {
  return 2 * u * u;
}
double f2(double u) {
  return -u;
}
double additive(const Eigen::VectorXd& u) {
  return f0(u[0]) + f1(u[1]) + f2(u[2]);
}

const std::vector<fo::Variable> kVars = {
    {"velocity_m_s", 0.2, 0.35}, {"viscosity_mPa_s", 10, 60}, {"gap_s", 0.1, 1.0}};

double unit(const fo::Variable& v, double x) {
  return (x - v.lo) / (v.hi - v.lo);
}

}  // namespace

TEST(PartialDependence, OfAnExactAdditiveFunctionIsEachTermPlusAConstant) {
  const fo::Predictor exact = [](const Eigen::VectorXd& u) {
    return fo::GpPrediction{additive(u), 0.1};
  };
  const auto pd = fo::partial_dependence(exact, kVars, {11, 256});
  ASSERT_EQ(pd.size(), 3u);
  double (*terms[3])(double) = {f0, f1, f2};
  for (int i = 0; i < 3; ++i) {
    EXPECT_EQ(pd[i].variable, kVars[i].name);
    ASSERT_EQ(pd[i].x.size(), 11u);
    EXPECT_DOUBLE_EQ(pd[i].x.front(), kVars[i].lo);
    EXPECT_DOUBLE_EQ(pd[i].x.back(), kVars[i].hi);
    const double c = pd[i].mean[0] - terms[i](0.0);
    for (std::size_t g = 0; g < pd[i].x.size(); ++g) {
      EXPECT_NEAR(pd[i].mean[g] - c, terms[i](unit(kVars[i], pd[i].x[g])), 1e-12);
      EXPECT_NEAR(pd[i].band[g], 0.1, 1e-12);
    }
    // The constant is the other terms' mean over the sample: their integrals to ~1e-2.
    double others = 0;
    for (int j = 0; j < 3; ++j) {
      if (j == i) continue;
      // Integrals over [0, 1]: (1 - cos 3) / 3, 2/3, -1/2.
      others += j == 0 ? (1 - std::cos(3.0)) / 3 : j == 1 ? 2.0 / 3 : -0.5;
    }
    EXPECT_NEAR(c, others, 0.02) << i;
  }
}

TEST(PartialDependence, OfAFittedGaussianProcessFollowsTheTermsWithABand) {
  const int n = 60;
  const auto pts = fo::latin_hypercube(n, 3, 21);
  Eigen::MatrixXd x(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) x(i, j) = pts[i][j];
    y[i] = additive(x.row(i).transpose());
  }
  auto gp = std::make_shared<fo::GaussianProcess>();
  gp->fit(x, y, fo::Kernel::kMatern52);
  const fo::Predictor p = [gp](const Eigen::VectorXd& u) { return gp->predict(u); };
  const auto pd = fo::partial_dependence(p, kVars);
  double (*terms[3])(double) = {f0, f1, f2};
  for (int i = 0; i < 3; ++i) {
    // Compare centred curves: PD_i - mean(PD_i) against f_i - mean(f_i) on the grid.
    double mp = 0, mf = 0;
    const auto m = static_cast<double>(pd[i].x.size());
    for (std::size_t g = 0; g < pd[i].x.size(); ++g) {
      mp += pd[i].mean[g] / m;
      mf += terms[i](unit(kVars[i], pd[i].x[g])) / m;
    }
    for (std::size_t g = 0; g < pd[i].x.size(); ++g) {
      EXPECT_NEAR(pd[i].mean[g] - mp, terms[i](unit(kVars[i], pd[i].x[g])) - mf, 0.03)
          << kVars[i].name << " at " << pd[i].x[g];
      EXPECT_GT(pd[i].band[g], 0.0);
      EXPECT_LT(pd[i].band[g], 0.05);
    }
  }
  EXPECT_THROW(fo::partial_dependence(p, kVars, {1, 10}), std::invalid_argument);
}

TEST(BoundWarnings, FlagTheRisingBoundAndNotTheFlatOne) {
  // Rises along u0 to its upper bound, peaks inside on u1, flat in u2 (optimum taken at u2 = 0).
  const fo::Predictor p = [](const Eigen::VectorXd& u) {
    return fo::GpPrediction{u[0] - (u[1] - 0.5) * (u[1] - 0.5), 0.005};
  };
  const std::vector<double> opt = {0.35, 35.0, 0.1};  // u = (1, 0.5, 0)
  const auto w = fo::bound_warnings(p, kVars, opt);
  ASSERT_EQ(w.size(), 2u);
  EXPECT_EQ(w[0].name, "velocity_m_s");
  EXPECT_TRUE(w[0].upper);
  EXPECT_DOUBLE_EQ(w[0].bound, 0.35);
  EXPECT_NEAR(w[0].outward_slope, 1.0, 1e-9);
  EXPECT_NEAR(w[0].gain_estimate, 0.1, 1e-9);
  EXPECT_TRUE(w[0].may_matter);
  EXPECT_NE(w[0].message.find("worth widening"), std::string::npos) << w[0].message;
  EXPECT_EQ(w[1].name, "gap_s");
  EXPECT_FALSE(w[1].upper);
  EXPECT_NEAR(w[1].outward_slope, 0.0, 1e-12);
  EXPECT_FALSE(w[1].may_matter);
  // Inside the box: nothing to say.
  EXPECT_TRUE(fo::bound_warnings(p, kVars, {0.3, 35.0, 0.5}).empty());
  // Near a bound within the tolerance counts; beyond it does not.
  EXPECT_EQ(fo::bound_warnings(p, kVars, {0.35 - 0.01 * 0.15, 35.0, 0.5}).size(), 1u);
  EXPECT_TRUE(fo::bound_warnings(p, kVars, {0.35 - 0.05 * 0.15, 35.0, 0.5}).empty());
}

TEST(BoundWarnings, FromAFittedGaussianProcess) {
  // The same shape learned from 40 points: the rising bound still may matter.
  const int n = 40;
  const auto pts = fo::latin_hypercube(n, 3, 4);
  Eigen::MatrixXd x(n, 3);
  Eigen::VectorXd y(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < 3; ++j) x(i, j) = pts[i][j];
    y[i] = x(i, 0) - (x(i, 1) - 0.5) * (x(i, 1) - 0.5);
  }
  auto gp = std::make_shared<fo::GaussianProcess>();
  gp->fit(x, y, fo::Kernel::kMatern52);
  const fo::Predictor p = [gp](const Eigen::VectorXd& u) { return gp->predict(u); };
  const auto w = fo::bound_warnings(p, kVars, {0.35, 35.0, 0.55});
  ASSERT_EQ(w.size(), 1u);
  EXPECT_TRUE(w[0].upper);
  EXPECT_NEAR(w[0].outward_slope, 1.0, 0.1);
  EXPECT_TRUE(w[0].may_matter) << w[0].message;
}

TEST(RunSurrogate, CoKrigingWhenTheHighTierHasPointsElseOneGaussianProcess) {
  const auto f = ft::make_two_tier_function(2);
  const auto eval = ft::make_evaluator(f);
  std::vector<fracopt::io::EvaluationRecord> recs;
  auto add = [&](const std::vector<std::vector<double>>& us, const std::string& fid) {
    for (const auto& u : us) {
      fracopt::io::EvaluationRecord r;
      for (int j = 0; j < 2; ++j)
        r.x.push_back(f.variables[j].lo + u[j] * (f.variables[j].hi - f.variables[j].lo));
      r.fidelity = fid;
      r.ok = true;
      r.objective = eval({r.x, fid, 1}).pore_volume_ratio;
      recs.push_back(r);
    }
  };
  add(fo::latin_hypercube(30, 2, 1), "low");
  const auto one = fo::fit_run_surrogate(f.variables, recs, {"low", "high"});
  EXPECT_NE(one.description.find("Gaussian process of low (30 points"), std::string::npos)
      << one.description;
  add(fo::latin_hypercube(6, 2, 2), "high");
  const auto two = fo::fit_run_surrogate(f.variables, recs, {"low", "high"});
  EXPECT_NE(two.description.find("co-kriging"), std::string::npos) << two.description;
  // Predicts the high tier, not the low one, at the optimum.
  const Eigen::Vector2d c(0.62, 0.35);
  EXPECT_NEAR(two.predict(c).mean, 1.0, 0.1);
  EXPECT_THROW(fo::fit_run_surrogate(f.variables, {}, {"low"}), std::invalid_argument);
}
