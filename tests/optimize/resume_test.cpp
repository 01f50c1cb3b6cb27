// --resume: a run stopped after k evaluations and resumed from its journal makes exactly the
// evaluations the uninterrupted run would have made after the k-th, and ends at the same answer.
#include <chrono>
#include <filesystem>
#include <fstream>
#include <signal.h>
#include <sys/wait.h>
#include <thread>
#include <unistd.h>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/journal_file.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

std::string temp_path(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fracopt_resume_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

fo::OptimizerOptions options_for(fo::Algorithm a, int budget) {
  fo::OptimizerOptions o;
  o.algorithm = a;
  o.max_evaluations = budget;
  o.ladder = {"screening", "standard"};
  o.confirm_candidates = 2;
  o.confirm_replicas = 2;
  o.common_random_numbers = false;
  o.seed = 11;
  return o;
}

struct Counting {
  fo::Evaluator inner;
  int calls = 0;
  int stop_after = -1;  // throw StopRun on this call (a simulated kill)
  fo::EvaluationResult operator()(const fo::EvaluationRequest& r) {
    if (calls == stop_after) throw fo::StopRun("simulated kill");
    ++calls;
    return inner(r);
  }
};

struct Param {
  fo::Algorithm algorithm;
  int budget;
};

}  // namespace

class Resume : public ::testing::TestWithParam<Param> {};

TEST_P(Resume, RepeatsNoEvaluationAndEndsAtTheSameAnswer) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kNoisy);
  const auto o = options_for(GetParam().algorithm, GetParam().budget);
  const fo::Optimizer opt(f.variables, o);

  Counting full{ft::make_evaluator(f)};
  const fo::RunSummary reference = opt.run(std::ref(full));
  ASSERT_TRUE(reference.completed) << reference.termination;
  const int total = full.calls;
  ASSERT_GT(total, 10);

  const std::string journal = temp_path(fo::to_string(GetParam().algorithm) + ".journal");
  Counting first{ft::make_evaluator(f)};
  first.stop_after = total / 2;
  const fo::RunSummary killed = opt.run(std::ref(first), {journal, false});
  EXPECT_FALSE(killed.completed);
  EXPECT_EQ(first.calls, total / 2);
  EXPECT_EQ(fracopt::io::read_journal(journal).records.size(), static_cast<std::size_t>(total / 2));

  Counting second{ft::make_evaluator(f)};
  const fo::RunSummary resumed = opt.run(std::ref(second), {journal, true});
  ASSERT_TRUE(resumed.completed) << resumed.termination;
  EXPECT_EQ(second.calls, total - total / 2) << "an evaluation was repeated or skipped";
  EXPECT_EQ(resumed.evaluations_from_journal, static_cast<std::uint64_t>(total / 2));
  EXPECT_EQ(resumed.evaluations_new, static_cast<std::uint64_t>(total - total / 2));
  EXPECT_EQ(resumed.best_x, reference.best_x);
  EXPECT_EQ(resumed.best_value, reference.best_value);
  EXPECT_EQ(fracopt::io::read_journal(journal).records.size(), static_cast<std::size_t>(total));

  // A second resume of a finished run evaluates nothing.
  Counting third{ft::make_evaluator(f)};
  const fo::RunSummary again = opt.run(std::ref(third), {journal, true});
  EXPECT_EQ(third.calls, 0);
  EXPECT_EQ(again.best_x, reference.best_x);
}

INSTANTIATE_TEST_SUITE_P(
    EveryAlgorithm, Resume,
    ::testing::Values(Param{fo::Algorithm::kGnDirectL, 120}, Param{fo::Algorithm::kGnCrs2Lm, 120},
                      Param{fo::Algorithm::kGnIsres, 120}, Param{fo::Algorithm::kGMlslLds, 120},
                      Param{fo::Algorithm::kLnBobyqa, 60}, Param{fo::Algorithm::kLnCobyla, 60},
                      Param{fo::Algorithm::kLnSbplx, 60}, Param{fo::Algorithm::kSurrogate, 24}),
    [](const auto& info) { return fo::to_string(info.param.algorithm); });

