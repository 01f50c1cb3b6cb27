// Model <-> field similarity against hand computations and the paper's 0.269 m/s <-> 5 m3/min.
#include "fracopt/field/similarity.hpp"

#include <filesystem>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/field/units.hpp"

namespace {

using namespace fracopt::field;
namespace fs = std::filesystem;

fracopt::design::Design well_x() {
  return fracopt::design::load_design_file(fs::path(FRACOPT_SOURCE_DIR) /
                                           "tests/field/data/well-x-paper-scale.json");
}

TEST(Similarity, PapersVelocityToPumpRateForWellX) {
  // Paper section 3.2: 0.269 m/s in the slot <-> 5 m3/min in the field.
  // well-x-stage: 3 clusters x 2 wings x 25.8 m x 0.002 m = 0.3096 m2 of fracture cross-section;
  // Q = 0.269 x 0.3096 = 0.0832824 m3/s = 4.99694 m3/min (0.06 % below 5).
  const Similarity s = Similarity::from_design(well_x());
  EXPECT_NEAR(s.flow_area_m2(), 0.3096, 1e-12);
  EXPECT_NEAR(m3_s_to_m3_min(s.pump_rate_m3_s(0.269)), 4.99694, 1e-5);
  EXPECT_NEAR(m3_s_to_m3_min(s.pump_rate_m3_s(0.269)), 5.0, 0.01);
  // Well X as pumped, 12 m3/min = 0.2 m3/s: 0.2 / 0.3096 = 0.645995 m/s in the model.
  EXPECT_NEAR(s.model_velocity_m_s(m3_min_to_m3_s(12.0)), 0.645995, 1e-6);
}

TEST(Similarity, RateAndVelocityRoundTrip) {
  for (double v : {0.0, 0.2, 0.27, 0.35}) {
    EXPECT_NEAR(slot_velocity_m_s(pump_rate_m3_s(v, 4, 2, 30.0, 0.002), 4, 2, 30.0, 0.002), v,
                1e-15);
  }
  // One wing halves the rate: 0.3 x 1 x 1 x 10 x 0.002 = 0.006 m3/s.
  EXPECT_NEAR(pump_rate_m3_s(0.3, 1, 1, 10.0, 0.002), 0.006, 1e-15);
}

TEST(Similarity, TimeScalesWithLengthOrHeight) {
  auto d = well_x();
  // Length: 150 m half-length / 0.3 m slot = 500; a 5 s model run is 2500 s = 41.7 min.
  const Similarity by_length = Similarity::from_design(d);
  EXPECT_NEAR(by_length.time_scale_factor(), 500.0, 1e-9);
  EXPECT_NEAR(by_length.field_time_s(5.0), 2500.0, 1e-9);
  EXPECT_NEAR(by_length.model_time_s(by_length.field_time_s(0.37)), 0.37, 1e-12);
  // Height: 25.8 m / 0.06 m = 430.
  d.stage->time_scaling = fracopt::design::TimeScaling::kHeight;
  EXPECT_NEAR(Similarity::from_design(d).time_scale_factor(), 430.0, 1e-9);
}

TEST(Similarity, NoStageNoMapping) {
  auto d = well_x();
  d.stage.reset();
  EXPECT_THROW(Similarity::from_design(d), fracopt::InputError);
}

TEST(Wellbore, TransitTimeOfWellX) {
  // 139.7 mm casing, 12.7 mm wall -> ID 114.3 mm; area pi/4 x 0.1143^2 = 0.0102608 m2;
  // volume over 5230 m MD = 53.664 m3; at 12 m3/min = 0.2 m3/s: 268.32 s = 4.47 min;
  // at 5 m3/min: 643.97 s = 10.7 min, about the coating's 10 min saturation.
  const auto id = standard_casing_id_m(0.1397);
  ASSERT_TRUE(id);
  EXPECT_NEAR(*id, 0.1143, 1e-12);
  EXPECT_NEAR(wellbore_volume_m3(5230, *id), 53.664, 1e-3);
  EXPECT_NEAR(wellbore_transit_s(5230, *id, 0.2), 268.32, 0.01);
  EXPECT_NEAR(wellbore_transit_s(5230, *id, 5.0 / 60.0), 643.97, 0.01);
  // 5" 18 lb/ft: 127.0 - 2 x 9.19 = 108.62 mm. An unlisted size has no assumed ID.
  EXPECT_NEAR(*standard_casing_id_m(0.127), 0.10862, 1e-12);
  EXPECT_FALSE(standard_casing_id_m(0.150));
}

}  // namespace
