// Parsing and validation of design text: defaults, SI conversion, every error at once, echoes.
#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <set>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/design/variables.hpp"

namespace {

using fracopt::InputError;
using namespace fracopt::design;
namespace fs = std::filesystem;

const std::string kMinimal = R"({
  "schema": "fracopt.design/1", "name": "minimal",
  "fluid": {"viscosity_mPa_s": 20},
  "injection": {"velocity_m_s": 0.27, "concentration": 0.08, "schedule": {"duration_s": 5}}
})";

std::vector<std::string> errors_of(const std::string& text) {
  try {
    parse_design(text, "x.json");
  } catch (const InputError& e) {
    return e.messages();
  }
  return {};
}

TEST(DesignParse, MinimalDesignGetsSchemaDefaultsInSI) {
  const Design d = parse_design(kMinimal, "x.json");
  EXPECT_EQ(d.name, "minimal");
  EXPECT_DOUBLE_EQ(d.slot.length_m, 0.3);          // 300 mm
  EXPECT_DOUBLE_EQ(d.slot.height_m, 0.06);         // 60 mm
  EXPECT_DOUBLE_EQ(d.slot.width_m, 0.002);         // 2 mm
  EXPECT_DOUBLE_EQ(d.fluid.viscosity_Pa_s, 0.02);  // 20 mPa s
  EXPECT_DOUBLE_EQ(d.proppant.diameter_m, 0.4e-3);
  EXPECT_DOUBLE_EQ(d.proppant.shear_modulus_Pa, 100e6);  // 100 MPa, Table 1
  EXPECT_DOUBLE_EQ(d.wall.shear_modulus_Pa, 7850e6);     // 7.85e3 MPa, Table 1
  // δ_n,max by the "resting" reading (docs/dem.md); the clock "auto", the inlet age 0 min.
  EXPECT_EQ(d.proppant.coating.reference_overlap_m.rule, ReferenceOverlapRule::kResting);
  EXPECT_EQ(d.proppant.coating.softening.time_scale.rule, TimeScaleRule::kAuto);
  EXPECT_FALSE(d.proppant.coating.softening.age_at_inlet_min.rule);
  EXPECT_DOUBLE_EQ(d.proppant.coating.softening.age_at_inlet_min.value, 0.0);
  EXPECT_DOUBLE_EQ(d.bank.settle_speed_m_s, 1e-3);  // 1 mm/s
  EXPECT_DOUBLE_EQ(d.contact.particle_wall.static_friction, 0.194);
  EXPECT_EQ(d.contact.rolling_model, RollingModel::kCdt);
  EXPECT_EQ(d.injection.schedule.mode, ScheduleMode::kPulsed);
  EXPECT_DOUBLE_EQ(d.injection.schedule.gap_s, 0.5);
  EXPECT_EQ(d.numerics.cell_m[0], 3e-3);
  EXPECT_FALSE(d.numerics.fluid_model.has_value());  // the preset decides
  EXPECT_FALSE(d.numerics.dem_dt_s.has_value());
  EXPECT_FALSE(d.optimization || d.sweep || d.stage);
  EXPECT_EQ(d.source_json, kMinimal);  // kept byte for byte for the results file
}

// Issue 16's keys: the new rules by default, the rules before it one key away.
TEST(DesignParse, ObjectiveKeysDefaultToTheNewRulesAndTheOldAreOneKeyAway) {
  const Design d = parse_design(kMinimal, "x.json");
  EXPECT_EQ(d.bank.settle_rule, SettleRule::kDisplacement);
  EXPECT_DOUBLE_EQ(d.bank.settle_displacement_m, 0.2e-3);  // 0.2 mm
  EXPECT_DOUBLE_EQ(d.bank.settle_window_s, 0.2);
  EXPECT_EQ(d.bank.outline, BankOutline::kEnvelope);
  EXPECT_DOUBLE_EQ(d.bank.score_reference_height_m, 0.5e-3);  // 0.5 mm
  EXPECT_FALSE(d.bank.average_window_s.has_value());
  EXPECT_EQ(d.injection.schedule.stop, StopRule::kSettleAfter);
  EXPECT_DOUBLE_EQ(d.injection.schedule.settle_after_s, 1.0);
  std::string t = kMinimal;
  t.replace(t.find(R"("duration_s": 5)"), std::string(R"("duration_s": 5)").size(),
            R"("duration_s": 5, "stop": "duration"}}, "bank": {"settle_rule": "speed",
               "outline": "columns", "average_window_s": 0.5)");
  t.replace(t.rfind("}}"), 2, "}");
  const Design old = parse_design(t, "x.json");
  EXPECT_EQ(old.bank.settle_rule, SettleRule::kSpeed);
  EXPECT_EQ(old.bank.outline, BankOutline::kColumns);
  EXPECT_EQ(old.injection.schedule.stop, StopRule::kDuration);
  EXPECT_DOUBLE_EQ(*old.bank.average_window_s, 0.5);
  const auto e = errors_of(R"({
    "schema": "fracopt.design/1", "name": "x", "fluid": {"viscosity_mPa_s": 20},
    "bank": {"settle_rule": "velocity"},
    "injection": {"velocity_m_s": 0.27, "concentration": 0.08, "schedule": {"duration_s": 5}}})");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_NE(e[0].find("/bank/settle_rule"), std::string::npos) << e[0];
  EXPECT_NE(e[0].find("displacement"), std::string::npos) << e[0];
}

