// End-to-end check of `fracopt simulate`: exit code, the summary JSON contract (DESIGN.md §6), the
// results file and its sidecar.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fracopt/io/results_reader.hpp"

#include "../common/child_process.hpp"
#include "../common/run_command.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& command, std::string* out = nullptr) {
  return fracopt::testing::run_command(command + " 2>/dev/null", out);
}

class SimulateCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("fracopt-simulate-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const std::string exe_ = FRACOPT_EXE;
  const std::string design_ = std::string(FRACOPT_SOURCE_DIR) + "/tests/sim/data/tiny-coupled.json";
};

TEST_F(SimulateCli, WritesTheSummaryContractAndTheResultsFile) {
  const fs::path summary = dir_ / "s.json", out = dir_ / "run.h5";
  std::string stdout_text;
  ASSERT_EQ(run(exe_ + " simulate " + design_ + " --quiet --out " + out.string() + " --summary " +
                    summary.string(),
                &stdout_text),
            0);
  std::ifstream in(summary);
  const auto j = nlohmann::json::parse(in);
  EXPECT_EQ(j.at("schema"), "fracopt.summary/1");
  EXPECT_EQ(j.at("design"), "tiny-coupled");
  EXPECT_EQ(j.at("status"), "ok");
  for (const char* key : {"pore_volume_ratio", "bank", "particles", "stages", "fidelity",
                          "wall_time_s", "steps", "diagnostics"}) {
    EXPECT_TRUE(j.contains(key)) << key;
  }
  for (const char* key : {"left_m", "right_m", "equilibrium_height_m", "volume_m3",
                          "particle_volume_m3", "columns_x_m", "height_m"}) {
    EXPECT_TRUE(j.at("bank").contains(key)) << key;
  }
  const auto& p = j.at("particles");
  EXPECT_GT(p.at("injected").get<int>(), 0);
  EXPECT_EQ(j.at("fidelity").at("preset"), "screening");
  EXPECT_GT(j.at("steps").at("dem").get<int>(), j.at("steps").at("cfd").get<int>());
  EXPECT_GT(j.at("steps").at("cfd").get<int>(), 0);
  // stdout carries the same summary.
  EXPECT_EQ(nlohmann::json::parse(stdout_text), j);

  // The results file echoes the design and holds the series and snapshots at 0, 0.05, 0.1 s.
  ASSERT_TRUE(fs::exists(out));
  EXPECT_TRUE(fs::exists(dir_ / "run.xmf"));
  EXPECT_FALSE(fs::exists(dir_ / "run.h5.partial"));
  fracopt::io::ResultsReader r(out);
  EXPECT_EQ(r.read_summary().pore_volume_ratio, j.at("pore_volume_ratio").get<double>());
  EXPECT_EQ(r.snapshot_count(), 3u);
  EXPECT_GE(r.read_series().time_s.size(), 10u);
  EXPECT_NE(r.read_design_json().find("tiny-coupled"), std::string::npos);
}

TEST_F(SimulateCli, BadDesignExitsTwoAndWritesNothing) {
  const fs::path bad = dir_ / "bad.json";
  std::ofstream(bad)
      << R"({"schema": "fracopt.design/1", "name": "x", "fluid": {"viscosity_mPa_s": -3}})";
  const fs::path out = dir_ / "o.h5", summary = dir_ / "o.json";
  EXPECT_EQ(run(exe_ + " simulate " + bad.string() + " --out " + out.string() + " --summary " +
                summary.string()),
            2);
  EXPECT_FALSE(fs::exists(out));
  EXPECT_FALSE(fs::exists(summary));
  EXPECT_FALSE(fs::exists(dir_ / "o.h5.partial"));
}

