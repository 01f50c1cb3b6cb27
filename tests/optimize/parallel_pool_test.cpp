// The pool the CLI uses for --eval-timeout (and, with MPI, for the ranks): every request
// reported once, results in request order, an evaluation past the timeout failed without being
// waited for, its late result dropped, exceptions that end a run passed on.
#include <atomic>
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/optimize/parallel.hpp"

namespace fo = fracopt::optimize;

namespace {

fo::EvaluationResult value_of(const fo::EvaluationRequest& r) {
  fo::EvaluationResult out;
  out.pore_volume_ratio = r.x[0];
  out.placed_fraction = 1.0;
  return out;
}

std::vector<fo::EvaluationRequest> requests(std::initializer_list<double> xs) {
  std::vector<fo::EvaluationRequest> out;
  for (double x : xs) out.push_back({{x}, "screening", 1});
  return out;
}

// The optimum's re-run borrows the idle workers' cores on rank 0's node, within the node.
TEST(ParallelPool, ThreadsAfterThePoolTakeTheNodesIdleRanksCores) {
  EXPECT_EQ(fo::parallel::threads_after_pool(1, 2, 2), 2);  // run-main: 2 ranks x 1 thread
  EXPECT_EQ(fo::parallel::threads_after_pool(1, 1, 2), 1);  // serial build: as asked
  EXPECT_EQ(fo::parallel::threads_after_pool(2, 4, 6), 6);  // at most the node's cores
  EXPECT_EQ(fo::parallel::threads_after_pool(4, 2, 2), 4);  // never fewer than asked
  EXPECT_EQ(fo::parallel::threads_after_pool(0, 2, 2), 0);  // all cores stays all cores
  EXPECT_EQ(fo::parallel::threads_after_pool(1, 3, 0), 3);  // cores unknown
  const fo::parallel::World world;
  EXPECT_EQ(world.node_size(), 1);
}

TEST(ParallelPool, OneRankWithoutMpiIsOneSlot) {
  const fo::parallel::World world;
  EXPECT_EQ(world.rank(), 0);
  EXPECT_EQ(world.size(), 1);
  const auto pool = fo::parallel::make_pool(world, value_of, 0.0);
  EXPECT_EQ(pool->slots(), 1);
  std::vector<std::size_t> reported;
  const auto r = pool->evaluate(requests({0.1, 0.2, 0.3}), [&](std::size_t i, const auto& res) {
    reported.push_back(i);
    EXPECT_DOUBLE_EQ(res.pore_volume_ratio, 0.1 * static_cast<double>(i + 1));
  });
  ASSERT_EQ(r.size(), 3u);
  EXPECT_EQ(reported, (std::vector<std::size_t>{0, 1, 2}));
  EXPECT_DOUBLE_EQ(r[2].pore_volume_ratio, 0.3);
  EXPECT_GT(r[0].wall_time_s, 0.0);  // measured by the guard when the evaluator gives none
}

TEST(ParallelPool, AnEvaluationPastTheTimeoutFailsAndIsNotWaitedFor) {
  const fo::parallel::World world;
  std::atomic<int> finished{0};
  const fo::Evaluator slow_second = [&](const fo::EvaluationRequest& r) {
    if (r.x[0] == 2.0) std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    ++finished;
    return value_of(r);
  };
  {
    const auto pool = fo::parallel::make_pool(world, slow_second, 0.1);
    const auto t0 = std::chrono::steady_clock::now();
    const auto r = pool->evaluate(requests({1.0, 2.0}), {});
    const double wall =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    EXPECT_EQ(r[0].status, fo::EvaluationResult::Status::kOk);
    EXPECT_EQ(r[1].status, fo::EvaluationResult::Status::kFailed);
    EXPECT_NE(r[1].diagnostic.find("timed out"), std::string::npos) << r[1].diagnostic;
    EXPECT_DOUBLE_EQ(r[1].wall_time_s, 0.1);
    EXPECT_LT(wall, 1.0);  // not the 1.5 s of the slow evaluation
    // The one slot is busy until the abandoned evaluation ends; its result is then dropped and
    // the next request runs.
    const auto next = pool->evaluate(requests({3.0}), {});
    EXPECT_EQ(next[0].status, fo::EvaluationResult::Status::kOk);
    EXPECT_DOUBLE_EQ(next[0].pore_volume_ratio, 3.0);
    EXPECT_EQ(finished.load(), 3);
  }
}

TEST(ParallelPool, InputErrorAndStopRunEndTheBatch) {
  const fo::parallel::World world;
  const auto bad = fo::parallel::make_pool(
      world,
      [](const fo::EvaluationRequest&) -> fo::EvaluationResult {
        throw fracopt::InputError("unknown fidelity preset");
      },
      0.0);
  EXPECT_THROW(bad->evaluate(requests({1.0}), {}), fracopt::InputError);
  const auto stop = fo::parallel::make_pool(
      world,
      [](const fo::EvaluationRequest&) -> fo::EvaluationResult { throw fo::StopRun("signal"); },
      0.0);
  EXPECT_THROW(stop->evaluate(requests({1.0}), {}), fo::StopRun);
  // Any other exception is a failed evaluation, the batch goes on.
  const auto throwing = fo::parallel::make_pool(
      world,
      [](const fo::EvaluationRequest& r) -> fo::EvaluationResult {
        if (r.x[0] == 1.0) throw std::runtime_error("NaN in the pressure solve");
        return value_of(r);
      },
      0.0);
  const auto r = throwing->evaluate(requests({1.0, 2.0}), {});
  EXPECT_EQ(r[0].status, fo::EvaluationResult::Status::kFailed);
  EXPECT_NE(r[0].diagnostic.find("NaN in the pressure solve"), std::string::npos);
  EXPECT_EQ(r[1].status, fo::EvaluationResult::Status::kOk);
}

}  // namespace