TEST(DesignParse, FileUnitsConvertToSI) {
  std::string t = kMinimal;
  t.replace(t.find("\"name\": \"minimal\","), std::string("\"name\": \"minimal\",").size(),
            R"("name": "m", "stage": {"well": "X", "measured_depth_m": 5230,
      "horizontal_length_m": 1500, "casing_od_mm": 139.7, "clusters": 3, "fracture_height_m": 25.8,
      "fracture_half_length_m": 150, "fracture_width_mm": 2, "stage_fluid_m3": 1800,
      "stage_proppant_t": 90, "pump_rate_limits_m3_min": [3, 12]},)");
  const Design d = parse_design(t, "x.json");
  ASSERT_TRUE(d.stage);
  EXPECT_FALSE(d.stage->reference_pump_rate_m3_s.has_value());  // optional, no default
  EXPECT_DOUBLE_EQ(d.stage->casing_od_m, 0.1397);
  EXPECT_DOUBLE_EQ(d.stage->stage_proppant_kg, 90000.0);     // t -> kg
  EXPECT_DOUBLE_EQ(d.stage->pump_rate_limits_m3_s[1], 0.2);  // 12 m3/min -> m3/s
  EXPECT_EQ(d.stage->wings, 2);                              // default
  EXPECT_EQ(d.stage->time_scaling, TimeScaling::kLength);
  std::string with_rate = t;
  with_rate.replace(with_rate.find("\"stage_fluid_m3\""), 0,
                    "\"reference_pump_rate_m3_min\": 12, ");
  EXPECT_DOUBLE_EQ(*parse_design(with_rate, "x.json").stage->reference_pump_rate_m3_s, 0.2);
  std::string bad = t;
  bad.replace(bad.find("\"stage_fluid_m3\""), 0, "\"reference_pump_rate_m3_min\": 0, ");
  try {
    (void)parse_design(bad, "x.json");
    ADD_FAILURE() << "a zero reference pump rate was accepted";
  } catch (const fracopt::InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/stage/reference_pump_rate_m3_min"), std::string::npos)
        << e.what();
  }
}

// The design fuzzer's find: an integer key given a float beyond long long's range was cast to
// long long (undefined behaviour; the sanitizer leg runs this). It is an error like any other.
TEST(DesignParse, HugeFloatForAnIntegerKeyIsAnErrorNotACast) {
  for (const char* value : {"3.0666e64", "-1e19", "9.3e18"}) {
    std::string text = kMinimal;
    text.insert(text.rfind('}'), std::string(", \"numerics\": {\"seed\": ") + value + "}");
    const auto e = errors_of(text);
    ASSERT_EQ(e.size(), 1u) << value;
    EXPECT_NE(e[0].find("/numerics/seed"), std::string::npos) << e[0];
  }
}

