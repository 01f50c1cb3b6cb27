// Failed evaluations are recorded with their diagnostic, scored by the documented penalty, and
// the run goes on; StopRun ends a run; InputError from the evaluator propagates.
#include <cmath>
#include <limits>
#include <stdexcept>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

fo::OptimizerOptions options_for(fo::Algorithm a, int budget) {
  fo::OptimizerOptions o;
  o.algorithm = a;
  o.max_evaluations = budget;
  o.ladder = {"analytic"};
  o.confirm_candidates = 1;
  o.confirm_replicas = 1;
  return o;
}

// NaN where the gap is long (u_3 > 0.8), an exception where viscosity is high (u_1 > 0.8),
// a reported failure where velocity is low (u_0 < 0.2): regions every search visits.
fo::EvaluationResult flaky(const ft::TestFunction& f, const fo::EvaluationRequest& r) {
  const double u0 = (r.x[0] - 0.20) / 0.15, u1 = (r.x[1] - 10) / 50, u3 = (r.x[3] - 0.1) / 0.9;
  if (u1 > 0.8) throw std::runtime_error("solver diverged");
  fo::EvaluationResult res = ft::make_evaluator(f)(r);
  if (u3 > 0.8) res.pore_volume_ratio = std::numeric_limits<double>::quiet_NaN();
  if (u0 < 0.2) {
    res.status = fo::EvaluationResult::Status::kFailed;
    res.diagnostic = "overlap exceeded 5 % of the diameter";
  }
  return res;
}

}  // namespace

TEST(Failures, PenalisedRecordedAndTheRunGoesOn) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  for (auto a : {fo::Algorithm::kGnDirectL, fo::Algorithm::kSurrogate}) {
    const int budget = a == fo::Algorithm::kSurrogate ? 40 : 400;
    const auto s =
        fo::Optimizer(f.variables, options_for(a, budget)).run([&](const fo::EvaluationRequest& r) {
          return flaky(f, r);
        });
    ASSERT_TRUE(s.completed) << s.termination;
    EXPECT_GT(s.evaluations_failed, 0u) << fo::to_string(a);
    EXPECT_GE(f.true_value(s.best_x), 0.99) << s.brief_report();

    // Replay the penalty rule over the records in order: min(0, worst - 0.1 (best - worst)).
    bool any = false;
    double worst = 0, best = 0;
    int failed = 0, threw = 0, nan = 0, reported = 0;
    for (const auto& r : s.records) {
      if (r.ok) {
        EXPECT_EQ(r.objective, r.pore_volume_ratio);
        if (!any) worst = best = r.objective;
        worst = std::min(worst, r.objective), best = std::max(best, r.objective);
        any = true;
        continue;
      }
      ++failed;
      const double expected = any ? std::min(0.0, worst - 0.1 * (best - worst)) : 0.0;
      EXPECT_DOUBLE_EQ(r.objective, expected);
      EXPECT_FALSE(r.diagnostic.empty());
      if (r.diagnostic.find("evaluator threw: solver diverged") != std::string::npos) ++threw;
      if (r.diagnostic.find("non-finite result") != std::string::npos) ++nan;
      if (r.diagnostic.find("overlap exceeded") != std::string::npos) ++reported;
    }
    EXPECT_EQ(static_cast<std::uint64_t>(failed), s.evaluations_failed);
    EXPECT_GT(threw, 0) << fo::to_string(a);
    EXPECT_GT(nan, 0) << fo::to_string(a);
    EXPECT_GT(reported, 0) << fo::to_string(a);
  }
}

TEST(Failures, StopRunEndsTheRunWithoutAnOptimum) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  int calls = 0;
  const auto s = fo::Optimizer(f.variables, options_for(fo::Algorithm::kLnCobyla, 100))
                     .run([&](const fo::EvaluationRequest& r) {
                       if (++calls > 5) throw fo::StopRun("user interrupt");
                       return ft::make_evaluator(f)(r);
                     });
  EXPECT_FALSE(s.completed);
  EXPECT_NE(s.termination.find("user interrupt"), std::string::npos);
  EXPECT_EQ(s.evaluations_new, 5u);
  EXPECT_TRUE(s.best_x.empty());
}

TEST(Failures, InputErrorFromTheEvaluatorPropagates) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  for (auto a : {fo::Algorithm::kLnBobyqa, fo::Algorithm::kSurrogate}) {
    fo::Optimizer opt(f.variables, options_for(a, 20));
    EXPECT_THROW(opt.run([](const fo::EvaluationRequest&) -> fo::EvaluationResult {
      throw fracopt::InputError("designs/x.json: /fluid/viscosity_mPa_s: must be > 0, got -3");
    }),
                 fracopt::InputError);
  }
}

TEST(Failures, AllFailedRunCompletesAndSaysSo) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  const auto s = fo::Optimizer(f.variables, options_for(fo::Algorithm::kSurrogate, 12))
                     .run([](const fo::EvaluationRequest&) -> fo::EvaluationResult {
                       throw std::runtime_error("no solver");
                     });
  ASSERT_TRUE(s.completed);
  EXPECT_EQ(s.evaluations_failed, s.evaluations_new);
  EXPECT_EQ(s.best_value, 0.0);  // failure_value: no run succeeded
}
