// Checkpoint and restart of `fracopt simulate` (docs/robustness.md "Checkpoints"): a run killed
// (SIGKILL) or stopped (SIGTERM) and continued with --resume ends with the summary, series and
// snapshots of the run nobody interrupted, bit for bit (wall times aside); damaged checkpoints
// and checkpoints of another run are exit 2 with the file and what was expected.
//
// The identity test is what catches a member of the state that the checkpoint forgot
// (design/state_archive.hpp): the scene has a fluid, adhesion with softening, epsd2 rolling
// history, injection and re-sorts, so a missing piece changes the resumed run.
#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/checkpoint_file.hpp"
#include "fracopt/io/results_reader.hpp"

#include "../common/child_process.hpp"

namespace {

namespace fs = std::filesystem;
using fracopt::testing::spawn_child;
using fracopt::testing::wait_child;
using fracopt::testing::wait_until;

std::string read_text(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

// Model time of the checkpoint file, or -1 while there is none (the rename makes it whole).
double checkpoint_time(const fs::path& cp) {
  std::error_code ec;
  if (!fs::exists(cp, ec)) return -1.0;
  try {
    return fracopt::io::CheckpointReader(cp).time_s();
  } catch (const fracopt::InputError&) {
    return -1.0;
  }
}

class Checkpoint : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ =
        fs::temp_directory_path() /
        ("fracopt-checkpoint-" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()) +
         "-" + ::testing::UnitTest::GetInstance()->current_test_info()->name());
    fs::remove_all(dir_);
    fs::create_directories(dir_);
    std::ifstream in(std::string(FRACOPT_SOURCE_DIR) + "/tests/sim/data/tiny-coupled.json");
    auto d = nlohmann::json::parse(in);
    d["name"] = "checkpoint-scene";
    d["injection"]["schedule"]["duration_s"] = 0.12;
    d["contact"]["rolling_model"] = "epsd2";
    d["output"]["snapshot_interval_s"] = 0.02;
    design_ = dir_ / "scene.json";
    std::ofstream(design_) << d.dump(2);
    d["fluid"]["viscosity_mPa_s"] = 21;
    other_design_ = dir_ / "other.json";
    std::ofstream(other_design_) << d.dump(2);
  }
  void TearDown() override { fs::remove_all(dir_); }

  std::vector<std::string> args(const fs::path& design, const fs::path& out,
                                std::vector<std::string> more = {}) const {
    std::vector<std::string> a = {exe_,    "simulate",   design.string(), "--quiet",
                                  "--out", out.string(), "--summary",     out.string() + ".json"};
    a.insert(a.end(), more.begin(), more.end());
    return a;
  }
  // Runs to the end; returns the exit code, the output in *log.
  int run(const std::vector<std::string>& a, std::string* log = nullptr) const {
    const fs::path l = dir_ / "log.txt";
    const pid_t pid = spawn_child(a, l.string());
    if (pid <= 0) return -1;
    const int rc = wait_child(pid);
    if (log) *log = read_text(l);
    return rc;
  }
  // The uninterrupted run (no checkpoint is due in it: the default is 10 wall minutes).
  const fs::path& reference() {
    if (reference_.empty()) {
      reference_ = dir_ / "ref.h5";
      std::string log;
      EXPECT_EQ(run(args(design_, reference_), &log), 0) << log;
      EXPECT_FALSE(fs::exists(dir_ / "ref.h5.checkpoint"));
    }
    return reference_;
  }
  // Starts a run, waits until `ready`, sends `sig`; returns the exit code.
  int interrupt(const std::vector<std::string>& a, const std::function<bool()>& ready, int sig,
                std::chrono::milliseconds extra = std::chrono::milliseconds(0)) const {
    const pid_t pid = spawn_child(a, (dir_ / "log.txt").string());
    if (pid <= 0) return -1;
    EXPECT_TRUE(wait_until(ready, std::chrono::seconds(120)));
    std::this_thread::sleep_for(extra);
    ::kill(pid, sig);
    return wait_child(pid);
  }

  // Summary (wall times aside, and the thread count the run had when `other_threads`), series
  // and every snapshot of `out` equal those of the reference.
  void expect_identical_to_reference(const fs::path& out, bool other_threads = false) {
    const fs::path& ref = reference();
    auto a = nlohmann::json::parse(read_text(ref.string() + ".json"));
    auto b = nlohmann::json::parse(read_text(out.string() + ".json"));
    if (other_threads) {
      EXPECT_NE(a.at("fidelity").at("threads"), b.at("fidelity").at("threads"));
    }
    for (auto* j : {&a, &b}) {
      j->erase("wall_time_s");
      j->erase("timing");
      if (other_threads) j->at("fidelity").erase("threads");
    }
    EXPECT_EQ(a.dump(1), b.dump(1));
    fracopt::io::ResultsReader ra(ref), rb(out);
    const auto sa = ra.read_series(), sb = rb.read_series();
    EXPECT_EQ(sa.time_s, sb.time_s);
    EXPECT_EQ(sa.injected, sb.injected);
    EXPECT_EQ(sa.settled, sb.settled);
    EXPECT_EQ(sa.exited, sb.exited);
    EXPECT_EQ(sa.bank_height_m, sb.bank_height_m);
    EXPECT_EQ(sa.pore_volume_ratio, sb.pore_volume_ratio);
    ASSERT_EQ(ra.snapshot_count(), rb.snapshot_count());
    for (std::size_t k = 0; k < ra.snapshot_count(); ++k) {
      SCOPED_TRACE(k);
      const auto pa = ra.read_snapshot(k), pb = rb.read_snapshot(k);
      EXPECT_EQ(pa.time_s, pb.time_s);
      EXPECT_EQ(pa.position, pb.position);
      EXPECT_EQ(pa.velocity, pb.velocity);
      EXPECT_EQ(pa.age_s, pb.age_s);
      EXPECT_EQ(pa.cluster, pb.cluster);
      EXPECT_EQ(pa.fluid_velocity, pb.fluid_velocity);
      EXPECT_EQ(pa.pressure, pb.pressure);
    }
    EXPECT_EQ(read_text(fs::path(ref).replace_extension(".xmf")).size(),
              read_text(fs::path(out).replace_extension(".xmf")).size());
  }

  // A checkpoint of the scene written by SIGTERM part way; returns its path.
  fs::path signal_checkpoint(const fs::path& out) const {
    const int rc = interrupt(
        args(design_, out), [&] { return fs::exists(out.string() + ".partial"); }, SIGTERM,
        std::chrono::milliseconds(400));
    EXPECT_EQ(rc, 128 + SIGTERM) << read_text(dir_ / "log.txt");
    const fs::path cp = out.string() + ".checkpoint";
    EXPECT_TRUE(fs::exists(cp));
    return cp;
  }

  fs::path dir_, design_, other_design_, reference_;
  const std::string exe_ = FRACOPT_EXE;
};

