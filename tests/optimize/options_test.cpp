#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/optimize/optimizer.hpp"

namespace fo = fracopt::optimize;

namespace {

std::vector<fo::Variable> four() {
  return {{"velocity_m_s", 0.2, 0.35},
          {"viscosity_mPa_s", 10, 60},
          {"concentration", 0.04, 0.08},
          {"gap_s", 0.1, 1.0}};
}

std::string problems(const fo::OptimizerOptions& o) {
  std::string e;
  EXPECT_FALSE(o.is_valid(&e));
  return e;
}

}  // namespace

TEST(Options, DefaultsAreValid) {
  std::string e = "untouched";
  EXPECT_TRUE(fo::OptimizerOptions{}.is_valid(&e));
  EXPECT_EQ(e, "");
}

TEST(Options, EachBrokenRuleNamesFieldValueAndRule) {
  fo::OptimizerOptions o;
  o.max_evaluations = 0;
  EXPECT_NE(problems(o).find("max_evaluations: must be >= 1, got 0"), std::string::npos);
  o = {};
  o.initial_step = 1.5;
  EXPECT_NE(problems(o).find("initial_step: must be in (0, 1], got 1.5"), std::string::npos);
  o = {};
  o.ladder = {};
  EXPECT_NE(problems(o).find("ladder:"), std::string::npos);
  o = {};
  o.ladder = {"screening", ""};
  EXPECT_NE(problems(o).find("ladder: labels must not be empty"), std::string::npos);
  o = {};
  o.confirm_replicas = 0;
  EXPECT_NE(problems(o).find("confirm_replicas: must be >= 1, got 0"), std::string::npos);
  o = {};
  o.min_placed_fraction = 1.0;
  EXPECT_NE(problems(o).find("min_placed_fraction: must be in [0, 1), got 1"), std::string::npos);
  o = {};
  o.mlsl_local_algorithm = fo::Algorithm::kGnDirectL;
  EXPECT_NE(problems(o).find("mlsl_local_algorithm: must be LN_BOBYQA, LN_COBYLA or LN_SBPLX, "
                             "got GN_DIRECT_L"),
            std::string::npos);
  o = {};
  o.algorithm = fo::Algorithm::kSurrogate;
  o.initial_points = 10;
  o.max_evaluations = 10;
  EXPECT_NE(problems(o).find("max_evaluations: must exceed initial_points"), std::string::npos);
  o = {};
  o.ei_xi = -1;
  o.failure_margin = -0.5;
  const std::string both = problems(o);
  EXPECT_NE(both.find("ei_xi"), std::string::npos);
  EXPECT_NE(both.find("failure_margin"), std::string::npos);
}

TEST(Options, NullErrorPointerIsAllowed) {
  fo::OptimizerOptions o;
  o.screen_replicas = 0;
  EXPECT_FALSE(o.is_valid(nullptr));
}

TEST(Options, AlgorithmNamesRoundTrip) {
  for (const char* n : {"auto", "GN_DIRECT_L", "GN_CRS2_LM", "GN_ISRES", "G_MLSL_LDS", "LN_BOBYQA",
                        "LN_COBYLA", "LN_SBPLX", "surrogate"}) {
    const auto a = fo::algorithm_from_string(n);
    ASSERT_TRUE(a.has_value()) << n;
    EXPECT_EQ(fo::to_string(*a), n);
  }
  EXPECT_FALSE(fo::algorithm_from_string("ln_bobyqa").has_value());
  EXPECT_FALSE(fo::algorithm_from_string("LN_NELDERMEAD").has_value());
  EXPECT_EQ(fo::kernel_from_string("matern52"), fo::Kernel::kMatern52);
  EXPECT_FALSE(fo::kernel_from_string("rbf").has_value());
}

TEST(Options, AutoPicksSurrogateForSmallBudgets) {
  fo::OptimizerOptions o;
  EXPECT_EQ(fo::resolve_algorithm(o), fo::Algorithm::kSurrogate);
  o.max_evaluations = 1000;
  EXPECT_EQ(fo::resolve_algorithm(o), fo::Algorithm::kGnDirectL);
  o.algorithm = fo::Algorithm::kLnSbplx;
  EXPECT_EQ(fo::resolve_algorithm(o), fo::Algorithm::kLnSbplx);
}

TEST(Variables, Validation) {
  std::string e;
  EXPECT_TRUE(fo::variables_are_valid(four(), &e)) << e;
  EXPECT_FALSE(fo::variables_are_valid({}, &e));
  EXPECT_NE(e.find("need 1 to 4 variables, got 0"), std::string::npos);
  EXPECT_FALSE(fo::variables_are_valid({{"pump_rate", 1, 2}}, &e));
  EXPECT_NE(e.find("variables[0] (pump_rate): unknown name"), std::string::npos);
  EXPECT_FALSE(fo::variables_are_valid({{"gap_s", 1, 1}}, &e));
  EXPECT_NE(e.find("lo < hi, got [1, 1]"), std::string::npos);
  EXPECT_FALSE(fo::variables_are_valid({{"gap_s", 0.1, 1}, {"gap_s", 0.2, 2}}, &e));
  EXPECT_NE(e.find("listed twice"), std::string::npos);
  EXPECT_EQ(fo::variable_unit("velocity_m_s"), "m/s");
  EXPECT_EQ(fo::variable_unit("concentration"), "1");
}

TEST(Optimizer, ConstructorThrowsInputErrorWithEveryProblem) {
  fo::OptimizerOptions o;
  o.max_evaluations = -3;
  o.initial_point = {0.5, 20, 0.05, 0.5};
  try {
    fo::Optimizer opt({{"velocity_m_s", 0.2, 0.35}, {"gap_s", 2, 1}}, o);
    FAIL() << "no throw";
  } catch (const fracopt::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("variables[1] (gap_s)"), std::string::npos) << m;
    EXPECT_NE(m.find("max_evaluations"), std::string::npos) << m;
    EXPECT_NE(m.find("initial_point: one value per variable expected, got 4"), std::string::npos)
        << m;
  }
  o = {};
  o.initial_point = {0.5, 20, 0.05, 0.5};
  EXPECT_THROW(fo::Optimizer(four(), o), fracopt::InputError);  // 0.5 m/s is out of bounds
  o.initial_point = {0.3, 20, 0.05, 0.5};
  EXPECT_NO_THROW(fo::Optimizer(four(), o));
}
