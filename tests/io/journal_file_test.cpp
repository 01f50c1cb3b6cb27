#include "fracopt/io/journal_file.hpp"

#include <filesystem>
#include <fstream>
#include <limits>
#include <unistd.h>
#include <vector>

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

// A damaged line names the file, its line and column (or the record's pointer), and what a
// journal line should be.
TEST(Journal, DamagedLinesNameLineColumnAndWhatWasExpected) {
  const std::string header = R"({"schema":"fracopt.journal/1"})";
  const std::string good = fi::to_json(record(0)).dump();
  const auto with = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return header + "\n" + t + "\n";
  };
  struct Case {
    const char* name;
    std::string text, where, fragment;
  };
  const std::vector<Case> cases = {
      {"overflow", with("12.5", "1e999"), ":2:", "number 1e999 overflows a double"},
      {"syntax", header + "\n{\"index\": 1,,}\n", ":2:13: ", "syntax error"},
      {"deep", header + "\n" + std::string(80, '[') + std::string(80, ']') + "\n",
       ":2:65: ", "nested deeper than 64"},
      {"utf8", header + "\n\"\xFF\"\n", ":2:2: ", "invalid UTF-8"},
      {"header",
       R"({"schema":"fracopt.summary/1"})"
       "\n",
       ":1: ", "expected a header object with \"schema\": \"fracopt.journal/1\""},
      {"record-type", with("\"index\":0", "\"index\":\"zero\""),
       ":2: ", "expected an evaluation record: (/index)"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const std::string p = temp_path(std::string(c.name) + ".journal");
    std::ofstream(p, std::ios::binary) << c.text;
    try {
      fi::read_journal(p);
      ADD_FAILURE() << "accepted";
    } catch (const fracopt::InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(p + c.where, 0), 0u) << m;
      EXPECT_NE(m.find(c.fragment), std::string::npos) << m;
    }
  }
  try {
    fi::read_journal(temp_path(""));
    ADD_FAILURE() << "read a directory";
  } catch (const fracopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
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