// kill -9 part way through (after a few checkpoints by model time), then --resume.
TEST_F(Checkpoint, KilledRunResumedIsIdenticalToTheUninterruptedOne) {
  const fs::path out = dir_ / "run.h5", cp = dir_ / "run.h5.checkpoint";
  const auto a = args(design_, out, {"--checkpoint-every", "0.01"});
  // Killed once the checkpoint of t = 0.06 s or later exists: about half way through 0.12 s,
  // with results rows and snapshots written after it that the resume must drop.
  const int rc = interrupt(
      a, [&] { return checkpoint_time(cp) >= 0.06; }, SIGKILL, std::chrono::milliseconds(100));
  ASSERT_EQ(rc, 128 + SIGKILL);
  ASSERT_TRUE(fs::exists(cp));
  ASSERT_TRUE(fs::exists(out.string() + ".partial"));
  ASSERT_FALSE(fs::exists(out));
  const double t = checkpoint_time(cp);
  EXPECT_GE(t, 0.06);
  EXPECT_LT(t, 0.115);  // the kill came before the end
  std::string log;
  ASSERT_EQ(run(args(design_, out, {"--checkpoint-every", "0.01", "--resume"}), &log), 0) << log;
  EXPECT_NE(log.find("continued from " + cp.string() + " at t = "), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(cp));  // a finished run removes its checkpoint
  expect_identical_to_reference(out);
}

// SIGTERM writes a last checkpoint (no --checkpoint-every: the default takes none in a run this
// short) and ends with status "interrupted"; --resume completes it identically.
TEST_F(Checkpoint, TerminatedRunWritesALastCheckpointAndResumesIdentically) {
  const fs::path out = dir_ / "run.h5";
  const fs::path cp = signal_checkpoint(out);
  const std::string log = read_text(dir_ / "log.txt");
  EXPECT_NE(log.find("--resume continues it from " + cp.string()), std::string::npos) << log;
  const auto s = nlohmann::json::parse(read_text(out.string() + ".json"));
  EXPECT_EQ(s.at("status"), "interrupted");
  ASSERT_TRUE(fs::exists(out));  // the interrupted run's results file, complete to its step
  const double t = checkpoint_time(cp);
  EXPECT_GT(t, 0.0);
  EXPECT_LT(t, 0.12);
  std::string resumed;
  ASSERT_EQ(run(args(design_, out, {"--resume"}), &resumed), 0) << resumed;
  EXPECT_FALSE(fs::exists(cp));
  expect_identical_to_reference(out);
  // --resume with no checkpoint starts from t = 0 and says so.
  const fs::path fresh = dir_ / "fresh.h5";
  ASSERT_EQ(run(args(design_, fresh, {"--resume"}), &resumed), 0) << resumed;
  EXPECT_NE(resumed.find("no checkpoint " + fresh.string() + ".checkpoint; starting from t = 0"),
            std::string::npos)
      << resumed;
}

