// The multi-fidelity search on the two-tier test function: issue 17's acceptance (fewer
// high-tier evaluations to 1 % of the optimum than the single-tier surrogate on the high tier
// alone), its own stop rule, the tier of every evaluation, and its option rules.
#include <algorithm>
#include <filesystem>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

fo::OptimizerOptions multi_fidelity_options(const ft::TwoTierFunction& f, int budget) {
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kMultiFidelity;
  o.max_evaluations = budget;
  o.ladder = {f.low_label, "high"};
  o.fidelity_costs = {f.cost_low, f.cost_high};
  o.confirm_candidates = 1;
  o.confirm_replicas = 1;
  return o;
}

fo::OptimizerOptions surrogate_options(int budget) {
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kSurrogate;
  o.max_evaluations = budget;
  o.ladder = {"high"};
  o.confirm_candidates = 1;
  o.confirm_replicas = 1;
  return o;
}

// High-tier evaluations at the first trace point from which the reported point keeps a true
// high value >= 0.99 of the maximum to the end; -1 when it never does (the benchmark's rule).
int high_evaluations_to_one_percent(const ft::TwoTierFunction& f, const fo::RunSummary& s) {
  int reached = -1;
  for (const auto& t : s.trace) {
    if (f.true_high(t.x) >= 0.99 * f.optimum_value) {
      if (reached < 0) reached = t.high_evaluations;
    } else {
      reached = -1;
    }
  }
  return reached;
}

}  // namespace

TEST(MultiFidelity, ReachesOnePercentWithFewerHighEvaluationsThanTheSurrogate) {
  // Budget 20 high-tier evaluations: the surrogate needs 17-23 here (bench), multi_fidelity
  // 2-12; a surrogate run that does not reach within the budget counts as needing more.
  const auto f = ft::make_two_tier_function(2);
  const int budget = 20;
  int wins = 0;
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    auto mo = multi_fidelity_options(f, budget);
    mo.seed = seed;
    mo.stop_ei_noise = 0;  // spend the budget: the comparison is at equal high-tier cost
    const auto mf = fo::Optimizer(f.variables, mo).run(ft::make_evaluator(f));
    auto so = surrogate_options(budget);
    so.seed = seed;
    const auto st = fo::Optimizer(f.variables, so).run(ft::make_evaluator(f));
    ASSERT_TRUE(mf.completed && st.completed);
    const int n_mf = high_evaluations_to_one_percent(f, mf);
    const int n_st = high_evaluations_to_one_percent(f, st);
    ASSERT_GT(n_mf, 0) << "seed " << seed << ": " << mf.brief_report();
    EXPECT_GE(f.true_high(mf.best_x), 0.99) << mf.brief_report();
    if (n_st < 0 || n_mf < n_st) ++wins;
    SCOPED_TRACE("seed " + std::to_string(seed) + ": multi-fidelity " + std::to_string(n_mf) +
                 ", surrogate " + std::to_string(n_st));
  }
  EXPECT_EQ(wins, 3);
}

TEST(MultiFidelity, RecordsTheTierOfEveryEvaluationAndSpendsTheCostBudget) {
  const auto f = ft::make_two_tier_function(2);
  auto o = multi_fidelity_options(f, 12);
  o.stop_ei_noise = 0;
  o.confirm_replicas = 2;
  const auto s = fo::Optimizer(f.variables, o).run(ft::make_evaluator(f));
  ASSERT_TRUE(s.completed);
  int low = 0, high = 0;
  for (const auto& r : s.records) {
    ASSERT_TRUE(r.fidelity == "low" || r.fidelity == "high") << r.fidelity;
    if (r.phase == "screen") (r.fidelity == "low" ? low : high) += 1;
  }
  EXPECT_GT(low, 0);
  EXPECT_GT(high, 0);
  // The budget is in high-tier evaluations: 12 >= high + 0.1 low, and nearly spent.
  EXPECT_LE(high + 0.1 * low, 12 + 1e-9);
  EXPECT_GT(high + 0.1 * low, 12 - 1.0 - 1e-9);
  ASSERT_FALSE(s.trace.empty());
  EXPECT_EQ(s.trace.back().high_evaluations, high);
  EXPECT_NEAR(s.trace.back().cost, high + 0.1 * low, 1e-9);
  // The summary's tiers (the report's table, /optimum "tiers") say the same.
  ASSERT_EQ(s.tiers.size(), 2u);
  EXPECT_EQ(s.tiers[0].fidelity, "low");
  EXPECT_EQ(s.tiers[0].evaluations, low);
  EXPECT_NEAR(s.tiers[0].relative_cost, 0.1, 1e-12);
  EXPECT_EQ(s.tiers[1].fidelity, "high");
  EXPECT_EQ(s.tiers[1].evaluations, high);
  EXPECT_EQ(s.tiers[1].relative_cost, 1.0);
  EXPECT_NEAR(s.screen_cost, high + 0.1 * low, 1e-9);
  const auto j = s.to_json();
  ASSERT_TRUE(j.contains("tiers"));
  EXPECT_EQ(j["tiers"][1]["evaluations"], high);
  EXPECT_NEAR(j["screen_cost"].get<double>(), s.screen_cost, 1e-12);
  // Confirmation at the high tier: replica 0 is the screening evaluation, from the cache.
  EXPECT_EQ(s.best_fidelity, "high");
  EXPECT_EQ(s.best_replicas, 2);
  EXPECT_GE(s.cache_hits, 1u);
}

