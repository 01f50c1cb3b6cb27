// Every algorithm against the analytic functions of test_functions.hpp, NLopt-test-suite style:
// the confirmed optimum's true value must be within 1 % of the known maximum (1.0) within the
// stated budget. Budgets are the measured need (bench/optimize) with margin.
#include <gtest/gtest.h>

#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

struct Case {
  fo::Algorithm algorithm;
  int budget;
};

fo::OptimizerOptions options_for(fo::Algorithm a, int budget) {
  fo::OptimizerOptions o;
  o.algorithm = a;
  o.max_evaluations = budget;
  o.ladder = {"analytic"};
  o.confirm_candidates = 1;
  o.confirm_replicas = 1;
  o.xtol_rel = 1e-6;
  return o;
}

fo::RunSummary run(const ft::TestFunction& f, const fo::OptimizerOptions& o) {
  fo::Optimizer opt(f.variables, o);
  return opt.run(ft::make_evaluator(f));
}

void expect_within_one_percent(const ft::TestFunction& f, const fo::RunSummary& s, double target,
                               int budget) {
  ASSERT_TRUE(s.completed) << s.termination;
  ASSERT_EQ(s.best_x.size(), 4u);
  EXPECT_GE(f.true_value(s.best_x), 0.99 * target)
      << s.algorithm << " on " << f.name << ": " << s.brief_report();
  EXPECT_LE(static_cast<int>(s.evaluations_new), budget + 1);  // + the confirmation
}

}  // namespace

class Smooth : public ::testing::TestWithParam<Case> {};

TEST_P(Smooth, ReachesOnePercentOfTheMaximum) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  const auto s = run(f, options_for(GetParam().algorithm, GetParam().budget));
  expect_within_one_percent(f, s, f.optimum_value, GetParam().budget);
}

INSTANTIATE_TEST_SUITE_P(
    AllAlgorithms, Smooth,
    ::testing::Values(Case{fo::Algorithm::kGnDirectL, 300}, Case{fo::Algorithm::kGnCrs2Lm, 600},
                      Case{fo::Algorithm::kGnIsres, 2000}, Case{fo::Algorithm::kGMlslLds, 600},
                      Case{fo::Algorithm::kLnBobyqa, 100}, Case{fo::Algorithm::kLnCobyla, 200},
                      Case{fo::Algorithm::kLnSbplx, 300}, Case{fo::Algorithm::kSurrogate, 30}),
    [](const auto& info) { return fo::to_string(info.param.algorithm); });

// Local algorithms are not expected to escape the basin they start in: only the global ones and
// the surrogate are held to the multimodal function.
class Multimodal : public ::testing::TestWithParam<Case> {};

TEST_P(Multimodal, FindsTheGlobalMaximum) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kMultimodal);
  const auto s = run(f, options_for(GetParam().algorithm, GetParam().budget));
  expect_within_one_percent(f, s, f.optimum_value, GetParam().budget);
}

INSTANTIATE_TEST_SUITE_P(GlobalAlgorithms, Multimodal,
                         ::testing::Values(Case{fo::Algorithm::kGnDirectL, 600},
                                           Case{fo::Algorithm::kGnCrs2Lm, 1500},
                                           Case{fo::Algorithm::kGnIsres, 20000},
                                           Case{fo::Algorithm::kGMlslLds, 1500},
                                           Case{fo::Algorithm::kSurrogate, 60}),
                         [](const auto& info) { return fo::to_string(info.param.algorithm); });

TEST(Multimodal, LocalAlgorithmFromTheCentreStopsAtALocalMaximum) {
  // The test can fail: it pins that the multimodal function really has a trap at the centre.
  const auto f = ft::make_test_function(ft::TestFunctionKind::kMultimodal);
  const auto s = run(f, options_for(fo::Algorithm::kLnBobyqa, 300));
  ASSERT_TRUE(s.completed);
  EXPECT_LT(f.true_value(s.best_x), 0.98);
}

TEST(Noisy, SurrogateWithConfirmationReachesOnePercent) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kNoisy);
  auto o = options_for(fo::Algorithm::kSurrogate, 40);
  o.ladder = {"screening", "standard"};
  o.confirm_candidates = 3;
  o.confirm_replicas = 4;
  o.common_random_numbers = false;
  const auto s = run(f, o);
  expect_within_one_percent(f, s, f.optimum_value, 40 + 12);
  EXPECT_EQ(s.best_fidelity, "standard");
  EXPECT_EQ(s.best_replicas, 4);
  // The spread of four replicas of sigma = 0.02 noise: the sample std-dev is positive and of
  // that order (chi distribution with 3 dof: 0.02 * [0.2, 1.9] covers > 99 %).
  EXPECT_GT(s.best_std_dev, 0.02 * 0.2);
  EXPECT_LT(s.best_std_dev, 0.02 * 1.9);
}