TEST(DesignParse, ManyDefectsAreAllReportedAtOnce) {
  const std::string text = R"({
    "schema": "fracopt.design/1", "name": "many",
    "slot": {"width_mm": 2, "lenght_mm": 300},
    "fluid": {"viscosity_mPa_s": -3},
    "proppant": {"diameter_mm": 2.5, "poisson_ratio": 0.7},
    "contact": {"rolling_model": "cdx"},
    "injection": {"velocity_m_s": "fast", "concentration": 0.7,
                  "inlet": {"y_min_mm": 0, "y_max_mm": 90}, "schedule": {}},
    "optimization": {"variables": {"velocity_m_s": [0.35, 0.2]}}
  })";
  const auto e = errors_of(text);
  const std::vector<std::string> expected = {
      "x.json: /slot/lenght_mm: unknown key; did you mean \"length_mm\"?",
      "x.json: /fluid/viscosity_mPa_s: must be > 0, got -3",
      "x.json: /proppant/diameter_mm: must be < /slot/width_mm (2), got 2.5",
      "x.json: /proppant/poisson_ratio: must be in [0, 0.5), got 0.7",
      "x.json: /contact/rolling_model: must be one of \"cdt\", \"epsd2\", \"none\", got \"cdx\" "
      "(did you mean \"cdt\"?)",
      "x.json: /injection/velocity_m_s: must be a number, got \"fast\"",
      "x.json: /injection/concentration: must be in [0, 0.5), got 0.7",
      "x.json: /injection/inlet/y_max_mm: must be <= /slot/height_mm (60), got 90",
      "x.json: /injection/schedule/duration_s: required key missing",
      "x.json: /optimization/variables/velocity_m_s: must be [lo, hi] with lo < hi, got [0.35, "
      "0.2]",
  };
  EXPECT_EQ(e, expected);
}

TEST(DesignParse, SyntaxErrorGivesLineAndColumn) {
  const auto e = errors_of("{\n  \"schema\": \"fracopt.design/1\",\n  \"name\": ,\n}");
  ASSERT_EQ(e.size(), 1u);
  // The stray comma is on line 3, column 11 (after two spaces, "name", colon and a space).
  EXPECT_EQ(e[0].rfind("x.json:3:11: syntax error", 0), 0u) << e[0];
}

TEST(DesignParse, ColumnCountsCharactersNotBytes) {
  // "é" is two bytes but one character: { 1, "description" 2-14, : 15, space 16, "é" 17-19,
  // comma 20, space 21, so the NaN starts at column 22 (byte 23).
  const auto e = errors_of("{\"description\": \"é\", NaN}");
  ASSERT_EQ(e.size(), 1u);
  EXPECT_EQ(e[0].rfind("x.json:1:22:", 0), 0u) << e[0];
}

TEST(DesignParse, OtherSchemaVersionNamesBoth) {
  const auto e = errors_of(R"({"schema": "fracopt.design/7", "name": "x", "bogus": 1})");
  ASSERT_EQ(e.size(), 1u);  // keys of another version are not judged by this one's rules
  EXPECT_NE(e[0].find("fracopt.design/7"), std::string::npos);
  EXPECT_NE(e[0].find("fracopt.design/1"), std::string::npos);
}

TEST(DesignParse, IntegralFloatIsAnInteger) {
  std::string t = kMinimal;
  t.insert(t.size() - 1, R"(, "numerics": {"threads": 2.0})");
  EXPECT_EQ(parse_design(t, "x.json").numerics.threads, 2);
}

TEST(DesignParse, ExplicitNullKeepsAutomaticTimeStep) {
  std::string t = kMinimal;
  t.insert(t.size() - 1, R"(, "numerics": {"dem_dt_s": null, "cfd_dt_s": 3e-4})");
  const Design d = parse_design(t, "x.json");
  EXPECT_FALSE(d.numerics.dem_dt_s);
  ASSERT_TRUE(d.numerics.cfd_dt_s);
  EXPECT_DOUBLE_EQ(*d.numerics.cfd_dt_s, 3e-4);
}

TEST(DesignParse, DescribeListsEveryKeyWithDefaultAndUnit) {
  const std::string s = describe_keys();
  for (const char* k : {"/schema", "/slot/length_mm", "/proppant/coating/softening/time_scale",
                        "/numerics/coarse_grain", "/optimization/variables/gap_s", "/sweep/seeds",
                        "/stage/stage_proppant_t"}) {
    EXPECT_NE(s.find(k), std::string::npos) << k;
  }
  EXPECT_NE(s.find("depth_averaged | 3d | none"), std::string::npos);
  EXPECT_NE(s.find("mPa s"), std::string::npos);
}

