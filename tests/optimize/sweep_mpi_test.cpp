// `mpirun -np 3 fracopt sweep|optimize` against the serial run (docs/mpi.md): the same
// evaluations with the same results; a rank killed mid-sweep, then --resume finishing the job
// without repeating an evaluation; SIGTERM to mpirun, then --resume continuing every rank's
// evaluation from its checkpoint; --eval-timeout giving up on evaluations. Registered only in
// the FRACOPT_MPI build (label "mpi").
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <sys/types.h>
#include <thread>
#include <tuple>
#include <unistd.h>
#include <vector>

#include <H5Cpp.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fracopt/io/evaluation_table.hpp"
#include "fracopt/io/journal_file.hpp"

#include "../common/evaluation_checkpoints.hpp"
#include "../common/run_command.hpp"

namespace {

namespace fs = std::filesystem;
using Records = std::vector<fracopt::io::EvaluationRecord>;

int run(const std::string& command, std::string* out = nullptr) {
  return fracopt::testing::run_command(command + " 2>&1", out);
}

// CI runs as root; OpenMPI refuses that unless told. Ranks are not bound to cores, so the
// oversubscribed ranks and their OpenMP threads share the machine's cores.
std::string mpirun(int np) {
  return "OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 " +
         std::string(FRACOPT_MPIEXEC) + " -np " + std::to_string(np) +
         " --oversubscribe --bind-to none ";
}

Records read_records(const fs::path& p) {
  H5::H5File f(p.string(), H5F_ACC_RDONLY);
  return fracopt::io::read_evaluation_table(f).records;
}

nlohmann::json without_wall_time(const std::string& summary) {
  nlohmann::json j = nlohmann::json::parse(summary);
  j.erase("wall_time_s");
  j.erase("timing");
  return j;
}

// The same evaluations, row for row, with the same results (wall times aside).
void expect_same(const Records& a, const Records& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].x, b[i].x) << i;
    EXPECT_EQ(a[i].fidelity, b[i].fidelity) << i;
    EXPECT_EQ(a[i].seed, b[i].seed) << i;
    EXPECT_EQ(a[i].phase, b[i].phase) << i;
    EXPECT_EQ(a[i].ok, b[i].ok) << i << ": " << a[i].diagnostic << " / " << b[i].diagnostic;
    EXPECT_EQ(a[i].pore_volume_ratio, b[i].pore_volume_ratio) << i;
    EXPECT_EQ(a[i].objective, b[i].objective) << i;
    EXPECT_EQ(without_wall_time(a[i].summary_json), without_wall_time(b[i].summary_json)) << i;
  }
}

std::size_t journal_lines(const fs::path& p) {
  std::ifstream in(p);
  std::size_t n = 0;
  for (std::string line; std::getline(in, line);) ++n;
  return n;
}

std::string environ_of(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/environ", std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// The process of `rank` among the children of `mpirun_pid`, or 0.
pid_t rank_pid(pid_t mpirun_pid, int rank) {
  const std::string want =
      std::string(1, '\0') + "OMPI_COMM_WORLD_RANK=" + std::to_string(rank) + std::string(1, '\0');
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream stat(e.path() / "stat");
    std::string pid, comm, state;
    pid_t ppid = 0;
    stat >> pid >> comm >> state >> ppid;
    if (ppid != mpirun_pid) continue;
    const pid_t p = static_cast<pid_t>(std::stol(name));
    std::string env(1, '\0');  // so that the first variable matches "\0NAME=" too
    env += environ_of(p);
    if (env.find(want) != std::string::npos) return p;
  }
  return 0;
}

class MpiRun : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::temp_directory_path() /
           ("fracopt-mpi-" +
            std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()));
    fs::remove_all(dir_);
    fs::create_directories(dir_);
  }
  void TearDown() override { fs::remove_all(dir_); }
  fs::path dir_;
  const std::string exe_ = FRACOPT_EXE;
  const std::string sweep_ = std::string(FRACOPT_SOURCE_DIR) + "/tests/optimize/tiny-sweep.json";
  const std::string optimize_ =
      std::string(FRACOPT_SOURCE_DIR) + "/tests/optimize/tiny-optimize.json";
};

