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

TimingSummary sample_timing() {
  return {0.5, 6.25, 0.125, 1.5, 0.75, 0.375, 0.0625};
}

nlohmann::ordered_json round_trip_json(const Summary& s) {
  return nlohmann::ordered_json::parse(to_json(s).dump());
}

std::vector<std::string> errors_of(const nlohmann::ordered_json& j) {
  try {
    summary_from_json(j, "s.json");
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

TEST(SummaryTiming, WithoutTimingNoKeyIsWrittenAndNoneIsRead) {
  const auto j = round_trip_json(minimal());
  EXPECT_FALSE(j.contains("timing"));
  std::string last;
  for (const auto& [k, v] : j.items()) last = k;
  EXPECT_EQ(last, "diagnostics") << "the contract's keys are unchanged";
  EXPECT_FALSE(summary_from_json(j, "s.json").timing.has_value());
}

TEST(SummaryTiming, TimingIsTheLastKeyInPhaseOrderAndRoundTrips) {
  Summary s = minimal();
  s.timing = sample_timing();
  const auto j = round_trip_json(s);
  std::vector<std::string> keys;
  for (const auto& [k, v] : j.items()) keys.push_back(k);
  ASSERT_GE(keys.size(), 2u);
  EXPECT_EQ(keys[keys.size() - 2], "diagnostics");
  EXPECT_EQ(keys.back(), "timing");
  std::vector<std::string> phases;
  for (const auto& [k, v] : j["timing"].items()) phases.push_back(k);
  EXPECT_EQ(phases, (std::vector<std::string>{"dem_neighbour_s", "dem_forces_s", "dem_other_s",
                                              "fluid_s", "coupling_s", "observers_s", "other_s"}));
  EXPECT_EQ(j["timing"]["dem_forces_s"].get<double>(), 6.25);
  const Summary b = summary_from_json(j, "s.json");
  ASSERT_TRUE(b.timing.has_value());
  EXPECT_EQ(*b.timing, sample_timing());
  EXPECT_EQ(b.wall_time_s, s.wall_time_s);
}

TEST(SummaryTiming, ReaderChecksTheTimingObject) {
  Summary s = minimal();
  s.timing = sample_timing();
  auto j = round_trip_json(s);
  j["timing"]["fluid_s"] = -1.0;
  j["timing"]["dem_other_s"] = "slow";
  auto e = errors_of(j);
  ASSERT_EQ(e.size(), 2u);
  EXPECT_EQ(e[0], "s.json: /timing/dem_other_s: expected a number, found string");
  EXPECT_EQ(e[1], "s.json: /timing/fluid_s: must be non-negative");
  j = round_trip_json(s);
  j["timing"].erase("other_s");
  j["timing"]["io_s"] = 1.0;
  e = errors_of(j);
  EXPECT_EQ(e, (std::vector<std::string>{"s.json: /timing/other_s: missing",
                                         "s.json: /timing/io_s: unknown key"}));
  j["timing"] = 3.0;
  e = errors_of(j);
  EXPECT_EQ(e, (std::vector<std::string>{"s.json: /timing: expected an object, found number"}));
}

TEST(SummaryTiming, WriterRejectsNegativeOrNonFinitePhases) {
  Summary s = minimal();
  s.timing = sample_timing();
  s.timing->coupling_s = -0.5;
  EXPECT_THROW(to_json(s), std::invalid_argument);
  s.timing->coupling_s = std::numeric_limits<double>::infinity();
  EXPECT_THROW(to_json(s), std::invalid_argument);
}

}  // namespace
}  // namespace fracopt::io
