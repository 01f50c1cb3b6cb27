// End-to-end check of `fracopt sweep` on the real (coupled) objective at CI size: 2 points x 2
// seeds, the results file, the report's CSVs against /evaluations, --resume after a partial
// journal repeating nothing, and bad input (exit 2, nothing written).
#include <chrono>
#include <cmath>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <thread>
#include <unistd.h>
#include <vector>

#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fracopt/io/evaluation_table.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/journal_file.hpp"

#include "../common/child_process.hpp"
#include "../common/evaluation_checkpoints.hpp"
#include "../common/run_command.hpp"

namespace {

namespace fs = std::filesystem;

int run(const std::string& command, std::string* out = nullptr) {
  return fracopt::testing::run_command(command + " 2>&1", out);
}

std::vector<std::vector<std::string>> read_csv(const fs::path& p) {
  std::ifstream in(p);
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(in, line);) {
    std::vector<std::string> cells;
    std::stringstream s(line);
    for (std::string c; std::getline(s, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

// The summary less its wall time: everything a rerun of the same evaluation must reproduce.
nlohmann::json without_wall_time(const std::string& summary) {
  nlohmann::json j = nlohmann::json::parse(summary);
  j.erase("wall_time_s");
  j.erase("timing");
  return j;
}

struct SweepFile {
  fracopt::io::EvaluationTable table;
  nlohmann::json sweep;
  std::string schema;
};

SweepFile read_file(const fs::path& p) {
  H5::H5File f(p.string(), H5F_ACC_RDONLY);
  SweepFile out;
  out.schema = fracopt::io::h5::read_string_attribute(f, "schema");
  out.table = fracopt::io::read_evaluation_table(f);
  out.sweep =
      nlohmann::json::parse(fracopt::io::h5::read_string_attribute(f.openGroup("/sweep"), "json"));
  return out;
}

class SweepCli : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt-sweep-cli-" + std::to_string(::getpid()) + "-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const std::string exe_ = FRACOPT_EXE;
  const std::string design_ = std::string(FRACOPT_SOURCE_DIR) + "/tests/optimize/tiny-sweep.json";
};

TEST_F(SweepCli, RunsWritesTheReportAndResumesWithoutRepeating) {
  const fs::path rep = dir_ / "rep";
  std::string text;
  ASSERT_EQ(
      run(exe_ + " sweep " + design_ + " --quiet --threads 1 --report " + rep.string(), &text), 0)
      << text;
  const fs::path results = rep / "sweep.h5";
  ASSERT_TRUE(fs::exists(results)) << text;
  const SweepFile f = read_file(results);
  EXPECT_EQ(f.schema, "fracopt.results/1");
  const auto& recs = f.table.records;
  ASSERT_EQ(recs.size(), 4u);
  const std::vector<double> v{0.03, 0.03, 0.06, 0.06};
  const std::vector<std::uint64_t> seeds{1, 2, 1, 2};
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(recs[i].index, i);
    EXPECT_EQ(recs[i].x, std::vector<double>{v[i]});
    EXPECT_EQ(recs[i].seed, seeds[i]);
    EXPECT_TRUE(recs[i].ok) << recs[i].diagnostic;
    EXPECT_GE(recs[i].pore_volume_ratio, 0.0);
  }
  // The seeds are replicas: different seeds inject differently (at this CI size no bank forms
  // within 0.1 s, so C is 0 and the particle counts are what tells the seeds apart).
  const auto particles = [&](std::size_t i) {
    return nlohmann::json::parse(recs[i].summary_json).at("particles");
  };
  EXPECT_NE(particles(0), particles(1));
  EXPECT_EQ(nlohmann::json::parse(recs[0].summary_json).at("pore_volume_ratio").get<double>(),
            recs[0].pore_volume_ratio);

  // sweep.csv holds /evaluations row for row; points.csv the mean and sample std of each pair.
  const auto rows = read_csv(rep / "sweep.csv");
  ASSERT_EQ(rows.size(), 5u);
  EXPECT_EQ(rows[0][1], "velocity_m_s");
  EXPECT_EQ(rows[0][5], "pore_volume_ratio");
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(std::stod(rows[i + 1][1]), recs[i].x[0]);
    EXPECT_EQ(std::stoull(rows[i + 1][3]), recs[i].seed);
    EXPECT_EQ(std::stod(rows[i + 1][5]), recs[i].pore_volume_ratio);
  }
  const auto points = read_csv(rep / "points.csv");
  ASSERT_EQ(points.size(), 3u);
  EXPECT_EQ(points[0][3], "mean_pore_volume_ratio");
  for (std::size_t p = 0; p < 2; ++p) {
    const double a = recs[2 * p].pore_volume_ratio, b = recs[2 * p + 1].pore_volume_ratio;
    EXPECT_EQ(std::stoi(points[p + 1][1]), 2);
    EXPECT_EQ(std::stoi(points[p + 1][2]), 2);
    EXPECT_NEAR(std::stod(points[p + 1][3]), 0.5 * (a + b), 1e-15);
    EXPECT_NEAR(std::stod(points[p + 1][4]), std::abs(a - b) / std::sqrt(2.0), 1e-15);
    EXPECT_DOUBLE_EQ(f.sweep["points"][p]["mean_pore_volume_ratio"].get<double>(), 0.5 * (a + b));
  }
  EXPECT_TRUE(fs::exists(rep / "velocity_m_s.svg")) << text;
  {
    // Beside C, the chart carries the placed fraction on its right axis.
    std::ifstream svg(rep / "velocity_m_s.svg");
    std::stringstream content;
    content << svg.rdbuf();
    EXPECT_NE(content.str().find("placed fraction"), std::string::npos);
  }
  EXPECT_TRUE(fs::exists(rep / "velocity_m_s.png")) << text;
  // The pore score beside C: its column, its point statistics, its chart; and the shape tests.
  EXPECT_EQ(rows[0][7], "pore_score");
  for (std::size_t i = 0; i < 4; ++i) EXPECT_EQ(std::stod(rows[i + 1][7]), recs[i].pore_score) << i;
  EXPECT_EQ(points[0][10], "mean_pore_score");
  EXPECT_NEAR(std::stod(points[1][10]), 0.5 * (recs[0].pore_score + recs[1].pore_score), 1e-15);
  EXPECT_TRUE(fs::exists(rep / "velocity_m_s-pore-score.svg")) << text;
  const auto shape = read_csv(rep / "shape.csv");
  ASSERT_EQ(shape.size(), 3u);
  EXPECT_EQ(shape[0][2], "verdict");
  EXPECT_EQ(shape[1][0], "pore_volume_ratio");
  EXPECT_EQ(shape[2][0], "pore_score");
  EXPECT_NE(text.find("shape: pore_volume_ratio along velocity_m_s: "), std::string::npos) << text;
  {
    // `fracopt report` on a sweep's results file rebuilds the same report from the file alone.
    const fs::path again = dir_ / "again";
    std::string out;
    ASSERT_EQ(run(exe_ + " report " + results.string() + " --out " + again.string(), &out), 0)
        << out;
    EXPECT_EQ(read_csv(again / "shape.csv"), shape);
    EXPECT_EQ(read_csv(again / "points.csv"), points);
    // A damaged /sweep JSON is bad input: exit 2, the file and the attribute named, nothing
    // written.
    const fs::path damaged = dir_ / "damaged.h5";
    fs::copy_file(results, damaged);
    {
      H5::H5File file(damaged.string(), H5F_ACC_RDWR);
      H5::Group g = file.openGroup("/sweep");
      g.removeAttr("json");
      fracopt::io::h5::write_string_attribute(g, "json", R"({"axes": [{"name": "velocity_m_s"}]})");
    }
    const fs::path none = dir_ / "none";
    ASSERT_EQ(run(exe_ + " report " + damaged.string() + " --out " + none.string(), &out), 2)
        << out;
    EXPECT_NE(out.find("damaged.h5: /sweep attribute \"json\": not a sweep's"), std::string::npos)
        << out;
    EXPECT_FALSE(fs::exists(none / "sweep.csv"));
  }

  // A killed sweep: the journal keeps its first two evaluations, the results file is gone.
  const std::string journal = results.string() + ".journal";
  {
    std::ifstream in(journal);
    std::string header, r0, r1;
    std::getline(in, header);
    std::getline(in, r0);
    std::getline(in, r1);
    in.close();
    std::ofstream out(journal, std::ios::trunc);
    out << header << '\n' << r0 << '\n' << r1 << '\n';
  }
  fs::remove(results);
  ASSERT_EQ(
      run(exe_ + " sweep " + design_ + " --quiet --threads 1 --resume --out " + results.string(),
          &text),
      0)
      << text;
  EXPECT_NE(text.find("2 new, 2 from the journal"), std::string::npos) << text;
  EXPECT_EQ(fracopt::io::read_journal(journal).records.size(), 4u);
  const SweepFile g = read_file(results);
  ASSERT_EQ(g.table.records.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) {
    EXPECT_EQ(g.table.records[i].pore_volume_ratio, recs[i].pore_volume_ratio) << i;
    EXPECT_EQ(without_wall_time(g.table.records[i].summary_json),
              without_wall_time(recs[i].summary_json))
        << i;
  }
}

// An evaluation past --eval-timeout is recorded failed and the sweep goes on; the last one is
// still running when the file is written, and the process ends without waiting for it.
// SIGTERM during the second evaluation: that evaluation ends at its next step and is not
// journalled (the journal holds only the finished first one), the run exits 143 without a
// results file, and --resume then evaluates the interrupted point again.
TEST_F(SweepCli, SignalStopsTheEvaluationInFlightAndJournalsNothingFalse) {
  std::ifstream in(design_);
  auto d = nlohmann::json::parse(in);
  // Long enough (about a second each here) that the second evaluation is still running when
  // the signal comes: at 0.15 s an evaluation took about 0.3 s, under the wait below, and on a
  // loaded machine the second one sometimes finished first.
  d["injection"]["schedule"]["duration_s"] = 0.3;
  const fs::path design = dir_ / "sweep.json", out = dir_ / "sweep.h5", log = dir_ / "log.txt";
  std::ofstream(design) << d.dump();
  const std::string journal = out.string() + ".journal";
  const auto journal_lines = [&] {
    std::ifstream j(journal);
    std::vector<std::string> lines;
    for (std::string l; std::getline(j, l);) lines.push_back(l);
    return lines;
  };
  const pid_t pid = fracopt::testing::spawn_child(
      {exe_, "sweep", design.string(), "--quiet", "--threads", "1", "--out", out.string()},
      log.string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(fracopt::testing::wait_until([&] { return journal_lines().size() >= 2; },
                                           std::chrono::seconds(120)));
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the second one is under way
  ::kill(pid, SIGTERM);
  EXPECT_EQ(fracopt::testing::wait_child(pid), 143);
  const auto lines = journal_lines();
  ASSERT_EQ(lines.size(), 2u) << "only the finished evaluation is journalled";
  const auto rec = nlohmann::json::parse(lines[1]);
  EXPECT_EQ(rec.at("status"), "ok");
  EXPECT_EQ(nlohmann::json::parse(rec.at("summary_json").get<std::string>()).at("status"), "ok");
  EXPECT_FALSE(fs::exists(out));
  std::ifstream lin(log);
  const std::string text((std::istreambuf_iterator<char>(lin)), std::istreambuf_iterator<char>());
  EXPECT_NE(text.find("not journalled"), std::string::npos) << text;

  std::string resumed;
  ASSERT_EQ(run(exe_ + " sweep " + design.string() + " --quiet --threads 1 --resume --out " +
                    out.string(),
                &resumed),
            0)
      << resumed;
  EXPECT_EQ(journal_lines().size(), 5u);  // the header and all four evaluations, once each
}

// The journal's lines less the wall times (the record's and its summary's): what a resumed
// run must reproduce of the uninterrupted one, in order.
std::vector<nlohmann::json> journal_without_wall_times(const fs::path& journal) {
  std::ifstream j(journal);
  std::vector<nlohmann::json> out;
  for (std::string l; std::getline(j, l);) {
    auto rec = nlohmann::json::parse(l);
    if (rec.contains("summary_json")) {
      rec.erase("wall_time_s");
      rec["summary_json"] = without_wall_time(rec.at("summary_json").get<std::string>());
    }
    out.push_back(std::move(rec));
  }
  return out;
}

using fracopt::testing::evaluation_checkpoints;

std::string read_text(const fs::path& p) {
  std::ifstream in(p);
  return {(std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()};
}

// A sweep of one point and two seeds: the first evaluation is stopped once it has written a
// checkpoint (by `signal`: SIGTERM writes a last one and exits 143; SIGKILL leaves the periodic
// one), then --resume continues it from that checkpoint; the journal and the sweep's results are
// those of a run nobody interrupted, and no checkpoint is left.
void interrupt_and_resume(const std::string& exe, const fs::path& dir, const std::string& base,
                          int signal) {
  std::ifstream in(base);
  auto d = nlohmann::json::parse(in);
  d["sweep"]["vary"]["velocity_m_s"] = {0.05};
  const fs::path design = dir / "one-point.json";
  std::ofstream(design) << d.dump();
  const std::string common = " sweep " + design.string() + " --quiet --threads 1";

  const fs::path ref = dir / "ref.h5";
  std::string text;
  ASSERT_EQ(run(exe + common + " --out " + ref.string(), &text), 0) << text;

  const fs::path out = dir / "cut.h5", log = dir / "log.txt";
  const pid_t pid =
      fracopt::testing::spawn_child({exe, "sweep", design.string(), "--quiet", "--threads", "1",
                                     "--checkpoint-every", "0.02", "--out", out.string()},
                                    log.string());
  ASSERT_GT(pid, 0);
  ASSERT_TRUE(fracopt::testing::wait_until([&] { return !evaluation_checkpoints(dir).empty(); },
                                           std::chrono::seconds(120)));
  ::kill(pid, signal);
  const int rc = fracopt::testing::wait_child(pid);
  if (signal == SIGTERM) {
    EXPECT_EQ(rc, 143) << read_text(log);
    EXPECT_NE(read_text(log).find("--resume continues it from"), std::string::npos)
        << read_text(log);
  }
  const std::string journal = out.string() + ".journal";
  ASSERT_EQ(journal_without_wall_times(journal).size(), 1u) << "nothing but the header";
  ASSERT_EQ(evaluation_checkpoints(dir).size(), 1u);
  EXPECT_FALSE(fs::exists(out));

  ASSERT_EQ(run(exe + common + " --checkpoint-every 0.02 --resume --out " + out.string(), &text), 0)
      << text;
  const auto at = text.find("continued from ");
  ASSERT_NE(at, std::string::npos) << text;
  EXPECT_NE(text.find(".eval-", at), std::string::npos) << text;
  const auto t_at = text.find(" at t = ", at);
  ASSERT_NE(t_at, std::string::npos) << text;
  EXPECT_GT(std::stod(text.substr(t_at + 8)), 0.0) << text;
  EXPECT_TRUE(evaluation_checkpoints(dir).empty()) << "journalled: the checkpoint is removed";

  EXPECT_EQ(journal_without_wall_times(journal),
            journal_without_wall_times(ref.string() + ".journal"));
  const SweepFile a = read_file(ref), b = read_file(out);
  ASSERT_EQ(a.table.records.size(), 2u);
  ASSERT_EQ(b.table.records.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_EQ(a.table.records[i].pore_volume_ratio, b.table.records[i].pore_volume_ratio);
    EXPECT_EQ(a.table.records[i].placed_fraction, b.table.records[i].placed_fraction);
    EXPECT_EQ(without_wall_time(a.table.records[i].summary_json),
              without_wall_time(b.table.records[i].summary_json));
  }
  auto sa = a.sweep, sb = b.sweep;
  for (auto* sw : {&sa, &sb})
    for (auto& pt : (*sw)["points"]) pt.erase("mean_wall_time_s");
  EXPECT_EQ(sa, sb);
}

// SIGTERM mid-evaluation: the evaluation in flight writes a last checkpoint and is not
// journalled; --resume continues it from there to the uninterrupted run's journal and results.
TEST_F(SweepCli, SignalledEvaluationContinuesFromItsCheckpointOnResume) {
  interrupt_and_resume(exe_, dir_, design_, SIGTERM);
}

// kill -9 after a periodic checkpoint: --resume continues from it, the same.
TEST_F(SweepCli, KilledEvaluationContinuesFromItsPeriodicCheckpoint) {
  interrupt_and_resume(exe_, dir_, design_, SIGKILL);
}

TEST_F(SweepCli, EvaluationsPastTheTimeoutAreRecordedFailed) {
  const fs::path out = dir_ / "t.h5";
  std::string text;
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_EQ(run(exe_ + " sweep " + design_ + " --quiet --threads 1 --eval-timeout 0.02 --out " +
                    out.string(),
                &text),
            0)
      << text;
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const SweepFile f = read_file(out);
  ASSERT_EQ(f.table.records.size(), 4u);
  for (const auto& r : f.table.records) {
    EXPECT_FALSE(r.ok);
    EXPECT_NE(r.diagnostic.find("timed out"), std::string::npos) << r.diagnostic;
    EXPECT_EQ(r.wall_time_s, 0.02);
  }
  EXPECT_EQ(f.sweep["points"][0]["n_ok"].get<int>(), 0);
  EXPECT_TRUE(f.sweep["points"][0]["mean_pore_volume_ratio"].is_null());
  EXPECT_LT(wall, 30.0);
}

// The shipped parametric studies form valid plans (--plan checks them without running).
TEST_F(SweepCli, PaperStudiesPlan) {
  for (const char* study : {"velocity", "viscosity", "pulse-gap"}) {
    const std::string design =
        std::string(FRACOPT_SOURCE_DIR) + "/designs/paper-" + study + "-study.json";
    std::string text;
    EXPECT_EQ(run(exe_ + " sweep " + design + " --plan", &text), 0) << study << "\n" << text;
    EXPECT_NE(text.find("seeds ="), std::string::npos) << text;
  }
  std::string text;
  ASSERT_EQ(
      run(exe_ + " sweep " + design_ + " --plan --vary concentration=0.05:0.1:3 --seeds 4", &text),
      0)
      << text;
  EXPECT_NE(text.find("3 points x 1 seeds = 3 evaluations at screening"), std::string::npos)
      << text;
  EXPECT_TRUE(fs::is_empty(dir_));
}

TEST_F(SweepCli, BadInputIsExitTwoWithNothingWritten) {
  const std::string out = (dir_ / "x.h5").string();
  const std::string no_block =
      std::string(FRACOPT_SOURCE_DIR) + "/tests/optimize/tiny-optimize.json";
  struct Case {
    std::string args, text;
  };
  const std::vector<Case> cases{
      {design_ + " --vary speed=0.1:0.2:2", "unknown design variable"},
      {design_ + " --vary viscosity_mPa_s=-5:20:2", "viscosity_mPa_s: must be"},
      {design_ + " --vary velocity_m_s=0.1:0.2", "NAME=LO:HI:N"},
      {design_ + " --seeds 1,x", "--seeds"},
      {design_ + " --fidelity fastest", "--fidelity fastest"},
      {no_block, "/sweep: required"},
      {design_ + " --resume", "no journal"},
      {design_ + " --eval-timeout -1", "--eval-timeout"},
  };
  for (const auto& c : cases) {
    std::string text;
    EXPECT_EQ(run(exe_ + " sweep " + c.args + " --out " + out, &text), 2) << c.args << "\n" << text;
    EXPECT_NE(text.find(c.text), std::string::npos) << c.args << "\n" << text;
    EXPECT_FALSE(fs::exists(out));
    EXPECT_FALSE(fs::exists(out + ".journal"));
  }
}

}  // namespace