TEST_F(MpiRun, SweepOnThreeRanksEqualsTheSerialRun) {
  const std::string args =
      " sweep " + sweep_ + " --vary velocity_m_s=0.03:0.06:3 --threads 1 --quiet";
  const fs::path serial = dir_ / "serial.h5", parallel = dir_ / "mpi.h5";
  std::string text;
  ASSERT_EQ(run(exe_ + args + " --out " + serial.string(), &text), 0) << text;
  ASSERT_EQ(run(mpirun(3) + exe_ + args + " --out " + parallel.string(), &text), 0) << text;
  const Records a = read_records(serial), b = read_records(parallel);
  EXPECT_EQ(a.size(), 6u);
  expect_same(a, b);
  EXPECT_EQ(fracopt::io::read_journal(parallel.string() + ".journal").records.size(), 6u);
}

TEST_F(MpiRun, OptimizeOnThreeRanksEqualsTheSerialRun) {
  const fs::path serial = dir_ / "serial.h5", parallel = dir_ / "mpi.h5";
  std::string text;
  const std::string args = " optimize " + optimize_ + " --threads 1 --quiet";
  ASSERT_EQ(run(exe_ + args + " --out " + serial.string(), &text), 0) << text;
  ASSERT_EQ(run(mpirun(3) + exe_ + args + " --out " + parallel.string(), &text), 0) << text;
  expect_same(read_records(serial), read_records(parallel));
}

TEST_F(MpiRun, KilledRankEndsTheJobAndResumeFinishesIt) {
  const fs::path out = dir_ / "killed.h5";
  const fs::path journal = out.string() + ".journal";
  const std::string args = " sweep " + sweep_ +
                           " --vary velocity_m_s=0.03:0.06:8 --threads 1 --quiet --out " +
                           out.string();
  // In the background, its pid printed (appends: GCC 12 warns falsely on "(" + std::string).
  std::string background = "(";
  background += mpirun(3) + exe_ + args + " >" + (dir_ / "log").string() + " 2>&1 & echo $!)";
  std::string pid_text;
  ASSERT_EQ(fracopt::testing::run_command(background, &pid_text), 0);
  const pid_t mpirun_pid = static_cast<pid_t>(std::stol(pid_text));
  // Header plus two finished evaluations, then rank 1 dies.
  const auto t0 = std::chrono::steady_clock::now();
  while (journal_lines(journal) < 3 &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60))
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  const pid_t worker = rank_pid(mpirun_pid, 1);
  ASSERT_GT(worker, 0);
  ASSERT_EQ(::kill(worker, SIGKILL), 0);
  while (fs::exists("/proc/" + std::to_string(mpirun_pid)) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(90))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(fs::exists("/proc/" + std::to_string(mpirun_pid))) << "mpirun did not end";
  EXPECT_FALSE(fs::exists(out)) << "the job finished before the rank was killed";
  const std::size_t before = fracopt::io::read_journal(journal.string()).records.size();
  ASSERT_GE(before, 2u);
  ASSERT_LT(before, 16u);

  std::string text;
  ASSERT_EQ(run(exe_ + args + " --resume", &text), 0) << text;
  std::ostringstream expect;  // (a stream: GCC 12 warns falsely on the chained string +)
  expect << 16 - before << " new, " << before << " from the journal";
  EXPECT_NE(text.find(expect.str()), std::string::npos) << text;
  const auto j = fracopt::io::read_journal(journal.string());
  EXPECT_EQ(j.records.size(), 16u);
  std::set<std::tuple<std::vector<double>, std::uint64_t>> keys;
  for (const auto& r : j.records) EXPECT_TRUE(keys.emplace(r.x, r.seed).second) << "repeated";
  EXPECT_EQ(read_records(out).size(), 16u);
}

// CPU seconds the process has used so far (user + system), from /proc; 0 once it is gone.
double cpu_seconds(pid_t pid) {
  std::ifstream in("/proc/" + std::to_string(pid) + "/stat");
  std::string field;
  double ticks = 0;
  for (int k = 1; k <= 15 && in >> field; ++k)
    if (k == 14 || k == 15) ticks += std::stod(field);  // utime, stime (comm has no spaces)
  return ticks / static_cast<double>(::sysconf(_SC_CLK_TCK));
}

