// The softening clock (issue 16): a number as given, "similarity" from the stage's time ratio,
// "auto", and the inlet age from the wellbore transit; every number by hand.
#include "fracopt/field/softening_clock.hpp"

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

namespace {

using namespace fracopt::field;
namespace fd = fracopt::design;
namespace fs = std::filesystem;

// The paper's base case (300 × 60 mm slot, 0.27 m/s) with well X's stage: 150 m half-length,
// 25.8 m height, 3 clusters × 2 wings, 5230 m of 139.7 mm casing.
fd::Design paper_with_stage() {
  return fd::load_design_file(fs::path(FRACOPT_SOURCE_DIR) /
                              "tests/field/data/well-x-paper-scale.json");
}

TEST(SofteningClock, SimilarityMapsOneModelSecondToTheFieldTime) {
  fd::Design d = paper_with_stage();
  d.proppant.coating.softening.time_scale = {fd::TimeScaleRule::kSimilarity, 0.0};
  // 150 m / 0.3 m = 500 field s per model s = 8.3333 min per model s.
  const SofteningClock c = softening_clock(d);
  EXPECT_NEAR(c.time_scale_min_per_s, 500.0 / 60.0, 1e-12);
  EXPECT_NEAR(c.time_scale_min_per_s, 8.3333, 1e-4);
  EXPECT_NE(c.describe().find("softening clock 8.333 min per model s (similarity, field/model "
                              "time 500 by length)"),
            std::string::npos)
      << c.describe();
  // "auto" with a stage is the same clock; by height 25.8 / 0.06 = 430 s = 7.1667 min.
  d.proppant.coating.softening.time_scale = {fd::TimeScaleRule::kAuto, 0.0};
  EXPECT_NEAR(softening_clock(d).time_scale_min_per_s, 500.0 / 60.0, 1e-12);
  d.stage->time_scaling = fd::TimeScaling::kHeight;
  EXPECT_NEAR(softening_clock(d).time_scale_min_per_s, 430.0 / 60.0, 1e-12);
}

TEST(SofteningClock, AGivenNumberOrNoStageKeepsTheCalibration) {
  fd::Design d = paper_with_stage();  // the file gives "time_scale": 2
  EXPECT_DOUBLE_EQ(softening_clock(d).time_scale_min_per_s, 2.0);
  EXPECT_EQ(softening_clock(d).time_scale_source, "given");
  d.stage.reset();
  d.proppant.coating.softening.time_scale = {fd::TimeScaleRule::kAuto, 0.0};
  const SofteningClock c = softening_clock(d);
  EXPECT_DOUBLE_EQ(c.time_scale_min_per_s, kPaperCalibrationMinPerS);
  EXPECT_EQ(c.time_scale_source, "auto: no /stage, the paper's calibration");
  d.proppant.coating.softening.time_scale = {fd::TimeScaleRule::kSimilarity, 0.0};
  EXPECT_THROW(softening_clock(d), fracopt::InputError);
}

// Casing ID 139.7 − 2 · 12.7 = 114.3 mm: π/4 · 0.1143² · 5230 = 53.664 m³. At 0.27 m/s the pump
// rate is 0.27 · 3 · 2 · 25.8 · 0.002 = 0.083592 m³/s = 5.0155 m³/min: 10.700 min of transit.
TEST(SofteningClock, InletAgeFromTheWellboreTransit) {
  fd::Design d = paper_with_stage();
  d.proppant.coating.softening.age_at_inlet_min = {fd::InletAgeRule::kWellboreTransit, 0.0};
  const SofteningClock c = softening_clock(d);
  EXPECT_NEAR(c.age_at_inlet_min, 53.6641 / 5.01552, 1e-4);
  EXPECT_NEAR(c.age_at_inlet_min, 10.700, 1e-3);
  EXPECT_EQ(c.age_source, "wellbore_transit: 53.66 m3 of casing at 5.016 m3/min");
  // The age follows the pump rate: the optimizer's 0.35 m/s is 6.502 m3/min, 8.254 min.
  d.injection.velocity_m_s = 0.35;
  EXPECT_NEAR(softening_clock(d).age_at_inlet_min, 53.6641 / 6.50160, 1e-4);
  // A given number stays.
  d.proppant.coating.softening.age_at_inlet_min = {std::nullopt, 4.0};
  EXPECT_DOUBLE_EQ(softening_clock(d).age_at_inlet_min, 4.0);
}

TEST(SofteningClock, TransitWithoutCasingOrRateIsAnInputError) {
  fd::Design d = paper_with_stage();
  d.proppant.coating.softening.age_at_inlet_min = {fd::InletAgeRule::kWellboreTransit, 0.0};
  d.stage->casing_od_m = 0.150;
  try {
    softening_clock(d);
    FAIL() << "no error";
  } catch (const fracopt::InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("/proppant/coating/softening/age_at_inlet_min"), std::string::npos) << m;
    EXPECT_NE(m.find("/stage/casing_od_mm 150 is not in the casing table"), std::string::npos) << m;
  }
  d.stage->casing_od_m = 0.1397;
  d.injection.velocity_m_s = 0.0;
  EXPECT_THROW(softening_clock(d), fracopt::InputError);
  d.injection.velocity_m_s = 0.27;
  d.stage.reset();
  EXPECT_THROW(softening_clock(d), fracopt::InputError);
}

}  // namespace