TEST(DesignVariables, SetAndGetInFileUnits) {
  Design d = parse_design(kMinimal, "x.json");
  set_design_variable(d, "viscosity_mPa_s", 45);
  EXPECT_DOUBLE_EQ(d.fluid.viscosity_Pa_s, 0.045);
  EXPECT_DOUBLE_EQ(get_design_variable(d, "viscosity_mPa_s"), 45);
  set_design_variable(d, "velocity_m_s", 0.31);
  set_design_variable(d, "concentration", 0.05);
  set_design_variable(d, "gap_s", 0.8);
  EXPECT_DOUBLE_EQ(d.injection.velocity_m_s, 0.31);
  EXPECT_DOUBLE_EQ(d.injection.concentration, 0.05);
  EXPECT_DOUBLE_EQ(d.injection.schedule.gap_s, 0.8);
  EXPECT_DOUBLE_EQ(get_design_variable(d, DesignVariable::kGap), 0.8);
}

TEST(DesignVariables, RejectsBadNameRangeAndGapOnContinuous) {
  Design d = parse_design(kMinimal, "x.json");
  EXPECT_THROW(set_design_variable(d, "viscosity", 20), InputError);
  EXPECT_THROW(set_design_variable(d, "concentration", 0.5), InputError);
  EXPECT_THROW(set_design_variable(d, "viscosity_mPa_s", 0), InputError);
  d.injection.schedule.mode = ScheduleMode::kContinuous;
  EXPECT_THROW(set_design_variable(d, "gap_s", 0.5), InputError);
  try {
    parse_variable_name("velocty_m_s");
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("did you mean velocity_m_s"), std::string::npos);
  }
}

TEST(DesignVariables, EchoCarriesTheEvaluatedPoint) {
  Design d = parse_design(kMinimal, "x.json");
  set_design_variable(d, "viscosity_mPa_s", 35);
  set_design_variable(d, "gap_s", 0.25);
  const auto j = design_json_with_variables(d);
  EXPECT_DOUBLE_EQ(j["fluid"]["viscosity_mPa_s"].get<double>(), 35);
  EXPECT_DOUBLE_EQ(j["injection"]["schedule"]["gap_s"].get<double>(), 0.25);
  EXPECT_EQ(j["name"].get<std::string>(), "minimal");
  // The echo is itself a valid design that reproduces the point.
  const Design back = parse_design(j.dump(), "echo");
  EXPECT_DOUBLE_EQ(back.fluid.viscosity_Pa_s, 0.035);
  EXPECT_DOUBLE_EQ(back.injection.schedule.gap_s, 0.25);
}

TEST(DesignVariables, ResolvedJsonRoundTripsEveryShippedDesign) {
  const fs::path dir = fs::path(FRACOPT_SOURCE_DIR) / "designs";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    const Design d = load_design_file(e.path());
    const auto resolved = resolved_design_json(d);
    const Design again = parse_design(resolved.dump(), "resolved");
    EXPECT_EQ(resolved_design_json(again), resolved);
    EXPECT_DOUBLE_EQ(again.fluid.viscosity_Pa_s, d.fluid.viscosity_Pa_s);
  }
}

// The resolved echo of every shipped design, as the key table wrote it before it was rebuilt
// (golden/resolved-designs.txt): its defaults, units and order stay what results files hold.
TEST(DesignVariables, ResolvedJsonOfShippedDesignsIsGolden) {
  const fs::path dir = fs::path(FRACOPT_SOURCE_DIR) / "designs";
  std::set<fs::path> files;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (e.path().extension() == ".json") files.insert(e.path());
  }
  std::string actual;
  for (const auto& p : files) {
    actual +=
        p.filename().string() + "\n" + resolved_design_json(load_design_file(p)).dump(1) + "\n";
  }
  std::ifstream golden(fs::path(FRACOPT_SOURCE_DIR) / "tests/design/golden/resolved-designs.txt");
  ASSERT_TRUE(golden) << "golden/resolved-designs.txt is missing";
  const std::string expected((std::istreambuf_iterator<char>(golden)),
                             std::istreambuf_iterator<char>());
  EXPECT_EQ(actual, expected);
  // Left beside the test binary to diff (and, for a change meant to be seen, to copy over).
  if (actual != expected) std::ofstream("resolved-designs.actual") << actual;
}

// A key that takes a number or the name of a rule (issue 16): both parse, the number in SI, and
// a wrong name or type says both forms.
std::string with_coating(const std::string& coating) {
  std::string t = kMinimal;
  t.insert(t.size() - 1, R"(, "proppant": {"coating": )" + coating + "}");
  return t;
}

