#include "fracopt/io/summary.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <unistd.h>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/atomic_file.hpp"

namespace fracopt::io {
namespace {

Summary sample() {
  Summary s;
  s.design = "paper-base-case";
  s.status = RunStatus::kOk;
  s.pore_volume_ratio = 0.31;
  s.bank.left_m = 0.003;
  s.bank.right_m = 0.27;
  s.bank.equilibrium_height_m = 0.021;
  s.bank.volume_m3 = 1.1e-5;
  s.bank.particle_volume_m3 = 4.5e-6;
  s.bank.columns_x_m = {0.0015, 0.0045};
  s.bank.height_m = {0.02, 0.0};
  s.particles = {385000, 210000, 90000, 85000, 4100};
  s.stages = {{"softening", 0.0}, {"height_growth", 1.2}};
  s.fidelity = {{"preset", "standard"}, {"dem_dt_s", 3e-6}, {"sleeping", true}};
  s.wall_time_s = 812.5;
  s.steps = {1666667, 16667};
  s.diagnostics = {"void fraction clamped in 12 cells"};
  return s;
}

TEST(Summary, JsonHasEveryFieldOfTheContractInOrder) {
  const auto j = to_json(sample());
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  EXPECT_EQ(keys, (std::vector<std::string>{"schema", "design", "status", "pore_volume_ratio",
                                            "bank", "particles", "stages", "fidelity",
                                            "wall_time_s", "steps", "diagnostics"}));
  EXPECT_EQ(j["schema"], "fracopt.summary/1");
  EXPECT_EQ(j["status"], "ok");
  std::vector<std::string> bank;
  for (const auto& [k, v] : j["bank"].items()) bank.push_back(k);
  EXPECT_EQ(bank,
            (std::vector<std::string>{"left_m", "right_m", "equilibrium_height_m", "volume_m3",
                                      "particle_volume_m3", "columns_x_m", "height_m"}));
  EXPECT_EQ(j["particles"]["in_flight"], 85000);
  EXPECT_EQ(j["stages"][1]["name"], "height_growth");
  EXPECT_DOUBLE_EQ(j["stages"][1]["start_s"].get<double>(), 1.2);
  EXPECT_EQ(j["fidelity"].begin().key(), "preset");
  EXPECT_EQ(j["steps"]["dem"], 1666667);
}

TEST(Summary, RoundTripsThroughJson) {
  const Summary a = sample();
  const Summary b = summary_from_json(nlohmann::ordered_json::parse(to_json(a).dump()), "s.json");
  EXPECT_EQ(b.design, a.design);
  EXPECT_EQ(b.status, a.status);
  EXPECT_EQ(b.pore_volume_ratio, a.pore_volume_ratio);
  EXPECT_EQ(b.bank.left_m, a.bank.left_m);
  EXPECT_EQ(b.bank.height_m, a.bank.height_m);
  EXPECT_EQ(b.particles.clusters, a.particles.clusters);
  EXPECT_EQ(b.stages, a.stages);
  EXPECT_EQ(b.fidelity, a.fidelity);
  EXPECT_EQ(b.steps.cfd, a.steps.cfd);
  EXPECT_EQ(b.diagnostics, a.diagnostics);
}

TEST(Summary, NoBankWritesNullEdges) {
  Summary s = sample();
  s.status = RunStatus::kFailed;
  s.bank.left_m.reset();
  s.bank.right_m.reset();
  s.bank.equilibrium_height_m.reset();
  const auto j = to_json(s);
  EXPECT_TRUE(j["bank"]["left_m"].is_null());
  EXPECT_EQ(j["status"], "failed");
  const Summary b = summary_from_json(nlohmann::ordered_json::parse(j.dump()), "s.json");
  EXPECT_FALSE(b.bank.left_m.has_value());
  EXPECT_EQ(b.status, RunStatus::kFailed);
}

TEST(Summary, RejectsWhatCannotBeWritten) {
  Summary s = sample();
  s.pore_volume_ratio = std::nan("");
  EXPECT_THROW(to_json(s), std::invalid_argument);
  s = sample();
  s.stages.push_back({"paving", 2.0});
  EXPECT_THROW(to_json(s), std::invalid_argument);
  s = sample();
  s.fidelity = nlohmann::ordered_json::object();
  EXPECT_THROW(to_json(s), std::invalid_argument);
}

std::vector<std::string> errors_of(const nlohmann::ordered_json& j) {
  try {
    summary_from_json(j, "s.json");
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

TEST(Summary, ReadingListsEveryProblemWithItsPointer) {
  auto j = nlohmann::ordered_json::parse(to_json(sample()).dump());
  j["pore_volume_ratio"] = "high";
  j["particles"]["settled"] = -4;
  j["stages"][0]["name"] = "paving";
  j["extra"] = 1;
  const auto e = errors_of(j);
  ASSERT_EQ(e.size(), 1u);  // unknown keys stop the read before the values are looked at
  EXPECT_EQ(e[0], "s.json: /extra: unknown key");
  j.erase("extra");
  const auto e2 = errors_of(j);
  ASSERT_EQ(e2.size(), 3u);
  EXPECT_EQ(e2[0], "s.json: /pore_volume_ratio: expected a number, found string");
  EXPECT_EQ(e2[1].rfind("s.json: /particles/settled: expected a non-negative integer", 0), 0u);
  EXPECT_EQ(e2[2].rfind("s.json: /stages/0/name: must be softening", 0), 0u);
}

TEST(Summary, OtherSchemaNamesBothVersions) {
  auto j = nlohmann::ordered_json::parse(to_json(sample()).dump());
  j["schema"] = "fracopt.summary/2";
  const auto e = errors_of(j);
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("fracopt.summary/1"), std::string::npos);
  EXPECT_NE(e[0].find("fracopt.summary/2"), std::string::npos);
  // Without a key, copied key by key: ordered_json::erase breaks parent pointers (nlohmann 3.11
  // with JSON_DIAGNOSTICS), which the debug build's assertions catch.
  const auto without = [](const nlohmann::ordered_json& from, const std::string& name) {
    auto out = nlohmann::ordered_json::object();
    for (const auto& [key, value] : from.items())
      if (key != name) out[key] = value;
    return out;
  };
  EXPECT_EQ(errors_of(without(j, "schema")).size(), 1u);
  j = nlohmann::ordered_json::parse(to_json(sample()).dump());
  EXPECT_EQ(errors_of(without(j, "bank")), (std::vector<std::string>{"s.json: /bank: missing"}));
  // "timing" first: the reader must not trip over it either.
  auto timed = to_json(sample());
  timed["timing"] = nlohmann::ordered_json::object();
  auto first = nlohmann::ordered_json::object();
  first["timing"] = timed["timing"];
  for (const auto& [key, value] : timed.items())
    if (key != "timing") first[key] = value;
  EXPECT_FALSE(errors_of(first).empty());  // an empty timing object lacks its keys
}

TEST(Summary, FileIsWrittenThroughATemporaryName) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("fracopt_summary_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const auto path = dir / "s.json";
  write_summary_file(path, sample());
  EXPECT_TRUE(std::filesystem::exists(path));
  EXPECT_FALSE(std::filesystem::exists(partial_path(path)));
  EXPECT_EQ(read_summary_file(path).design, "paper-base-case");
  std::ofstream(dir / "bad.json") << "{ not json";
  EXPECT_THROW(read_summary_file(dir / "bad.json"), InputError);
  EXPECT_THROW(read_summary_file(dir / "missing.json"), InputError);
  std::filesystem::remove_all(dir);
}

// Each class of damaged summary file names the file, a line:column or pointer, and what was
// expected: never the JSON library's bare exception.
TEST(Summary, DamagedFilesNameThePlaceAndWhatWasExpected) {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("fracopt_summary_bad_" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  const std::string good = to_json(sample()).dump(2) + "\n";
  const auto replaced = [&](const std::string& from, const std::string& to) {
    std::string t = good;
    t.replace(t.find(from), from.size(), to);
    return t;
  };
  struct Case {
    const char* name;
    std::string text, where, fragment;
  };
  const std::vector<Case> cases = {
      {"overflow", replaced("812.5", "8e400"), ":43:18: ", "number 8e400 overflows a double"},
      {"truncated", good.substr(0, good.find("\"bank\": {") + 9), ":", "unexpected end of input"},
      {"nan", replaced("812.5", "NaN"), ":43:18: ", "syntax error"},
      {"deep", replaced("812.5", std::string(100, '[') + std::string(100, ']')),
       ":43:81: ", "nested deeper than 64"},
      {"utf8", replaced("paper-base-case", "paper\xC3("), ":3:", "invalid UTF-8"},
      {"empty", "", ": ", "the file is empty"},
      {"wrong-type", replaced("812.5", "\"812.5\""),
       ": /wall_time_s: ", "expected a number, found string"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto path = dir / (std::string(c.name) + ".json");
    std::ofstream(path, std::ios::binary) << c.text;
    try {
      read_summary_file(path);
      ADD_FAILURE() << "accepted";
    } catch (const InputError& e) {
      const std::string m = e.what();
      EXPECT_EQ(m.rfind(path.string() + c.where, 0), 0u) << m;
      EXPECT_NE(m.find(c.fragment), std::string::npos) << m;
    }
  }
  try {
    read_summary_file(dir);
    ADD_FAILURE() << "read a directory";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("is a directory"), std::string::npos) << e.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace fracopt::io
