// End-to-end check of `fracopt simulate`: exit code, the summary JSON contract (DESIGN.md §6), the
// results file and its sidecar.
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <sys/stat.h>
#include <thread>
#include <unistd.h>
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
  // Issue 16: the pore score and the time averages, with the formulation that made them.
  const auto& o = j.at("objective");
  EXPECT_GE(o.at("samples").get<int>(), 10);
  EXPECT_NEAR(o.at("window_start_s").get<double>(), 0.05, 1e-12);  // one 0.05 s pulse period
  EXPECT_NEAR(o.at("window_end_s").get<double>(), 0.1, 1e-12);     // 0.08 + settle_after 0.02
  EXPECT_EQ(o.at("formulation").at("outline"), "envelope");
  EXPECT_EQ(o.at("formulation").at("settle_rule"), "displacement");
  EXPECT_EQ(o.at("formulation").at("stop_rule"), "settle_after");
  EXPECT_EQ(o.at("formulation").at("average_window"), "final pulse period");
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
  ASSERT_TRUE(r.read_summary().objective.has_value());
  EXPECT_EQ(r.read_summary().objective->pore_score_mean, o.at("pore_score_mean").get<double>());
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
    EXPECT_EQ(r.read_summary().status, fracopt::io::RunStatus::kInterrupted);
    const auto series = r.read_series();
    ASSERT_FALSE(series.time_s.empty());
    EXPECT_LT(series.time_s.back(), 5.0);
  }
}

// A folder that refuses new files is refused before any work, like a missing one (exit 2). As
// root a mode-0555 folder is writable, so the test then uses /sys, read-only in a container.
TEST_F(SimulateCli, UnwritableOutputFolderIsExitTwoBeforeAnyWork) {
  fs::path folder = dir_ / "read-only";
  if (::geteuid() == 0) {
    folder = "/sys";
    if (::access("/sys", W_OK) == 0 && ::mkdir("/sys/fracopt-probe", 0755) == 0) {
      ::rmdir("/sys/fracopt-probe");
      GTEST_SKIP() << "running as root with a writable /sys: no unwritable folder to test";
    }
  } else {
    fs::create_directories(folder);
    fs::permissions(folder, fs::perms::owner_read | fs::perms::owner_exec);
  }
  for (const char* option : {" --out ", " --summary "}) {
    std::string text;
    EXPECT_EQ(
        fracopt::testing::run_command(
            exe_ + " simulate " + design_ + option + (folder / "x.out").string() + " 2>&1", &text),
        2)
        << text;
    EXPECT_NE(text.find("is not writable"), std::string::npos) << text;
  }
  if (folder != "/sys") fs::permissions(folder, fs::perms::owner_all);
}

// A file-size limit that the results file passes mid-run (RLIMIT_FSIZE with SIGXFSZ ignored, so
// writes fail with EFBIG as on a full disk): exit 4 naming the file and the reason, the partial
// file removed, nothing under the final names. At every limit, from the first write to the last.
TEST_F(SimulateCli, FileSizeLimitMidRunIsExitFourWithNothingLeft) {
  for (const int limit : {2000, 60000, 100000}) {
    SCOPED_TRACE(limit);
    const fs::path out = dir_ / "run.h5", summary = dir_ / "s.json";
    std::string text;
    const int rc = fracopt::testing::run_command(
        "trap '' XFSZ; exec prlimit --fsize=" + std::to_string(limit) + " " + exe_ + " simulate " +
            design_ + " --quiet --out " + out.string() + " --summary " + summary.string() +
            " 2>&1 >/dev/null",
        &text);
    EXPECT_EQ(rc, 4) << text;
    EXPECT_NE(text.find("run.h5.partial"), std::string::npos) << text;
    EXPECT_NE(text.find("File too large"), std::string::npos) << text;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(dir_ / "run.h5.partial"));
    EXPECT_FALSE(fs::exists(dir_ / "run.xmf"));
    EXPECT_FALSE(fs::exists(summary));
  }
}

// A second run with the same --out while the first is writing: refused (exit 4) without touching
// the first one's file, which then finishes intact.
TEST_F(SimulateCli, ResultsFileHeldByAnotherRunIsExitFourAndLeftAlone) {
  std::ifstream in(design_);
  auto d = nlohmann::json::parse(in);
  d["injection"]["schedule"]["duration_s"] = 5.0;
  const fs::path design = dir_ / "long.json", out = dir_ / "run.h5", log = dir_ / "log.txt";
  std::ofstream(design) << d.dump();
  const pid_t first = fracopt::testing::spawn_child(
      {exe_, "simulate", design.string(), "--quiet", "--out", out.string()}, log.string());
  ASSERT_GT(first, 0);
  const fs::path partial = dir_ / "run.h5.partial";
  ASSERT_TRUE(
      fracopt::testing::wait_until([&] { return fs::exists(partial); }, std::chrono::seconds(60)));
  std::this_thread::sleep_for(std::chrono::milliseconds(500));
  const auto size_before = fs::file_size(partial);
  std::string text;
  EXPECT_EQ(fracopt::testing::run_command(
                exe_ + " simulate " + design.string() + " --quiet --out " + out.string() + " 2>&1",
                &text),
            4);
  EXPECT_NE(text.find("another process is writing it"), std::string::npos) << text;
  EXPECT_GE(fs::file_size(partial), size_before) << "the first run's file was truncated";
  ::kill(first, SIGTERM);
  EXPECT_EQ(fracopt::testing::wait_child(first), 143);
  fracopt::io::ResultsReader r(out);
  EXPECT_EQ(r.read_summary().status, fracopt::io::RunStatus::kInterrupted);
  EXPECT_GE(r.snapshot_count(), 1u);
  EXPECT_FALSE(r.read_series().time_s.empty());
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
