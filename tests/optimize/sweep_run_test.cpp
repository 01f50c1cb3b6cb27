// The sweep engine on a cheap deterministic evaluator: statistics, plan order, failures,
// the journal and --resume repeating nothing.
#include "fracopt/optimize/sweep_run.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/journal_file.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fracopt::optimize;

// C depends on the point and the seed; velocity 0.5 fails.
EvaluationResult fake(const EvaluationRequest& r) {
  EvaluationResult out;
  if (r.x[0] == 0.5) {
    out.status = EvaluationResult::Status::kFailed;
    out.diagnostic = "unstable";
    return out;
  }
  out.pore_volume_ratio = 0.1 * r.x[0] + 0.01 * static_cast<double>(r.seed);
  out.placed_fraction = 0.5 + 0.1 * static_cast<double>(r.seed);
  out.pore_score = 0.2 * r.x[0] + 0.03 * static_cast<double>(r.seed);
  out.wall_time_s = static_cast<double>(r.seed);
  return out;
}

SweepPlan plan3() {
  SweepPlan p;
  p.axes = {{"velocity_m_s", {1.0, 2.0, 0.5}}};
  p.seeds = {1, 3};
  p.fidelity = "screening";
  return p;
}

class SweepRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt-sweep-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
};

TEST_F(SweepRun, StatisticsPerPoint) {
  SerialPool pool(fake);
  const auto out = run_sweep(plan3(), pool, {});
  ASSERT_TRUE(out.completed);
  ASSERT_EQ(out.records.size(), 6u);
  EXPECT_EQ(out.evaluations_new, 6);
  EXPECT_EQ(out.evaluations_failed, 2);
  ASSERT_EQ(out.points.size(), 3u);
  const auto& p = out.points[0];  // C = 0.11, 0.13
  EXPECT_EQ(p.n, 2);
  EXPECT_EQ(p.n_ok, 2);
  EXPECT_DOUBLE_EQ(p.mean, 0.12);
  EXPECT_NEAR(p.std_dev, 0.02 / std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(p.min, 0.11);
  EXPECT_DOUBLE_EQ(p.max, 0.13);
  EXPECT_DOUBLE_EQ(p.placed_fraction_mean, 0.7);
  EXPECT_DOUBLE_EQ(p.wall_time_mean_s, 2.0);
  EXPECT_DOUBLE_EQ(out.points[1].mean, 0.22);
  // The pore score of the same replicas: 0.23, 0.29.
  EXPECT_EQ(p.score_n, 2);
  EXPECT_NEAR(p.score_mean, 0.26, 1e-15);
  EXPECT_NEAR(p.score_std_dev, 0.06 / std::sqrt(2.0), 1e-15);
  EXPECT_DOUBLE_EQ(p.score_min, 0.23);
  EXPECT_DOUBLE_EQ(p.score_max, 0.29);
  const auto& f = out.points[2];
  EXPECT_EQ(f.n_ok, 0);
  EXPECT_TRUE(std::isnan(f.mean));
  EXPECT_TRUE(std::isnan(f.std_dev));
  // A failed evaluation is a record with its diagnostic and no measured value.
  EXPECT_FALSE(out.records[4].ok);
  EXPECT_EQ(out.records[4].diagnostic, "unstable");
  EXPECT_TRUE(std::isnan(out.records[4].pore_volume_ratio));
  EXPECT_EQ(out.records[4].index, 4u);
  EXPECT_EQ(out.records[4].phase, "sweep");
  const auto j = sweep_json(plan3(), out.points);
  EXPECT_TRUE(j["points"][2]["mean_pore_volume_ratio"].is_null());
  EXPECT_DOUBLE_EQ(j["points"][1]["mean_pore_volume_ratio"].get<double>(), 0.22);
  EXPECT_EQ(j["points"][0]["variables"]["velocity_m_s"].get<double>(), 1.0);
  EXPECT_TRUE(j["points"][2]["mean_pore_score"].is_null());
  EXPECT_NEAR(j["points"][1]["mean_pore_score"].get<double>(), 0.46, 1e-15);
  // One variable: the shape tests of both quantities. The failed point drops out; C rises from
  // 0.12 to 0.22 with s_p = 0.02/√2 on 2 dof, 2 SE = 2 s_p = 0.02828.
  ASSERT_EQ(j["shape"].size(), 2u);
  EXPECT_EQ(j["shape"][0]["quantity"], "pore_volume_ratio");
  EXPECT_EQ(j["shape"][0]["verdict"], "rise");
  EXPECT_NEAR(j["shape"][0]["last_minus_first"]["difference"].get<double>(), 0.1, 1e-12);
  EXPECT_NEAR(j["shape"][0]["last_minus_first"]["two_se"].get<double>(), 0.0282843, 1e-7);
  EXPECT_EQ(j["shape"][1]["quantity"], "pore_score");
  EXPECT_EQ(j["shape"][1]["verdict"], "rise");
}

TEST_F(SweepRun, OneReplicaHasNoStandardDeviation) {
  SweepPlan p = plan3();
  p.seeds = {2};
  SerialPool pool(fake);
  const auto out = run_sweep(p, pool, {});
  EXPECT_EQ(out.points[0].n_ok, 1);
  EXPECT_TRUE(std::isnan(out.points[0].std_dev));
  EXPECT_DOUBLE_EQ(out.points[0].mean, 0.12);
}

TEST_F(SweepRun, ResumeRepeatsNoJournaledEvaluation) {
  const std::string journal = (dir_ / "s.h5.journal").string();
  int calls = 0;
  SerialPool stopping([&](const EvaluationRequest& r) {
    if (++calls > 4) throw StopRun("killed");
    return fake(r);
  });
  const auto first = run_sweep(plan3(), stopping, {journal, false});
  EXPECT_FALSE(first.completed);
  EXPECT_EQ(fracopt::io::read_journal(journal).records.size(), 4u);

  int resumed_calls = 0;
  SerialPool counting([&](const EvaluationRequest& r) {
    ++resumed_calls;
    return fake(r);
  });
  const auto second = run_sweep(plan3(), counting, {journal, true});
  ASSERT_TRUE(second.completed);
  EXPECT_EQ(resumed_calls, 2);
  EXPECT_EQ(second.evaluations_from_journal, 4);
  EXPECT_EQ(second.evaluations_new, 2);
  EXPECT_EQ(fracopt::io::read_journal(journal).records.size(), 6u);

  SerialPool fresh(fake);
  const auto whole = run_sweep(plan3(), fresh, {});
  for (std::size_t i = 0; i < whole.records.size(); ++i) {
    EXPECT_EQ(second.records[i].index, i);
    EXPECT_EQ(second.records[i].seed, whole.records[i].seed);
    EXPECT_EQ(second.records[i].ok, whole.records[i].ok);
    if (whole.records[i].ok) {
      EXPECT_EQ(second.records[i].pore_volume_ratio, whole.records[i].pore_volume_ratio);
    }
  }
  // Resuming a finished sweep runs nothing.
  resumed_calls = 0;
  const auto third = run_sweep(plan3(), counting, {journal, true});
  EXPECT_EQ(resumed_calls, 0);
  EXPECT_EQ(third.evaluations_from_journal, 6);
}

TEST_F(SweepRun, FreshRunKeepsAnOldJournalAside) {
  const std::string journal = (dir_ / "s.h5.journal").string();
  SerialPool pool(fake);
  run_sweep(plan3(), pool, {journal, false});
  run_sweep(plan3(), pool, {journal, false});
  EXPECT_TRUE(fs::exists(journal + ".old"));
}

TEST_F(SweepRun, JournalOfOtherVariablesIsRefused) {
  const std::string journal = (dir_ / "s.h5.journal").string();
  SerialPool pool(fake);
  run_sweep(plan3(), pool, {journal, false});
  SweepPlan other = plan3();
  other.axes[0].name = "viscosity_mPa_s";
  EXPECT_THROW(run_sweep(other, pool, {journal, true}), fracopt::InputError);
}

}  // namespace