// mpirun forwards SIGTERM to every rank. Each rank's evaluation ends at its next step with a last
// checkpoint (with the default policy, one every 10 wall minutes, there is no other), nothing is
// journalled, and a serial --resume continues both evaluations to the uninterrupted journal.
TEST_F(MpiRun, SignalToMpirunCheckpointsEveryRanksEvaluationAndResumeContinuesThem) {
  std::ifstream in(sweep_);
  auto d = nlohmann::json::parse(in);
  d["sweep"]["vary"] = {{"velocity_m_s", {0.05}}};
  d["sweep"]["seeds"] = {1, 2};
  d["injection"]["schedule"]["duration_s"] = 0.4;  // about 2.5 CPU s per evaluation here
  const fs::path design = dir_ / "one-point.json";
  std::ofstream(design) << d.dump();
  const std::string args = " sweep " + design.string() + " --threads 1 --quiet";
  const fs::path ref = dir_ / "ref.h5", out = dir_ / "cut.h5";
  std::string text;
  ASSERT_EQ(run(exe_ + args + " --out " + ref.string(), &text), 0) << text;

  std::string background = "(";
  background += mpirun(2) + exe_ + args + " --out " + out.string() + " >" +
                (dir_ / "log").string() + " 2>&1 & echo $!)";
  std::string pid_text;
  ASSERT_EQ(fracopt::testing::run_command(background, &pid_text), 0);
  const pid_t mpirun_pid = static_cast<pid_t>(std::stol(pid_text));
  // Both ranks are well into their evaluation.
  const auto t0 = std::chrono::steady_clock::now();
  pid_t worker = 0;
  while (std::chrono::steady_clock::now() - t0 < std::chrono::seconds(60)) {
    if (worker == 0) worker = rank_pid(mpirun_pid, 1);
    if (worker != 0 && cpu_seconds(worker) >= 0.8) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  ASSERT_GT(worker, 0);
  ASSERT_EQ(journal_lines(out.string() + ".journal"), 1u) << "an evaluation finished too soon";
  ASSERT_EQ(::kill(mpirun_pid, SIGTERM), 0);
  while (fs::exists("/proc/" + std::to_string(mpirun_pid)) &&
         std::chrono::steady_clock::now() - t0 < std::chrono::seconds(90))
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  ASSERT_FALSE(fs::exists("/proc/" + std::to_string(mpirun_pid))) << "mpirun did not end";
  std::ifstream log_in(dir_ / "log");
  const std::string log((std::istreambuf_iterator<char>(log_in)), {});
  EXPECT_NE(log.find("interrupted by signal 15"), std::string::npos) << log;
  EXPECT_EQ(journal_lines(out.string() + ".journal"), 1u) << "nothing but the header";
  EXPECT_EQ(fracopt::testing::evaluation_checkpoints(dir_).size(), 2u) << log;
  EXPECT_FALSE(fs::exists(out));

  ASSERT_EQ(run(exe_ + args + " --resume --out " + out.string(), &text), 0) << text;
  std::size_t continued = 0;
  for (auto at = text.find("continued from "); at != std::string::npos;
       at = text.find("continued from ", at + 1))
    ++continued;
  EXPECT_EQ(continued, 2u) << text;
  EXPECT_TRUE(fracopt::testing::evaluation_checkpoints(dir_).empty());
  expect_same(fracopt::io::read_journal(ref.string() + ".journal").records,
              fracopt::io::read_journal(out.string() + ".journal").records);
  expect_same(read_records(ref), read_records(out));
}

TEST_F(MpiRun, EvaluationsPastTheTimeoutAreRecordedFailedAndTheRunEnds) {
  const fs::path out = dir_ / "timeout.h5";
  std::string text;
  ASSERT_EQ(run(mpirun(2) + exe_ + " sweep " + sweep_ +
                    " --threads 1 --quiet --eval-timeout 0.02 --out " + out.string(),
                &text),
            0)
      << text;
  const Records r = read_records(out);
  ASSERT_EQ(r.size(), 4u);
  for (const auto& e : r) {
    EXPECT_FALSE(e.ok);
    EXPECT_NE(e.diagnostic.find("timed out"), std::string::npos) << e.diagnostic;
  }
}

}  // namespace
