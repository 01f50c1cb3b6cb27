// Batching in the optimizer (docs/mpi.md): with a pool of several slots the surrogate's initial
// design and each ladder level's replicas go out as one batch, finish in any order, and the run
// must still make the serial run's evaluations with the serial run's scores, failures included.
#include <algorithm>
#include <filesystem>
#include <unistd.h>

#include <gtest/gtest.h>

#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

// Several slots that finish a batch last request first: the worst order for a driver that
// relied on completion order.
class ReversePool final : public fo::EvaluationPool {
 public:
  explicit ReversePool(fo::Evaluator e) : evaluate_(std::move(e)) {}
  std::vector<fo::EvaluationResult> evaluate(const std::vector<fo::EvaluationRequest>& requests,
                                             const OnDone& on_done) override {
    largest_batch = std::max(largest_batch, requests.size());
    std::vector<fo::EvaluationResult> out(requests.size());
    for (std::size_t k = requests.size(); k-- > 0;) {
      out[k] = fo::evaluate_guarded(evaluate_, requests[k]);
      if (on_done) on_done(k, out[k]);
    }
    return out;
  }
  int slots() const override { return 3; }
  std::size_t largest_batch = 0;

 private:
  fo::Evaluator evaluate_;
};

// The noisy test function, failing for one seed in four: the failure penalty depends on the
// evaluations scored before, which batching must not reorder.
fo::Evaluator failing(const ft::TestFunction& f) {
  return [inner = ft::make_evaluator(f)](const fo::EvaluationRequest& r) {
    if (r.seed % 4 == 1) {
      fo::EvaluationResult out;
      out.status = fo::EvaluationResult::Status::kFailed;
      out.diagnostic = "synthetic failure";
      return out;
    }
    return inner(r);
  };
}

struct Param {
  fo::Algorithm algorithm;
  int budget;
};

}  // namespace

class Batched : public ::testing::TestWithParam<Param> {};

TEST_P(Batched, MakesTheSerialRunsEvaluationsWithItsScores) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kNoisy);
  fo::OptimizerOptions o;
  o.algorithm = GetParam().algorithm;
  o.max_evaluations = GetParam().budget;
  o.ladder = {"screening", "standard"};
  o.confirm_candidates = 3;
  o.confirm_replicas = 3;
  o.common_random_numbers = false;
  o.seed = 5;
  // A cap above every value leaves the penalty worst_ok - margin * (best_ok - worst_ok), which
  // moves with each scored evaluation: scoring a batch's failure when it finishes instead of
  // where the serial run reaches it would show here.
  o.failure_value = 10.0;
  const fo::Optimizer opt(f.variables, o);
  const fo::RunSummary serial = opt.run(failing(f));
  ReversePool pool(failing(f));
  const std::string journal = (std::filesystem::temp_directory_path() /
                               ("fracopt_batched_" + std::to_string(::getpid()) + "_" +
                                fo::to_string(GetParam().algorithm) + ".journal"))
                                  .string();
  const fo::RunSummary batched = opt.run(pool, {journal, false});
  ASSERT_TRUE(serial.completed && batched.completed);
  EXPECT_GE(pool.largest_batch, 6u);  // at least the confirmation of the standard level
  ASSERT_EQ(batched.records.size(), serial.records.size());
  std::size_t failed = 0;
  for (std::size_t i = 0; i < serial.records.size(); ++i) {
    const auto &a = serial.records[i], &b = batched.records[i];
    EXPECT_EQ(a.x, b.x) << i;
    EXPECT_EQ(a.fidelity, b.fidelity) << i;
    EXPECT_EQ(a.seed, b.seed) << i;
    EXPECT_EQ(a.phase, b.phase) << i;
    EXPECT_EQ(a.ok, b.ok) << i;
    EXPECT_EQ(a.objective, b.objective) << i;
    if (!a.ok) ++failed;
  }
  EXPECT_GT(failed, 0u);
  EXPECT_EQ(batched.best_x, serial.best_x);
  EXPECT_EQ(batched.best_value, serial.best_value);

  // A batched run's journal serves a resume completely.
  int calls = 0;
  const fo::RunSummary resumed = opt.run(
      [&](const fo::EvaluationRequest& r) {
        ++calls;
        return failing(f)(r);
      },
      {journal, true});
  EXPECT_EQ(calls, 0);
  EXPECT_EQ(resumed.best_x, serial.best_x);
  std::filesystem::remove(journal);
}

INSTANTIATE_TEST_SUITE_P(LhsAndLadder, Batched,
                         ::testing::Values(Param{fo::Algorithm::kSurrogate, 24},
                                           Param{fo::Algorithm::kLnSbplx, 40}),
                         [](const auto& info) { return fo::to_string(info.param.algorithm); });