TEST(DesignParse, NumberOrRuleKeysTakeANumberOrARuleName) {
  const Design given =
      parse_design(with_coating(R"({"reference_overlap_um": 0.05, "softening": {"time_scale": 2,
                      "age_at_inlet_min": 4.5}})"),
                   "x.json");
  const auto& c = given.proppant.coating;
  EXPECT_FALSE(c.reference_overlap_m.rule);
  EXPECT_DOUBLE_EQ(c.reference_overlap_m.value, 0.05e-6);  // µm -> m
  EXPECT_FALSE(c.softening.time_scale.rule);
  EXPECT_DOUBLE_EQ(c.softening.time_scale.value, 2.0);  // stays min per model s
  EXPECT_DOUBLE_EQ(c.softening.age_at_inlet_min.value, 4.5);
  const Design named = parse_design(
      with_coating(R"({"reference_overlap_um": "resting", "softening": {"time_scale": "auto"}})"),
      "x.json");
  EXPECT_EQ(named.proppant.coating.reference_overlap_m.rule, ReferenceOverlapRule::kResting);
  // The echo gives back what the file said.
  const auto echo = resolved_design_json(given);
  EXPECT_EQ(echo["proppant"]["coating"]["reference_overlap_um"], 0.05);
  EXPECT_EQ(resolved_design_json(named)["proppant"]["coating"]["reference_overlap_um"], "resting");
  EXPECT_EQ(resolved_design_json(named)["proppant"]["coating"]["softening"]["time_scale"], "auto");
}

TEST(DesignParse, NumberOrRuleKeysNameBothFormsWhenWrong) {
  const auto e = errors_of(with_coating(
      R"({"reference_overlap_um": "restng", "softening": {"time_scale": -1,
          "age_at_inlet_min": true}})"));
  ASSERT_EQ(e.size(), 3u);
  EXPECT_EQ(e[0],
            "x.json: /proppant/coating/reference_overlap_um: must be a number > 0 or one of "
            "\"resting\", got \"restng\" (did you mean \"resting\"?)");
  EXPECT_EQ(e[1],
            "x.json: /proppant/coating/softening/time_scale: must be a number > 0 or one of "
            "\"auto\", \"similarity\", got -1");
  EXPECT_EQ(e[2],
            "x.json: /proppant/coating/softening/age_at_inlet_min: must be a number >= 0 or one "
            "of \"wellbore_transit\", got true");
}

TEST(DesignParse, StageRulesWithoutAStageAreErrors) {
  const auto e = errors_of(with_coating(
      R"({"softening": {"time_scale": "similarity", "age_at_inlet_min": "wellbore_transit"}})"));
  ASSERT_EQ(e.size(), 2u);
  EXPECT_NE(e[0].find("/proppant/coating/softening/time_scale: \"similarity\" derives the clock "
                      "from /stage/fracture_half_length_m, but the design has no /stage"),
            std::string::npos)
      << e[0];
  EXPECT_NE(e[1].find("/proppant/coating/softening/age_at_inlet_min: \"wellbore_transit\""),
            std::string::npos)
      << e[1];
  // "auto" is not an error without a stage: it falls back to the paper's calibration.
  EXPECT_TRUE(errors_of(with_coating(R"({"softening": {"time_scale": "auto"}})")).empty());
  // A given overlap must stay below the diameter; a rule is not checked against it.
  EXPECT_EQ(errors_of(with_coating(R"({"reference_overlap_um": 400})")).size(), 1u);
}

// multi_fidelity (issue 17): its keys parse with their defaults, need their algorithm, and the
// algorithm needs two distinct tiers and no constraint.
std::string with_optimization(const std::string& block) {
  std::string t = kMinimal;
  t.insert(t.size() - 1, R"(, "optimization": )" + block);
  return t;
}