TEST(Resume, ConstrainedAuglagRunResumes) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  auto o = options_for(fo::Algorithm::kLnSbplx, 200);
  o.min_placed_fraction = 0.5;
  const fo::Optimizer opt(f.variables, o);
  Counting full{ft::make_evaluator(f)};
  const auto reference = opt.run(std::ref(full));
  const std::string journal = temp_path("auglag.journal");
  Counting first{ft::make_evaluator(f)};
  first.stop_after = full.calls / 3;
  opt.run(std::ref(first), {journal, false});
  Counting second{ft::make_evaluator(f)};
  const auto resumed = opt.run(std::ref(second), {journal, true});
  EXPECT_EQ(second.calls, full.calls - full.calls / 3);
  EXPECT_EQ(resumed.best_x, reference.best_x);
}

TEST(Resume, SurvivesSigkillMidRun) {
  // A real kill: a child process runs the optimizer with a slow evaluator and is SIGKILLed once
  // its journal holds some records; the parent resumes from the journal.
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  const auto o = options_for(fo::Algorithm::kLnBobyqa, 60);
  const fo::Optimizer opt(f.variables, o);
  Counting full{ft::make_evaluator(f)};
  const auto reference = opt.run(std::ref(full));

  const std::string journal = temp_path("sigkill.journal");
  std::filesystem::remove(journal);
  const pid_t child = ::fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    auto slow = [&](const fo::EvaluationRequest& r) {
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
      return ft::make_evaluator(f)(r);
    };
    opt.run(slow, {journal, false});
    ::_exit(0);
  }
  std::size_t recorded = 0;
  for (int i = 0; i < 400 && recorded < 8; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (std::filesystem::exists(journal)) {
      try {
        recorded = fracopt::io::read_journal(journal).records.size();
      } catch (const std::exception&) {
        recorded = 0;  // the header line may still be in flight
      }
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  const std::size_t kept = fracopt::io::read_journal(journal).records.size();
  ASSERT_GE(kept, 8u);
  ASSERT_LT(kept, static_cast<std::size_t>(full.calls));

  Counting second{ft::make_evaluator(f)};
  const auto resumed = opt.run(std::ref(second), {journal, true});
  EXPECT_EQ(static_cast<std::size_t>(second.calls), full.calls - kept);
  EXPECT_EQ(resumed.best_x, reference.best_x);
}

TEST(Resume, JournalOfOtherVariablesIsRefused) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  const std::string journal = temp_path("other.journal");
  auto o = options_for(fo::Algorithm::kLnBobyqa, 10);
  fo::Optimizer(f.variables, o).run(ft::make_evaluator(f), {journal, false});
  std::vector<fo::Variable> two(f.variables.begin(), f.variables.begin() + 2);
  auto eval2 = [](const fo::EvaluationRequest&) { return fo::EvaluationResult{}; };
  EXPECT_THROW(fo::Optimizer(two, o).run(eval2, {journal, true}), fracopt::InputError);
}

TEST(Resume, FreshRunKeepsTheOldJournalAside) {
  const auto f = ft::make_test_function(ft::TestFunctionKind::kSmooth);
  const std::string journal = temp_path("fresh.journal");
  auto o = options_for(fo::Algorithm::kLnBobyqa, 10);
  const fo::Optimizer opt(f.variables, o);
  opt.run(ft::make_evaluator(f), {journal, false});
  opt.run(ft::make_evaluator(f), {journal, false});
  EXPECT_TRUE(std::filesystem::exists(journal + ".old"));
  EXPECT_EQ(fracopt::io::read_journal(journal + ".old").records.size(),
            fracopt::io::read_journal(journal).records.size());
}
