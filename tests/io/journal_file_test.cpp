#include "fracopt/io/journal_file.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"

namespace fi = fracopt::io;

namespace {

std::string temp_path(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fracopt_journal_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return (dir / name).string();
}

fi::EvaluationRecord record(std::uint64_t i) {
  fi::EvaluationRecord r;
  r.index = i;
  r.phase = "screen";
  r.x = {0.1 + 1e-17 * i, 1.0 / 3.0, 2e-300, 0.7};
  r.fidelity = "screening";
  r.seed = 18446744073709551615ull - i;
  r.ok = i % 2 == 0;
  r.pore_volume_ratio = r.ok ? 0.31 : std::numeric_limits<double>::quiet_NaN();
  r.placed_fraction = 0.9;
  r.objective = r.ok ? 0.31 : -0.05;
  r.wall_time_s = 12.5;
  r.diagnostic = r.ok ? "" : "quote \" and newline \n inside";
  r.summary_json = R"({"schema":"fracopt.summary/1"})";
  return r;
}

}  // namespace

TEST(Journal, RoundTripKeepsEveryBit) {
  const std::string p = temp_path("a.journal");
  {
    auto w = fi::JournalWriter::create(p, {{"variables", {"velocity_m_s"}}});
    for (int i = 0; i < 3; ++i) w.append(record(i));
  }
  const auto j = fi::read_journal(p);
  EXPECT_EQ(j.header["schema"], fi::kJournalSchema);
  EXPECT_FALSE(j.torn_tail);
  ASSERT_EQ(j.records.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const auto r = record(i);
    EXPECT_EQ(j.records[i].x, r.x);  // bit-exact: resume keys on x
    EXPECT_EQ(j.records[i].seed, r.seed);
    EXPECT_EQ(j.records[i].ok, r.ok);
    EXPECT_EQ(j.records[i].diagnostic, r.diagnostic);
    EXPECT_EQ(j.records[i].summary_json, r.summary_json);
    EXPECT_EQ(j.records[i].objective, r.objective);
    if (r.ok) {
      EXPECT_EQ(j.records[i].pore_volume_ratio, 0.31);
    } else {
      EXPECT_TRUE(std::isnan(j.records[i].pore_volume_ratio));
    }
  }
}

TEST(Journal, TornLastLineIsIgnoredAndCutBeforeAppending) {
  const std::string p = temp_path("torn.journal");
  {
    auto w = fi::JournalWriter::create(p, {});
    w.append(record(0));
    w.append(record(1));
  }
  {
    std::ofstream out(p, std::ios::app | std::ios::binary);
    out << R"({"index":2,"phase":"scr)";  // killed mid-write
  }
  auto j = fi::read_journal(p);
  EXPECT_TRUE(j.torn_tail);
  EXPECT_EQ(j.records.size(), 2u);
  {
    auto w = fi::JournalWriter::append_to(p);
    w.append(record(2));
  }
  j = fi::read_journal(p);
  EXPECT_FALSE(j.torn_tail);
  ASSERT_EQ(j.records.size(), 3u);
  EXPECT_EQ(j.records[2].index, 2u);
}

TEST(Journal, BadFilesAreInputErrors) {
  EXPECT_THROW(fi::read_journal(temp_path("missing.journal")), fracopt::InputError);
  const std::string p = temp_path("bad.journal");
  { std::ofstream(p) << R"({"schema":"fracopt.journal/9"})" << '\n'; }
  try {
    fi::read_journal(p);
    FAIL();
  } catch (const fracopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("fracopt.journal/1"), std::string::npos);
  }
  { std::ofstream(p) << R"({"schema":"fracopt.journal/1"})" << '\n' << "not json\n"; }
  EXPECT_THROW(fi::read_journal(p), fracopt::InputError);
  { std::ofstream(p) << R"({"schema":"fracopt.journal/1"})" << '\n' << R"({"index":1})" << '\n'; }
  EXPECT_THROW(fi::read_journal(p), fracopt::InputError);
}
