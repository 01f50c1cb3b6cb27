#include "fracopt/io/evaluation_table.hpp"

#include <cmath>
#include <filesystem>
#include <limits>
#include <unistd.h>

#include <H5Cpp.h>
#include <gtest/gtest.h>

namespace fi = fracopt::io;

namespace {

std::filesystem::path temp_dir() {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fracopt_evtable_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

fi::EvaluationTable table(int n) {
  fi::EvaluationTable t;
  t.variable_names = {"velocity_m_s", "gap_s"};
  t.variable_units = {"m/s", "s"};
  for (int i = 0; i < n; ++i) {
    fi::EvaluationRecord r;
    r.index = i;
    r.phase = i < n - 1 ? "screen" : "confirm";
    r.x = {0.2 + 0.01 * i, 0.5};
    r.fidelity = i < n - 1 ? "screening" : "standard";
    r.seed = 100 + i;
    r.ok = i != 1;
    r.pore_volume_ratio = r.ok ? 0.3 + 0.001 * i : std::numeric_limits<double>::quiet_NaN();
    r.placed_fraction = 0.8;
    r.pore_score = r.ok ? 0.25 + 0.001 * i : std::numeric_limits<double>::quiet_NaN();
    r.objective = r.ok ? r.pore_volume_ratio : -0.01;
    r.wall_time_s = 60.0 * i;
    r.diagnostic = r.ok ? "" : "NaN velocity in cell 42";
    r.summary_json =
        R"({"schema":"fracopt.summary/1","status":")" + std::string(r.ok ? "ok" : "failed") + "\"}";
    t.records.push_back(r);
  }
  return t;
}

}  // namespace

TEST(EvaluationTable, CompoundRowsRoundTripWithUnits) {
  const std::string path = (temp_dir() / "t.h5").string();
  const auto t = table(4);
  fi::write_optimization_results(path, t, {{"schema", "fracopt.optimum/1"}, {"x", {1, 2}}});
  EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));

  H5::H5File f(path, H5F_ACC_RDONLY);
  const auto back = fi::read_evaluation_table(f);
  EXPECT_EQ(back.variable_names, t.variable_names);
  EXPECT_EQ(back.variable_units, t.variable_units);
  ASSERT_EQ(back.records.size(), 4u);
  for (int i = 0; i < 4; ++i) {
    const auto& a = back.records[i];
    const auto& b = t.records[i];
    EXPECT_EQ(a.index, b.index);
    EXPECT_EQ(a.phase, b.phase);
    EXPECT_EQ(a.x, b.x);
    EXPECT_EQ(a.fidelity, b.fidelity);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.ok, b.ok);
    EXPECT_EQ(a.objective, b.objective);
    EXPECT_EQ(a.wall_time_s, b.wall_time_s);
    EXPECT_EQ(a.diagnostic, b.diagnostic);
    EXPECT_EQ(a.summary_json, b.summary_json);
  }
  EXPECT_TRUE(std::isnan(back.records[1].pore_volume_ratio));
  EXPECT_EQ(back.records[2].pore_score, t.records[2].pore_score);
  EXPECT_TRUE(std::isnan(back.records[1].pore_score));

  // The columns are named for scripts and ParaView, not only for our reader.
  H5::DataSet ds = f.openDataSet("evaluations");
  H5::CompType ct = ds.getCompType();
  EXPECT_GE(ct.getMemberIndex("velocity_m_s"), 0);
  EXPECT_GE(ct.getMemberIndex("summary_json"), 0);
  std::string units;
  H5::Attribute a = ds.openAttribute("units");
  a.read(a.getStrType(), units);
  EXPECT_NE(units.find(R"("gap_s":"s")"), std::string::npos);
  EXPECT_NE(units.find(R"("wall_time_s":"s")"), std::string::npos);
  EXPECT_EQ(fi::read_optimum(f)["schema"], "fracopt.optimum/1");
}

// A sweep file written before the pore score existed (the fuzz corpus keeps one): its table has
// no pore_score column, and reads with the score NaN and everything else as it was.
TEST(EvaluationTable, TablesWithoutThePoreScoreColumnStillRead) {
  H5::H5File f(std::string(FRACOPT_SOURCE_DIR) + "/tests/fuzz/corpus/results/sweep.h5",
               H5F_ACC_RDONLY);
  const auto t = fi::read_evaluation_table(f);
  ASSERT_FALSE(t.records.empty());
  EXPECT_TRUE(std::isnan(t.records[0].pore_score));
  EXPECT_GT(t.records[0].pore_volume_ratio, 0.0);
  EXPECT_FALSE(t.records[0].summary_json.empty());
}

TEST(EvaluationTable, EmptyTableAndMismatchedRows) {
  const auto dir = temp_dir();
  const std::string path = (dir / "empty.h5").string();
  fi::write_optimization_results(path, table(0), nlohmann::json::object());
  H5::H5File f(path, H5F_ACC_RDONLY);
  EXPECT_TRUE(fi::read_evaluation_table(f).records.empty());

  auto bad = table(2);
  bad.records[1].x.push_back(1.0);
  EXPECT_THROW(fi::write_optimization_results((dir / "bad.h5").string(), bad, {}),
               std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(dir / "bad.h5"));
}
