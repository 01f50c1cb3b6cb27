// The stage design of well X recomputed by hand, its JSON keys, limits and the no-stage case.
#include "fracopt/field/stage_design.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/field/units.hpp"

namespace {

using namespace fracopt::field;
namespace fs = std::filesystem;

// Well X on the paper's 300 mm slot (tests/field/data): the hand-computed numbers below use its
// 500x time scale; the shipped designs/well-x-stage.json runs the quarter-scale model.
fracopt::design::Design load(const char* name) {
  return fracopt::design::load_design_file(fs::path(FRACOPT_SOURCE_DIR) / "tests/field/data" /
                                           name);
}

fracopt::design::Design load_shipped(const char* name) {
  return fracopt::design::load_design_file(fs::path(FRACOPT_SOURCE_DIR) / "designs" / name);
}

// The paper's pulsed point mapped to well X: v = 0.269 m/s, 20 mPa·s, c = 0.08, 0.5 s / 0.5 s.
StageDesign well_x_at_paper_point() {
  const auto d = load("well-x-paper-scale.json");
  ModelPoint p = model_point_of(d);
  p.velocity_m_s = 0.269;
  return build_stage_design(d, p);
}

TEST(StageDesign, RateConcentrationAndPulseTimesOfWellX) {
  const StageDesign s = well_x_at_paper_point();
  // Q = 0.269 m/s x (3 clusters x 2 wings x 25.8 m x 0.002 m = 0.3096 m2) x 60 = 4.996944 m3/min
  // (the paper's "5 m3/min"); / 0.158987294928 m3/bbl = 31.42983 bbl/min.
  EXPECT_NEAR(s.pump_rate_m3_min, 4.996944, 1e-6);
  EXPECT_NEAR(s.pump_rate_bbl_min, 31.42983, 1e-5);
  EXPECT_EQ(s.pump_rate_status, "within_limits");
  // c = 0.08, rho_p = 2200: 176 kg/m3 of slurry; 176 / 0.92 = 191.3043 kg/m3 of clean fluid;
  // / 119.826427 = 1.596512 ppa; / 1650 kg/m3 bulk = 0.1159420 sand ratio.
  EXPECT_NEAR(s.concentration_kg_m3_slurry, 176.0, 1e-9);
  EXPECT_NEAR(s.concentration_kg_m3_clean, 191.3043, 1e-4);
  EXPECT_NEAR(s.concentration_ppa, 1.596512, 1e-6);
  EXPECT_NEAR(s.sand_ratio, 0.1159420, 1e-7);
  // Length scaling: 150 m / 0.3 m = 500, so 0.5 s pulses and gaps are 250 field seconds.
  EXPECT_NEAR(s.time_scale_factor, 500.0, 1e-9);
  ASSERT_TRUE(s.pulse_on_s && s.pulse_gap_s);
  EXPECT_NEAR(*s.pulse_on_s, 250.0, 1e-9);
  EXPECT_NEAR(*s.pulse_gap_s, 250.0, 1e-9);
}

TEST(StageDesign, TransitAndSofteningOnArrival) {
  const StageDesign s = well_x_at_paper_point();
  // Casing 139.7 mm, 12.7 mm wall: ID 0.1143 m; pi/4 x 0.1143^2 x 5230 m = 53.66412 m3;
  // at 4.996944 m3/min: 10.73939 min. P(10.739) = 7.6118 ln(10.739) + 22.435 = 40.505, above
  // P_max = P(10) = 39.9618, so clamped: fully softened on arrival.
  ASSERT_TRUE(s.wellbore_volume_m3 && s.transit_min && s.softening);
  EXPECT_NEAR(*s.wellbore_volume_m3, 53.66412, 1e-5);
  EXPECT_NEAR(*s.transit_min, 10.73939, 1e-5);
  EXPECT_NEAR(s.softening->penetration_max, 39.96182, 1e-5);
  EXPECT_NEAR(s.softening->fraction, 1.0, 1e-12);
  // At 12 m3/min (well X as pumped): 53.66412 / 12 = 4.47201 min; P = 33.83624; / 39.96182
  // = 0.846714.
  auto d = load("well-x-paper-scale.json");
  ModelPoint p = model_point_of(d);
  p.velocity_m_s = 12.0 / 60.0 / 0.3096;
  const StageDesign fast = build_stage_design(d, p);
  EXPECT_NEAR(*fast.transit_min, 4.47201, 1e-5);
  EXPECT_NEAR(fast.softening->penetration, 33.83624, 1e-4);
  EXPECT_NEAR(fast.softening->fraction, 0.846714, 1e-5);
  EXPECT_NEAR(penetration_degree(d.proppant.coating.softening, 0.0), 0.0, 0.0);
}

TEST(StageDesign, PulsedScheduleOfWellX) {
  const StageDesign s = well_x_at_paper_point();
  // 1800 m3 planned: pad 10 % = 180 m3, flush one wellbore volume 53.66412 m3, so the pulsed
  // part carries 1566.33588 m3 of clean fluid. One pulse: 4.996944 x 250/60 x 0.92 = 19.15495 m3
  // clean; one gap 20.82060 m3: 39.97555 m3 a cycle, 39.18 cycles: 39 full cycles and a 40th
  // pulse cut to 7.28935 m3 of clean fluid.
  ASSERT_EQ(s.schedule.size(), 1u + 79u + 1u);
  EXPECT_EQ(s.pulse_cycles, 40);
  EXPECT_EQ(s.schedule.front().fluid, "pad");
  EXPECT_NEAR(s.schedule.front().clean_m3, 180.0, 1e-9);
  EXPECT_EQ(s.schedule[1].fluid, "slurry");
  EXPECT_TRUE(*s.schedule[1].pulse_on);
  EXPECT_NEAR(s.schedule[1].clean_m3, 19.15495, 1e-5);
  EXPECT_NEAR(s.schedule[1].duration_min, 250.0 / 60.0, 1e-12);
  EXPECT_NEAR(s.schedule[1].proppant_kg, 19.15495 * 191.30435, 1e-2);
  EXPECT_EQ(s.schedule[2].fluid, "clean");
  EXPECT_FALSE(*s.schedule[2].pulse_on);
  EXPECT_NEAR(s.schedule[2].clean_m3, 20.82060, 1e-5);
  EXPECT_NEAR(s.schedule[79].clean_m3, 7.28935, 1e-5);
  EXPECT_EQ(s.schedule.back().fluid, "flush");
  EXPECT_NEAR(s.schedule.back().clean_m3, 53.66412, 1e-5);
  // Totals: all 1800 m3 of clean fluid; proppant 754.33248 m3 x 191.30435 = 144307.1 kg;
  // continuous at the same c over the same 1566.336 m3: 299646.9 kg, so 51.84 % saved;
  // against the stage's 90 t reference the pulsed stage places 60.3 % MORE proppant.
  EXPECT_NEAR(s.total_clean_m3, 1800.0, 1e-6);
  EXPECT_NEAR(s.total_proppant_kg, 144307.1, 0.5);
  EXPECT_NEAR(s.continuous_proppant_kg, 299646.9, 0.5);
  EXPECT_NEAR(s.proppant_saved_fraction, 0.518410, 1e-6);
  ASSERT_TRUE(s.proppant_saved_vs_reference_fraction);
  EXPECT_NEAR(*s.proppant_saved_vs_reference_fraction, -0.603412, 1e-6);
  // Slurry 1800 + 754.33248 x 0.08 / 0.92 = 1865.5941 m3 at 4.996944 m3/min: 373.3470 min,
  // also the last row's cumulative time.
  EXPECT_NEAR(s.total_slurry_m3, 1865.5941, 1e-3);
  EXPECT_NEAR(s.total_time_min, 373.3470, 1e-3);
  EXPECT_NEAR(s.schedule.back().cumulative_min, s.total_time_min, 1e-9);
  double clean = 0.0;
  for (const auto& r : s.schedule) clean += r.clean_m3;
  EXPECT_NEAR(clean, 1800.0, 1e-6);
}

TEST(StageDesign, ContinuousScheduleSavesNothing) {
  auto d = load("well-x-paper-scale.json");
  d.injection.schedule.mode = fracopt::design::ScheduleMode::kContinuous;
  const StageDesign s = build_stage_design(d, model_point_of(d));
  ASSERT_EQ(s.schedule.size(), 3u);  // pad, slurry, flush
  EXPECT_FALSE(s.pulse_on_s.has_value());
  EXPECT_NEAR(s.proppant_saved_fraction, 0.0, 1e-12);
  EXPECT_EQ(to_json(s)["pulse_gap_s"], nullptr);
}

TEST(StageDesign, RateOutsideTheStageLimitsIsFlaggedNotClipped) {
  auto d = load("well-x-paper-scale.json");
  ModelPoint p = model_point_of(d);
  p.velocity_m_s = 1.0;  // 0.3096 x 60 = 18.576 m3/min > 14
  const StageDesign hi = build_stage_design(d, p);
  EXPECT_EQ(hi.pump_rate_status, "above_maximum");
  EXPECT_NEAR(hi.pump_rate_m3_min, 18.576, 1e-9);
  EXPECT_FALSE(hi.diagnostics.empty());
  p.velocity_m_s = 0.1;  // 1.8576 m3/min < 3
  EXPECT_EQ(build_stage_design(d, p).pump_rate_status, "below_minimum");
}

TEST(StageDesign, NoStageBlockIsAnInputError) {
  const auto d = load_shipped("paper-base-case.json");
  ASSERT_FALSE(d.stage.has_value());
  EXPECT_THROW(build_stage_design(d, model_point_of(d)), fracopt::InputError);
  EXPECT_EQ(unavailable_stage_design_json("no stage")["available"], false);
}

TEST(StageDesign, OptimumOverridesTheDesignAndUnknownNamesFail) {
  const auto d = load("well-x-paper-scale.json");
  const ModelPoint p = model_point_with(
      d,
      {{"velocity_m_s", 0.3}, {"viscosity_mPa_s", 35.0}, {"concentration", 0.05}, {"gap_s", 0.2}});
  EXPECT_EQ(p.velocity_m_s, 0.3);
  EXPECT_EQ(p.viscosity_mPa_s, 35.0);
  EXPECT_EQ(p.concentration, 0.05);
  EXPECT_EQ(p.gap_s, 0.2);
  EXPECT_EQ(p.pulse_s, 0.5);  // from the design
  EXPECT_THROW(model_point_with(d, {{"rate", 1.0}}), fracopt::InputError);
  EXPECT_THROW(model_point_with(d, {{"gap_s", "x"}}), fracopt::InputError);
}

TEST(StageDesign, JsonHasTheContractKeysAndRoundTrips) {
  const StageDesign s = well_x_at_paper_point();
  const nlohmann::json j = nlohmann::json::parse(to_json(s).dump());
  for (const char* key :
       {"pump_rate_m3_min", "pump_rate_bbl_min", "viscosity_mPa_s", "concentration_volume_fraction",
        "concentration_kg_m3_clean", "concentration_ppa", "sand_ratio", "pulse_on_s", "pulse_gap_s",
        "time_scale_factor", "schedule", "proppant_saved_fraction"})
    EXPECT_TRUE(j.contains(key)) << key;
  for (const char* key : {"step", "fluid", "rate_m3_min", "clean_m3", "slurry_m3", "proppant_kg",
                          "cumulative_min", "concentration", "pulse"})
    EXPECT_TRUE(j["schedule"][0].contains(key)) << key;
  EXPECT_EQ(j["pump_rate_m3_min"].get<double>(), s.pump_rate_m3_min);
  EXPECT_EQ(j["schedule"].size(), s.schedule.size());
  EXPECT_EQ(j["schedule"][1]["pulse"], "on");
  EXPECT_NEAR(j["schedule"][1]["concentration_ppa"].get<double>(), 1.596512, 1e-6);
  // Bbl of a row: 180 m3 of pad / 0.158987294928 = 1132.166 bbl.
  EXPECT_NEAR(j["schedule"][0]["clean_bbl"].get<double>(), 1132.166, 1e-3);
  EXPECT_EQ(j["time_scaling"], "length");
}

}  // namespace