// Without epsd2 rolling the engine keeps no rolling history (its columns are empty): such a
// checkpoint resumes too, identically (it was refused as "contact history lengths", exit 2,
// which stopped every optimize/sweep evaluation of the tiny CI scene from resuming).
TEST_F(Checkpoint, SceneWithoutRollingHistoryResumesIdentically) {
  auto d = nlohmann::json::parse(read_text(design_));
  d["contact"].erase("rolling_model");
  design_ = dir_ / "no-rolling.json";
  std::ofstream(design_) << d.dump(2);
  const fs::path out = dir_ / "run.h5";
  const fs::path cp = signal_checkpoint(out);
  EXPECT_GT(checkpoint_time(cp), 0.0);
  std::string resumed;
  ASSERT_EQ(run(args(design_, out, {"--resume"}), &resumed), 0) << resumed;
  EXPECT_NE(resumed.find("continued from " + cp.string()), std::string::npos) << resumed;
  EXPECT_FALSE(fs::exists(cp));
  expect_identical_to_reference(out);
}

// A damaged checkpoint is exit 2 naming the file and what was expected; nothing is run.
TEST_F(Checkpoint, DamagedCheckpointIsExitTwoWithTheFileAndWhatWasExpected) {
  const fs::path out = dir_ / "run.h5";
  const fs::path cp = signal_checkpoint(out);
  const std::string good = read_text(cp);
  ASSERT_GT(good.size(), 1000u);
  struct Case {
    const char* what;
    std::string bytes;
    const char* message;
  };
  std::string flipped = good;
  flipped[good.size() / 2] = static_cast<char>(flipped[good.size() / 2] ^ 0x20);
  std::string version = good;
  version[16] = 7;
  const std::vector<Case> cases = {
      {"truncated", good.substr(0, good.size() / 3), "expected a complete checkpoint (truncated?)"},
      {"one bit flipped", flipped, "checksum mismatch; expected an undamaged checkpoint"},
      {"another version", version, "checkpoint format version 7; this fracopt reads version 1"},
      {"not a checkpoint", "{\"schema\": \"fracopt.design/1\", \"name\": \"not-a-checkpoint\"}\n",
       "not a fracopt checkpoint"},
      {"empty", "", "shorter than a checkpoint's header"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.what);
    std::ofstream(cp, std::ios::binary | std::ios::trunc) << c.bytes;
    std::string log;
    EXPECT_EQ(run(args(design_, out, {"--resume"}), &log), 2) << log;
    EXPECT_NE(log.find(cp.string() + ": "), std::string::npos) << log;
    EXPECT_NE(log.find(c.message), std::string::npos) << log;
  }
}

// A checkpoint of a one-thread run continues on two threads to the uninterrupted one-thread
// run's bits: the force blocks, and so every sum, do not depend on the thread count.
TEST_F(Checkpoint, CheckpointResumesIdenticallyUnderAnotherThreadCount) {
  const fs::path out = dir_ / "run.h5";
  const fs::path cp = signal_checkpoint(out);
  std::string log;
  ASSERT_EQ(run(args(design_, out, {"--resume", "--threads", "2"}), &log), 0) << log;
  EXPECT_NE(log.find("continued from " + cp.string() + " at t = "), std::string::npos) << log;
  expect_identical_to_reference(out, true);
}

// A checkpoint of another design or seed is refused (exit 2), and left alone.
TEST_F(Checkpoint, CheckpointOfAnotherRunIsRefused) {
  const fs::path out = dir_ / "run.h5";
  const fs::path cp = signal_checkpoint(out);
  const std::string before = read_text(cp);
  std::string log;
  EXPECT_EQ(run(args(other_design_, out, {"--resume"}), &log), 2) << log;
  EXPECT_NE(log.find(cp.string() + ": a checkpoint of design 'checkpoint-scene' (text hash "),
            std::string::npos)
      << log;
  EXPECT_NE(log.find("expected a checkpoint of this run"), std::string::npos) << log;
  EXPECT_EQ(run(args(design_, out, {"--resume", "--seed", "99"}), &log), 2) << log;
  EXPECT_NE(log.find("a checkpoint of seed 1; this run has seed 99"), std::string::npos) << log;
  EXPECT_EQ(read_text(cp), before);
}

}  // namespace