// The surrogate's own stop (issue 17), off unless asked: on the noisy function (sigma 0.02) the
// expected improvement falls below the noise long before a budget of 120; without the key the
// search spends it all, as before the rule existed.
TEST(Noisy, SurrogateStopsBelowTheNoiseOnlyWhenAsked) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kNoisy);
  auto o = options_for(fo::Algorithm::kSurrogate, 120);
  o.common_random_numbers = false;
  const auto screened = [](const fo::RunSummary& s) {
    int n = 0;
    for (const auto& r : s.records) n += r.phase == "screen";
    return n;
  };
  o.max_evaluations = 40;
  const auto off = run(f, o);
  EXPECT_NE(off.termination.find("evaluation budget reached"), std::string::npos)
      << off.termination;
  EXPECT_EQ(screened(off), 40);
  o.max_evaluations = 120;
  o.stop_ei_noise = 1.0;
  for (const int q : {1, 2}) {
    o.batch_size = q;
    const auto on = run(f, o);
    ASSERT_TRUE(on.completed);
    EXPECT_NE(on.termination.find("below 1 x the objective's noise std-dev"), std::string::npos)
        << on.termination;
    EXPECT_NE(on.termination.find(q == 1 ? "proposals in a row" : "rounds in a row"),
              std::string::npos)
        << on.termination;
    EXPECT_LT(screened(on), 120) << "q " << q;
    EXPECT_GE(f.true_value(on.best_x), 0.97 * f.optimum_value) << on.brief_report();
  }
}

class Constrained : public ::testing::TestWithParam<Case> {};

TEST_P(Constrained, RespectsMinPlacedFraction) {
  // placed = 1 - u_0 >= 0.5 cuts off the unconstrained maximum at u_0 = 0.62.
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  auto o = options_for(GetParam().algorithm, GetParam().budget);
  o.min_placed_fraction = 0.5;
  const auto s = run(f, o);
  const double target = f.constrained_optimum_value(0.5);
  ASSERT_LT(target, 0.99);
  expect_within_one_percent(f, s, target, GetParam().budget);
  EXPECT_TRUE(s.best_feasible);
  EXPECT_GE(f.placed_fraction(s.best_x), 0.5 - 1e-3);
  if (!fo::supports_constraints(GetParam().algorithm)) {
    EXPECT_NE(s.nlopt_result.find("AUGLAG"), std::string::npos) << s.nlopt_result;
  }
}

INSTANTIATE_TEST_SUITE_P(NativeAndAuglag, Constrained,
                         ::testing::Values(Case{fo::Algorithm::kLnCobyla, 300},
                                           Case{fo::Algorithm::kGnIsres, 3000},
                                           Case{fo::Algorithm::kLnBobyqa, 600},
                                           Case{fo::Algorithm::kGnDirectL, 2000},
                                           Case{fo::Algorithm::kSurrogate, 40}),
                         [](const auto& info) { return fo::to_string(info.param.algorithm); });

TEST(Cache, RepeatedRequestsAreServedFromTheCache) {
  // A one-level ladder confirms at the screening fidelity: replica 0 of the confirmation is the
  // screening evaluation itself and must not run again.
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  int calls = 0;
  auto eval = ft::make_evaluator(f);
  auto counting = [&](const fo::EvaluationRequest& r) {
    ++calls;
    return eval(r);
  };
  auto o = options_for(fo::Algorithm::kLnBobyqa, 50);
  o.confirm_replicas = 3;
  o.confirm_candidates = 2;
  const auto s = fo::Optimizer(f.variables, o).run(counting);
  ASSERT_TRUE(s.completed);
  EXPECT_EQ(static_cast<std::uint64_t>(calls), s.evaluations_new);
  EXPECT_EQ(s.evaluations_new, s.records.size());
  EXPECT_GE(s.cache_hits, 2u);
  // Screening used at most the budget; each candidate added two new seeds.
  EXPECT_LE(calls, 50 + 2 * 2);
}