// Issue 17: all four searched variables reach the stage. v = 0.3 m/s, 35 mPa·s, c = 0.05 and a
// 0.2 s model gap (the design's 0.5 s pulse kept) on well X at 500x.
TEST(StageDesign, FourVariableOptimumMapsEveryVariable) {
  const auto d = load("well-x-paper-scale.json");
  const StageDesign s = build_stage_design(d, model_point_with(d, {{"velocity_m_s", 0.3},
                                                                   {"viscosity_mPa_s", 35.0},
                                                                   {"concentration", 0.05},
                                                                   {"gap_s", 0.2}}));
  // Q = 0.3 x 0.3096 m2 x 60 = 5.5728 m3/min.
  EXPECT_NEAR(s.pump_rate_m3_min, 5.5728, 1e-9);
  EXPECT_EQ(s.pump_rate_status, "within_limits");
  // The fluid system's viscosity is the model's: matched Reynolds number (same fluid).
  EXPECT_DOUBLE_EQ(s.viscosity_mPa_s, 35.0);
  // c = 0.05: 110 kg/m3 of slurry; 110 / 0.95 = 115.78947 kg/m3 of clean fluid; / 119.826427 =
  // 0.9663100 ppa; / 1650 = 0.0701754 sand ratio.
  EXPECT_NEAR(s.concentration_kg_m3_slurry, 110.0, 1e-9);
  EXPECT_NEAR(s.concentration_kg_m3_clean, 115.78947, 1e-5);
  EXPECT_NEAR(s.concentration_ppa, 0.9663100, 1e-7);
  EXPECT_NEAR(s.sand_ratio, 0.0701754, 1e-7);
  // Pulse 0.5 x 500 = 250 s, gap 0.2 x 500 = 100 s.
  ASSERT_TRUE(s.pulse_on_s && s.pulse_gap_s);
  EXPECT_NEAR(*s.pulse_on_s, 250.0, 1e-9);
  EXPECT_NEAR(*s.pulse_gap_s, 100.0, 1e-9);
  // First pulse: 5.5728 x 250/60 x 0.95 = 22.0590 m3 of clean fluid carrying 22.0590 x
  // 115.78947 = 2554.2 kg; first gap 5.5728 x 100/60 = 9.288 m3 of clean fluid.
  ASSERT_GE(s.schedule.size(), 3u);
  EXPECT_NEAR(s.schedule[1].clean_m3, 22.0590, 1e-4);
  EXPECT_NEAR(s.schedule[1].proppant_kg, 2554.2, 0.05);
  EXPECT_NEAR(s.schedule[1].concentration, 0.05, 1e-12);
  EXPECT_NEAR(s.schedule[2].clean_m3, 9.288, 1e-9);
  EXPECT_EQ(s.schedule[2].proppant_kg, 0.0);
}