// Text the JSON library rejects without a position of its own (an overflowing number) or not
// at all (unbounded nesting), and files that are not files: exit 2 from both validate and
// simulate, with file, line:column and what was expected; nothing written.
TEST_F(SimulateCli, MalformedDesignTextExitsTwoWithItsPosition) {
  std::ifstream in(design_);
  std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  struct Case {
    const char* name;
    std::string text, fragment;
  };
  const std::vector<Case> cases = {
      {"overflow", with("\"viscosity_mPa_s\": 20", "\"viscosity_mPa_s\": 1e400"),
       ":6:32: number 1e400 overflows a double"},
      {"deep",
       with("\"threads\": 1", "\"threads\": " + std::string(70, '[') + "1" + std::string(70, ']')),
       ": nested deeper than 64"},
      {"truncated", good.substr(0, good.find("\"injection\"")), ": syntax error"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const fs::path bad = dir_ / (std::string(c.name) + ".json");
    std::ofstream(bad, std::ios::binary) << c.text;
    const fs::path out = dir_ / "o.h5";
    for (const std::string& args :
         {" validate " + bad.string(), " simulate " + bad.string() + " --out " + out.string()}) {
      SCOPED_TRACE(args);
      std::string text;
      EXPECT_EQ(fracopt::testing::run_command(exe_ + args + " 2>&1", &text), 2);
      EXPECT_NE(text.find(bad.string() + ":"), std::string::npos) << text;
      EXPECT_NE(text.find(c.fragment), std::string::npos) << text;
      EXPECT_FALSE(fs::exists(out));
      EXPECT_FALSE(fs::exists(dir_ / "o.h5.partial"));
    }
  }
  std::string text;
  EXPECT_EQ(fracopt::testing::run_command(exe_ + " simulate " + dir_.string() + " 2>&1", &text), 2);
  EXPECT_NE(text.find("is a directory"), std::string::npos) << text;
}

// SIGINT and SIGTERM end the run at its next step: exit 128 + the signal, a summary with status
// "interrupted", and the results file renamed into place, complete up to where the run got.
TEST_F(SimulateCli, SignalEndsTheRunWithWhatItReached) {
  std::ifstream in(design_);
  auto d = nlohmann::json::parse(in);
  d["injection"]["schedule"]["duration_s"] = 5.0;  // minutes of wall time: only a signal ends it
  const fs::path design = dir_ / "long.json";
  std::ofstream(design) << d.dump();
  for (const int sig : {SIGINT, SIGTERM}) {
    SCOPED_TRACE(sig);
    const fs::path out = dir_ / "run.h5", summary = dir_ / "s.json", log = dir_ / "log.txt";
    fs::remove(out);
    fs::remove(summary);
    const pid_t pid =
        fracopt::testing::spawn_child({exe_, "simulate", design.string(), "--quiet", "--out",
                                       out.string(), "--summary", summary.string()},
                                      log.string());
    ASSERT_GT(pid, 0);
    // The run is under way once the results file exists under its temporary name.
    ASSERT_TRUE(fracopt::testing::wait_until([&] { return fs::exists(dir_ / "run.h5.partial"); },
                                             std::chrono::seconds(60)));
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    ::kill(pid, sig);
    EXPECT_EQ(fracopt::testing::wait_child(pid), 128 + sig);
    std::ifstream lin(log);
    const std::string text((std::istreambuf_iterator<char>(lin)), std::istreambuf_iterator<char>());
    EXPECT_NE(text.find("interrupted at t = "), std::string::npos) << text;

    std::ifstream sin(summary);
    const auto j = nlohmann::json::parse(sin);
    EXPECT_EQ(j.at("status"), "interrupted");
    bool named = false;
    for (const auto& msg : j.at("diagnostics"))
      named = named ||
              msg.get<std::string>().rfind("interrupted by signal " + std::to_string(sig), 0) == 0;
    EXPECT_TRUE(named) << j.at("diagnostics").dump();
    EXPECT_GT(j.at("steps").at("cfd").get<int>(), 0);

    EXPECT_FALSE(fs::exists(dir_ / "run.h5.partial"));
    fracopt::io::ResultsReader r(out);
    EXPECT_EQ(r.read_summary().status, fracopt::io::RunStatus::interrupted);
    const auto series = r.read_series();
    ASSERT_FALSE(series.time_s.empty());
    EXPECT_LT(series.time_s.back(), 5.0);
  }
}

TEST_F(SimulateCli, UnstableRunExitsThreeWithAFailedSummary) {
  std::ifstream in(design_);
  auto d = nlohmann::json::parse(in);
  d["numerics"]["dem_dt_s"] = 5e-5;  // far above the Hertz contact time
  const fs::path unstable = dir_ / "unstable.json", summary = dir_ / "u.json", out = dir_ / "u.h5";
  std::ofstream(unstable) << d.dump();
  EXPECT_EQ(run(exe_ + " simulate " + unstable.string() + " --quiet --summary " + summary.string() +
                " --out " + out.string()),
            3);
  std::ifstream sin(summary);
  const auto j = nlohmann::json::parse(sin);
  EXPECT_EQ(j.at("status"), "failed");
  bool named = false;
  for (const auto& msg : j.at("diagnostics"))
    named = named || msg.get<std::string>().find("failed:") == 0;
  EXPECT_TRUE(named) << j.at("diagnostics").dump();
  EXPECT_TRUE(fs::exists(out)) << "what a failed run wrote is kept";
}

}  // namespace
