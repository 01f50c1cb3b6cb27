// The summary's optional "objective" object (issue 16): written before "timing", round-trips,
// read strictly, and absent from older summaries without harm.
#include <limits>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/summary.hpp"

namespace fracopt::io {
namespace {

Summary minimal() {
  Summary s;
  s.design = "paper-base-case";
  s.fidelity = {{"preset", "standard"}};
  s.wall_time_s = 10.0;
  s.steps = {1000, 10};
  return s;
}

ObjectiveSummary sample_objective() {
  ObjectiveSummary o;
  o.pore_score = 0.625;
  o.pore_volume_m3 = 1.5e-7;
  o.reference_volume_m3 = 3e-7;
  o.end_time_s = 5.5;
  o.window_start_s = 4.5;
  o.window_end_s = 5.5;
  o.samples = 20;
  o.pore_volume_ratio_mean = 0.75;
  o.pore_volume_ratio_std = 0.0625;
  o.pore_score_mean = 0.5;
  o.pore_score_std = 0.03125;
  o.formulation = {{"outline", "envelope"}, {"settle_rule", "displacement"}};
  return o;
}

std::vector<std::string> errors_of(const nlohmann::ordered_json& j) {
  try {
    summary_from_json(j, "s.json");
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

TEST(SummaryObjective, WrittenBeforeTimingAndRoundTrips) {
  Summary s = minimal();
  s.objective = sample_objective();
  s.timing = TimingSummary{};
  const auto j = nlohmann::ordered_json::parse(to_json(s).dump());
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  ASSERT_GE(keys.size(), 3u);
  EXPECT_EQ(keys[keys.size() - 3], "diagnostics");
  EXPECT_EQ(keys[keys.size() - 2], "objective");
  EXPECT_EQ(j["objective"]["samples"].get<int>(), 20);
  EXPECT_EQ(j["objective"]["formulation"]["outline"], "envelope");
  const Summary b = summary_from_json(j, "s.json");
  ASSERT_TRUE(b.objective.has_value());
  EXPECT_EQ(*b.objective, *s.objective);
}

TEST(SummaryObjective, OlderSummariesWithoutItStillRead) {
  const auto j = nlohmann::ordered_json::parse(to_json(minimal()).dump());
  EXPECT_FALSE(j.contains("objective"));
  EXPECT_FALSE(summary_from_json(j, "s.json").objective.has_value());
}

TEST(SummaryObjective, ReaderChecksTheObjectiveObject) {
  Summary s = minimal();
  s.objective = sample_objective();
  auto j = nlohmann::ordered_json::parse(to_json(s).dump());
  // Copied key by key rather than erased (see summary.cpp on ordered_json::erase).
  auto missing = j;
  nlohmann::ordered_json o = nlohmann::ordered_json::object();
  for (const auto& [key, value] : j["objective"].items())
    if (key != "pore_score_mean") o[key] = value;
  o["extra"] = 1;
  missing["objective"] = o;
  const auto e = errors_of(missing);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "s.json: /objective/pore_score_mean: missing");
  EXPECT_EQ(e[1], "s.json: /objective/extra: unknown key");
  auto bad = j;
  bad["objective"]["formulation"] = "envelope";
  EXPECT_EQ(errors_of(bad).at(0),
            "s.json: /objective/formulation: expected an object with a string \"outline\"");
  bad = j;
  bad["objective"] = 3;
  EXPECT_FALSE(errors_of(bad).empty());
}

TEST(SummaryObjective, WriterRejectsNonFiniteValuesAndAFormulationWithoutOutline) {
  Summary s = minimal();
  s.objective = sample_objective();
  s.objective->pore_score_mean = std::numeric_limits<double>::quiet_NaN();
  EXPECT_THROW(to_json(s), std::invalid_argument);
  s.objective = sample_objective();
  s.objective->formulation = nlohmann::ordered_json::object();
  EXPECT_THROW(to_json(s), std::invalid_argument);
}

}  // namespace
}  // namespace fracopt::io