TEST(MultiFidelity, StopsWhenTheExpectedImprovementIsBelowTheNoise) {
  // High-tier noise 0.02 (twice the 1 % tolerance): the expected improvement drops below it well
  // before a 200-evaluation budget.
  const auto f = ft::make_two_tier_function(1, 0.02, 0.02);
  auto o = multi_fidelity_options(f, 200);
  const auto s = fo::Optimizer(f.variables, o).run(ft::make_evaluator(f));
  ASSERT_TRUE(s.completed);
  EXPECT_NE(s.termination.find("expected improvement"), std::string::npos) << s.termination;
  EXPECT_NE(s.termination.find("noise"), std::string::npos) << s.termination;
  EXPECT_LT(s.trace.back().cost, 100.0);
  EXPECT_GE(f.true_high(s.best_x), 0.97) << s.brief_report();
}

TEST(MultiFidelity, ResumeReplaysBothTiersAndEndsAtTheSameAnswer) {
  // Given costs: every decision (tier, budget) depends only on the answers, so a run killed
  // half-way and resumed from its journal asks the same points at the same tiers.
  const auto f = ft::make_two_tier_function(2);
  auto o = multi_fidelity_options(f, 10);
  const fo::Optimizer opt(f.variables, o);
  const auto eval = ft::make_evaluator(f);
  const std::string journal = (std::filesystem::temp_directory_path() /
                               ("fracopt_mf_" + std::to_string(::getpid()) + ".journal"))
                                  .string();
  int calls = 0, stop_after = -1;
  auto counting = [&](const fo::EvaluationRequest& r) {
    if (++calls == stop_after) throw fo::StopRun("simulated kill");
    return eval(r);
  };
  const auto full = opt.run(counting, {});
  ASSERT_TRUE(full.completed);
  const int total = calls;
  calls = 0;
  stop_after = total / 2 + 1;
  EXPECT_FALSE(opt.run(counting, {journal, false}).completed);
  calls = 0;
  stop_after = -1;
  const auto resumed = opt.run(counting, {journal, true});
  ASSERT_TRUE(resumed.completed);
  EXPECT_EQ(calls, total - total / 2);
  EXPECT_EQ(resumed.best_x, full.best_x);
  EXPECT_EQ(resumed.termination, full.termination);
  std::filesystem::remove(journal);
  std::filesystem::remove(journal + ".old");
}

TEST(MultiFidelity, OptionRules) {
  fo::OptimizerOptions o;
  o.algorithm = fo::Algorithm::kMultiFidelity;
  o.ladder = {"screening"};
  o.min_placed_fraction = 0.5;
  o.fidelity_costs = {1.0, 2.0};
  o.initial_high_points = 1;
  o.stop_ei_noise = -1;
  std::string e;
  EXPECT_FALSE(o.is_valid(&e));
  for (const char* field :
       {"ladder", "min_placed_fraction", "fidelity_costs", "initial_high_points", "stop_ei_noise"})
    EXPECT_NE(e.find(field), std::string::npos) << field << " in\n" << e;
  o = {};
  o.algorithm = fo::Algorithm::kMultiFidelity;
  o.fidelity_costs = {0.0, 1.0};
  EXPECT_FALSE(o.is_valid(&e));
  EXPECT_NE(e.find("fidelity_costs: entries must be > 0"), std::string::npos) << e;
  o.fidelity_costs = {0.1, 1.0};
  EXPECT_TRUE(o.is_valid(&e)) << e;
  EXPECT_EQ(fo::algorithm_from_string("multi_fidelity"), fo::Algorithm::kMultiFidelity);
  EXPECT_EQ(fo::to_string(fo::Algorithm::kMultiFidelity), "multi_fidelity");
}