TEST(DesignParse, MultiFidelityKeysParseWithTheirDefaults) {
  const Design plain = parse_design(
      with_optimization(R"({"variables": {"gap_s": [0.1, 1]}, "algorithm": "multi_fidelity"})"),
      "x.json");
  EXPECT_EQ(plain.optimization->algorithm, "multi_fidelity");
  EXPECT_FALSE(plain.optimization->fidelity_costs.has_value());
  EXPECT_EQ(plain.optimization->initial_high_points, 0);
  EXPECT_FALSE(plain.optimization->stop_ei_noise.has_value());  // the algorithm's default
  const Design d = parse_design(
      with_optimization(R"({"variables": {"gap_s": [0.1, 1]}, "algorithm": "multi_fidelity",
                            "fidelity_costs": [0.1, 1], "initial_high_points": 4,
                            "stop_ei_noise": 0.5})"),
      "x.json");
  ASSERT_TRUE(d.optimization->fidelity_costs.has_value());
  EXPECT_EQ(*d.optimization->fidelity_costs, (std::vector<double>{0.1, 1.0}));
  EXPECT_EQ(d.optimization->initial_high_points, 4);
  EXPECT_EQ(d.optimization->stop_ei_noise, 0.5);
  // The echo carries them and reads back the same.
  const auto echo = resolved_design_json(d);
  EXPECT_EQ(echo["optimization"]["fidelity_costs"], nlohmann::json::parse("[0.1, 1.0]"));
  EXPECT_EQ(resolved_design_json(parse_design(echo.dump(), "echo")), echo);
}

TEST(DesignParse, MultiFidelityCrossRulesSayWhatIsWrong) {
  const std::string var = R"("variables": {"gap_s": [0.1, 1]}, )";
  EXPECT_EQ(errors_of(with_optimization(
                "{" + var + R"("algorithm": "multi_fidelity", "ladder": ["standard"]})")),
            std::vector<std::string>{
                "x.json: /optimization/ladder: must have at least 2 levels (low, high) for "
                "/optimization/algorithm \"multi_fidelity\", got 1 (e.g. [\"screening\", "
                "\"standard\"])"});
  EXPECT_EQ(
      errors_of(with_optimization(
          "{" + var + R"("algorithm": "multi_fidelity", "ladder": ["screening", "screening"]})")),
      std::vector<std::string>{
          "x.json: /optimization/ladder: must start with two different levels for "
          "/optimization/algorithm \"multi_fidelity\" (its tiers are told apart by their "
          "fidelity), got \"screening\" twice"});
  EXPECT_EQ(errors_of(with_optimization(
                "{" + var +
                R"("algorithm": "multi_fidelity", "constraints": {"min_placed_fraction": 0.5}})")),
            std::vector<std::string>{
                "x.json: /optimization/constraints/min_placed_fraction: must be 0 (absent) with "
                "/optimization/algorithm \"multi_fidelity\": the search has no constraint model "
                "(\"surrogate\" has one), got 0.5"});
  // Its keys with another algorithm (auto included) are refused, each at its pointer.
  const auto e = errors_of(with_optimization(
      "{" + var + R"("fidelity_costs": [0.1, 1], "initial_high_points": 3, "stop_ei_noise": 2})"));
  ASSERT_EQ(e.size(), 3u);
  // The stop rule is the surrogate's too (issue 17), so its message names both; `auto` may
  // resolve to NLopt, which has none.
  EXPECT_NE(std::find(e.begin(), e.end(),
                      "x.json: /optimization/stop_ei_noise: applies only to "
                      "/optimization/algorithm \"surrogate\" or \"multi_fidelity\", got \"auto\" "
                      "(remove it or choose one of them)"),
            e.end());
  EXPECT_TRUE(
      errors_of(with_optimization("{" + var + R"("algorithm": "surrogate", "stop_ei_noise": 1})"))
          .empty());
  for (const char* k : {"fidelity_costs", "initial_high_points"})
    EXPECT_NE(std::find_if(e.begin(), e.end(),
                           [&](const std::string& m) {
                             return m == std::string("x.json: /optimization/") + k +
                                             ": applies only to /optimization/algorithm "
                                             "\"multi_fidelity\", got \"auto\" (remove it or "
                                             "choose multi_fidelity)";
                           }),
              e.end())
        << k;
  // Value rules: one cost per level, each > 0; 1 high point is too few; the budget >= 4.
  const std::string mf = "{" + var + R"("algorithm": "multi_fidelity", )";
  EXPECT_EQ(errors_of(with_optimization(mf + R"("fidelity_costs": [0.1]})")),
            std::vector<std::string>{"x.json: /optimization/fidelity_costs: must give one cost "
                                     "per /optimization/ladder level (2), got 1"});
  EXPECT_EQ(errors_of(with_optimization(mf + R"("fidelity_costs": [0, 1]})")),
            std::vector<std::string>{"x.json: /optimization/fidelity_costs/0: must be > 0, got 0"});
  EXPECT_EQ(errors_of(with_optimization(mf + R"("initial_high_points": 1})")),
            std::vector<std::string>{"x.json: /optimization/initial_high_points: must be 0 (auto) "
                                     "or >= 2 (the co-kriging needs two high-tier points), got 1"});
  EXPECT_EQ(errors_of(with_optimization(mf + R"("stop_ei_noise": -1})")),
            std::vector<std::string>{"x.json: /optimization/stop_ei_noise: must be >= 0, got -1"});
  EXPECT_EQ(errors_of(with_optimization(mf + R"("max_evaluations": 3})")),
            std::vector<std::string>{"x.json: /optimization/max_evaluations: must be >= 4 for "
                                     "/optimization/algorithm \"multi_fidelity\", got 3"});
  EXPECT_TRUE(errors_of(with_optimization(mf + R"("max_evaluations": 4})")).empty());
}

