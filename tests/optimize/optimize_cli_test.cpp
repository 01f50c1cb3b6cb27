// End-to-end check of `fracopt optimize` on the real (coupled) objective at CI size: the results
// file, the journal, --resume repeating nothing, the report, and bad input.
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <unistd.h>

#include <gtest/gtest.h>

#include "fracopt/io/journal_file.hpp"
#include "fracopt/io/optimize_results_reader.hpp"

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

}  // namespace
