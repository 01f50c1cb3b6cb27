// End-to-end check of `fracopt optimize` on the real (coupled) objective at CI size: the results
// file, the journal, --resume repeating nothing, the report, and bad input.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fracopt/io/journal_file.hpp"
#include "fracopt/io/optimize_results_reader.hpp"

#include "../common/child_process.hpp"
#include "../common/evaluation_checkpoints.hpp"
#include "../common/run_command.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& command, std::string* out = nullptr) {
  return fracopt::testing::run_command(command + " 2>&1", out);
}

class OptimizeCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt-optimize-" + std::to_string(::getpid()) + "-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const std::string exe_ = FRACOPT_EXE;
  const std::string design_ =
      std::string(FRACOPT_SOURCE_DIR) + "/tests/optimize/tiny-optimize.json";
};

TEST_F(OptimizeCli, RunsResumesWithoutRepeatingAndWritesTheReport) {
  const fs::path rep = dir_ / "rep";
  std::string text;
  ASSERT_EQ(run(exe_ + " optimize " + design_ + " --quiet --report " + rep.string(), &text), 0)
      << text;
  const fs::path results = rep / "optimize.h5";
  ASSERT_TRUE(fs::exists(results));
  EXPECT_TRUE(fs::exists(rep / "report.html"));
  EXPECT_TRUE(fs::exists(rep / "report.md"));
  const auto journal = fracopt::io::read_journal(results.string() + ".journal");
  const std::size_t evaluations = journal.records.size();
  // 3 screening evaluations, then 3 candidates × 3 seeds of which the 3 first seeds are cached.
  EXPECT_EQ(evaluations, 9u);
  const auto file = fracopt::io::read_optimize_results(results);
  ASSERT_TRUE(file.evaluations.has_value());
  EXPECT_EQ(file.evaluations->size(), evaluations);
  // The design has no stage block: /stage_design says so instead of guessing a stage.
  ASSERT_TRUE(file.stage_design.has_value());
  EXPECT_NE(file.stage_design->dump().find("no stage block"), std::string::npos)
      << file.stage_design->dump();
  // The optimum's replica, re-run, brings its series and snapshots: the report draws the
  // sandbank and C(t) at the optimum from this one file, and the re-run left nothing behind.
  EXPECT_TRUE(file.has_series);
  EXPECT_TRUE(file.has_snapshots);
  EXPECT_EQ(text.find("re-run gave"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(results.string() + ".optimum-run.h5"));
  EXPECT_FALSE(fs::exists(results.string() + ".optimum-run.xmf"));
  std::ifstream md(rep / "report.md");
  const std::string report((std::istreambuf_iterator<char>(md)), std::istreambuf_iterator<char>());
  EXPECT_NE(report.find("Sandbank from the particle snapshot"), std::string::npos);
  EXPECT_NE(report.find("Pore volume ratio and bank height"), std::string::npos);

  // Resuming a finished run re-uses every evaluation and runs none.
  ASSERT_EQ(
      run(exe_ + " optimize " + design_ + " --quiet --resume --report " + rep.string(), &text), 0)
      << text;
  EXPECT_NE(text.find("evaluations: 0 new, 9 from the journal"), std::string::npos) << text;
  EXPECT_EQ(fracopt::io::read_journal(results.string() + ".journal").records.size(), evaluations);
}

TEST_F(OptimizeCli, DesignWithoutOptimizationBlockIsBadInput) {
  const std::string sim_only =
      std::string(FRACOPT_SOURCE_DIR) + "/tests/sim/data/tiny-coupled.json";
  std::string text;
  EXPECT_EQ(run(exe_ + " optimize " + sim_only + " --out " + (dir_ / "x.h5").string(), &text), 2);
  EXPECT_NE(text.find("/optimization"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir_ / "x.h5"));
  EXPECT_FALSE(fs::exists(dir_ / "x.h5.journal"));
}

TEST_F(OptimizeCli, ResumeWithoutJournalIsBadInput) {
  std::string text;
  EXPECT_EQ(
      run(exe_ + " optimize " + design_ + " --resume --out " + (dir_ / "y.h5").string(), &text), 2);
  EXPECT_NE(text.find("no journal"), std::string::npos) << text;
}

// The journal's lines less the wall times (the record's and its summary's).
std::vector<nlohmann::json> journal_without_wall_times(const std::string& journal) {
  std::ifstream j(journal);
  std::vector<nlohmann::json> out;
  for (std::string l; std::getline(j, l);) {
    auto rec = nlohmann::json::parse(l);
    if (rec.contains("summary_json")) {
      rec.erase("wall_time_s");
      auto summary = nlohmann::json::parse(rec.at("summary_json").get<std::string>());
      summary.erase("wall_time_s");
      summary.erase("timing");
      rec["summary_json"] = summary;
    }
    out.push_back(std::move(rec));
  }
  return out;
}

using fracopt::testing::evaluation_checkpoints;

// SIGTERM once the first screening evaluation has written a checkpoint: it writes a last one,
// is not journalled, and the run exits 143; --resume continues that evaluation from its
// checkpoint, and the journal and the optimum are those of a run nobody interrupted.
TEST_F(OptimizeCli, SignalledEvaluationContinuesFromItsCheckpointOnResume) {
  const std::vector<std::string> small = {
      "--quiet", "--threads",          "1", "--max-evals", "2", "--confirm-candidates",
      "1",       "--confirm-replicas", "1"};
  std::string flags;
  for (const auto& a : small) flags += " " + a;
  const fs::path ref = dir_ / "ref.h5", out = dir_ / "cut.h5", log = dir_ / "log.txt";
  std::string text;
  ASSERT_EQ(run(exe_ + " optimize " + design_ + flags + " --out " + ref.string(), &text), 0)
      << text;

  std::vector<std::string> argv = {exe_, "optimize", design_};
  argv.insert(argv.end(), small.begin(), small.end());
  for (const char* a : {"--checkpoint-every", "0.02", "--out"}) argv.emplace_back(a);
  argv.push_back(out.string());
  const pid_t pid = fracopt::testing::spawn_child(argv, log.string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(fracopt::testing::wait_until([&] { return !evaluation_checkpoints(dir_).empty(); },
                                           std::chrono::seconds(120)));
  ::kill(pid, SIGTERM);
  EXPECT_EQ(fracopt::testing::wait_child(pid), 143);
  const std::string journal = out.string() + ".journal";
  ASSERT_EQ(journal_without_wall_times(journal).size(), 1u) << "nothing but the header";
  ASSERT_EQ(evaluation_checkpoints(dir_).size(), 1u);

  ASSERT_EQ(run(exe_ + " optimize " + design_ + flags + " --checkpoint-every 0.02 --resume --out " +
                    out.string(),
                &text),
            0)
      << text;
  const auto at = text.find("continued from ");
  ASSERT_NE(at, std::string::npos) << text;
  const auto t_at = text.find(" at t = ", at);
  ASSERT_NE(t_at, std::string::npos) << text;
  EXPECT_GT(std::stod(text.substr(t_at + 8)), 0.0) << text;
  EXPECT_TRUE(evaluation_checkpoints(dir_).empty()) << "journalled: the checkpoint is removed";
  EXPECT_EQ(journal_without_wall_times(journal),
            journal_without_wall_times(ref.string() + ".journal"));
  const auto a = fracopt::io::read_optimize_results(ref);
  const auto b = fracopt::io::read_optimize_results(out);
  ASSERT_TRUE(a.evaluations && b.evaluations);
  EXPECT_EQ(a.evaluations->x, b.evaluations->x);
  EXPECT_EQ(a.evaluations->seed, b.evaluations->seed);
  EXPECT_EQ(a.evaluations->pore_volume_ratio, b.evaluations->pore_volume_ratio);
  ASSERT_TRUE(a.optimum && b.optimum);
  EXPECT_EQ(a.optimum->at("x"), b.optimum->at("x"));
}

// --checkpoint-every must be a number of model seconds >= 0 (exit 2, nothing run).
TEST_F(OptimizeCli, NegativeCheckpointIntervalIsBadInput) {
  std::string text;
  EXPECT_EQ(run(exe_ + " optimize " + design_ + " --checkpoint-every -1 --out " +
                    (dir_ / "z.h5").string(),
                &text),
            2)
      << text;
  EXPECT_NE(text.find("--checkpoint-every"), std::string::npos) << text;
  EXPECT_FALSE(fs::exists(dir_ / "z.h5.journal"));
}

}  // namespace