// batch_size: 1 by default (one proposal at a time, as before it existed); > 1 only with the
// searches that batch, refused with the others rather than ignored.
TEST(DesignParse, BatchSizeParsesAndIsRefusedWhereTheSearchCannotBatch) {
  const std::string var = R"({"variables": {"gap_s": [0.1, 1]}, )";
  EXPECT_EQ(parse_design(with_optimization(var + R"("max_evaluations": 10})"), "x.json")
                .optimization->batch_size,
            1);
  for (const char* alg : {"surrogate", "multi_fidelity", "auto"}) {
    const Design d = parse_design(
        with_optimization(var + R"("algorithm": ")" + alg + R"(", "batch_size": 4})"), "x.json");
    EXPECT_EQ(d.optimization->batch_size, 4) << alg;
    const auto echo = resolved_design_json(d);
    EXPECT_EQ(echo["optimization"]["batch_size"], 4);
    EXPECT_EQ(resolved_design_json(parse_design(echo.dump(), "echo")), echo);
  }
  EXPECT_EQ(errors_of(with_optimization(var + R"("algorithm": "LN_BOBYQA", "batch_size": 2})")),
            std::vector<std::string>{
                "x.json: /optimization/batch_size: must be 1 with /optimization/algorithm "
                "\"LN_BOBYQA\" (NLopt proposes one point at a time; \"surrogate\" and "
                "\"multi_fidelity\" batch), got 2"});
  EXPECT_EQ(errors_of(with_optimization(var + R"("max_evaluations": 400, "batch_size": 2})")),
            std::vector<std::string>{
                "x.json: /optimization/batch_size: must be 1 with /optimization/algorithm "
                "\"auto\" and max_evaluations 400 (> 300 resolves to GN_DIRECT_L, which proposes "
                "one point at a time), got 2 (choose \"surrogate\")"});
  // The resolved echo writes batch_size 1 for every algorithm: it must read back.
  EXPECT_TRUE(
      errors_of(with_optimization(var + R"("algorithm": "LN_BOBYQA", "batch_size": 1})")).empty());
  const auto zero = errors_of(with_optimization(var + R"("batch_size": 0})"));
  ASSERT_EQ(zero.size(), 1u);
  EXPECT_EQ(zero[0].rfind("x.json: /optimization/batch_size: must be", 0), 0u) << zero[0];
  EXPECT_EQ(errors_of(with_optimization(var + R"("batch_size": 1.5})")).size(), 1u);
}

TEST(DesignEnums, NamesRoundTrip) {
  for (auto n : enum_names<DragLaw>()) EXPECT_EQ(to_string(*from_string<DragLaw>(n)), n);
  for (auto n : enum_names<FluidForce>()) EXPECT_EQ(to_string(*from_string<FluidForce>(n)), n);
  EXPECT_EQ(Numerics{}.fluid_force, FluidForce::kConsistent);
  EXPECT_EQ(to_string(FluidForce::kPaperEq5), "paper_eq5");
  for (auto n : enum_names<DesignVariable>()) {
    EXPECT_EQ(to_string(*from_string<DesignVariable>(n)), n);
  }
  for (auto n : enum_names<TimeScaleRule>())
    EXPECT_EQ(to_string(*from_string<TimeScaleRule>(n)), n);
  EXPECT_EQ(to_string(ReferenceOverlapRule::kResting), "resting");
  EXPECT_EQ(to_string(InletAgeRule::kWellboreTransit), "wellbore_transit");
  EXPECT_FALSE(from_string<FluidModel>("2d"));
  EXPECT_EQ(to_string(FluidModel::k3d), "3d");
}

}  // namespace