// The schedule against the same stage pumped continuously and against the stage's own plan,
// by hand from the totals of PulsedScheduleOfWellX (rho_p = 2200 kg/m3).
TEST(StageDesign, ComparisonAgainstContinuousAndTheStagesPlan) {
  auto d = load("well-x-paper-scale.json");
  ModelPoint p = model_point_of(d);
  p.velocity_m_s = 0.269;
  const StageDesign none = build_stage_design(d, p);
  // Without a reference rate the plan's pumping time is unknown, not guessed.
  EXPECT_FALSE(none.reference.rate_m3_min.has_value());
  EXPECT_FALSE(none.reference.time_min.has_value());
  EXPECT_EQ(to_json(none)["comparison"]["reference"]["time_min"], nullptr);

  d.stage->reference_pump_rate_m3_s = 12.0 / 60.0;  // well X as pumped
  const StageDesign s = build_stage_design(d, p);
  EXPECT_NEAR(s.as_scheduled.proppant_kg, 144307.1, 0.5);
  EXPECT_NEAR(s.as_scheduled.clean_m3, 1800.0, 1e-6);
  EXPECT_NEAR(*s.as_scheduled.time_min, 373.3470, 1e-3);
  // Continuous: 299646.9 kg, so 1800 + 299646.9 / 2200 = 1936.2031 m3 of slurry at 4.996944
  // m3/min = 387.4775 min: the pulses save proppant and, pumping less grain volume, 14 min.
  EXPECT_NEAR(s.continuous.proppant_kg, 299646.9, 0.5);
  EXPECT_NEAR(s.continuous.clean_m3, 1800.0, 1e-6);
  EXPECT_NEAR(s.continuous.slurry_m3, 1936.2031, 1e-3);
  EXPECT_NEAR(*s.continuous.time_min, 387.4775, 1e-3);
  // The plan: 1800 m3 and 90 t, 1800 + 90000 / 2200 = 1840.9091 m3 at 12 m3/min = 153.4091 min.
  EXPECT_NEAR(s.reference.proppant_kg, 90000.0, 1e-9);
  EXPECT_NEAR(s.reference.slurry_m3, 1840.9091, 1e-4);
  EXPECT_NEAR(*s.reference.rate_m3_min, 12.0, 1e-12);
  EXPECT_NEAR(*s.reference.time_min, 153.4091, 1e-4);
  const auto j = to_json(s)["comparison"];
  EXPECT_NEAR(j["reference"]["time_min"].get<double>(), 153.4091, 1e-4);
  EXPECT_NEAR(j["continuous"]["proppant_kg"].get<double>(), 299646.9, 0.5);
  EXPECT_NEAR(j["as_scheduled"]["rate_m3_min"].get<double>(), 4.996944, 1e-6);
}
