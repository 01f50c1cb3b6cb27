// Every design in designs/ validates, and each carries the paper's numbers it claims to.
#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/design/load.hpp"

namespace {

namespace fs = std::filesystem;
using namespace fracopt::design;
const fs::path kDesigns = fs::path(FRACOPT_SOURCE_DIR) / "designs";

Design load(const char* name) {
  return load_design_file(kDesigns / name);
}

TEST(ShippedDesigns, AllValidate) {
  int n = 0;
  for (const auto& e : fs::directory_iterator(kDesigns)) {
    if (e.path().extension() != ".json") continue;
    SCOPED_TRACE(e.path().string());
    EXPECT_NO_THROW(load_design_file(e.path()));
    ++n;
  }
  EXPECT_EQ(n, 10);
}

TEST(ShippedDesigns, BaseCaseIsThePapersTable1) {
  const Design d = load("paper-base-case.json");
  EXPECT_DOUBLE_EQ(d.injection.velocity_m_s, 0.27);
  EXPECT_DOUBLE_EQ(d.fluid.viscosity_Pa_s, 0.020);
  EXPECT_DOUBLE_EQ(d.injection.concentration, 0.08);
  EXPECT_DOUBLE_EQ(d.proppant.diameter_m, 0.4e-3);
  EXPECT_DOUBLE_EQ(d.proppant.density_kg_m3, 2200);
  EXPECT_EQ(d.injection.schedule.mode, ScheduleMode::kPulsed);
  EXPECT_DOUBLE_EQ(d.injection.schedule.duration_s, 5);
  EXPECT_DOUBLE_EQ(d.contact.particle_particle.restitution, 0.3);
  EXPECT_DOUBLE_EQ(d.contact.particle_wall.rolling_friction, 0.005);
  EXPECT_TRUE(d.proppant.coating.enabled);
}

TEST(ShippedDesigns, StudiesSweepThePapersValues) {
  const Design v = load("paper-velocity-study.json");
  ASSERT_TRUE(v.sweep && v.sweep->vary.velocity_m_s);
  EXPECT_EQ(*v.sweep->vary.velocity_m_s, (std::vector<double>{0.20, 0.25, 0.30, 0.35}));
  const Design mu = load("paper-viscosity-study.json");
  ASSERT_TRUE(mu.sweep && mu.sweep->vary.viscosity_mPa_s);
  EXPECT_EQ(mu.sweep->vary.viscosity_mPa_s->front(), 10);
  EXPECT_EQ(mu.sweep->vary.viscosity_mPa_s->back(), 60);
  EXPECT_DOUBLE_EQ(mu.injection.velocity_m_s, 0.269);
  EXPECT_DOUBLE_EQ(mu.injection.concentration, 0.04);
  EXPECT_DOUBLE_EQ(mu.proppant.density_kg_m3, 2100);
  const Design g = load("paper-pulse-gap-study.json");
  ASSERT_TRUE(g.sweep && g.sweep->vary.gap_s);
  EXPECT_EQ(g.injection.schedule.mode, ScheduleMode::kPulsed);
}

// `q` is `p` at a quarter of the length, height and time with the softening clock four times
// faster; velocity, concentration, fluid and grains are `p`'s.
void expect_quarter_scale(const Design& p, const Design& q) {
  EXPECT_DOUBLE_EQ(q.slot.length_m, p.slot.length_m / 4);
  EXPECT_DOUBLE_EQ(q.slot.height_m, p.slot.height_m / 4);
  EXPECT_DOUBLE_EQ(q.slot.width_m, p.slot.width_m);
  EXPECT_DOUBLE_EQ(q.injection.inlet.y_max_m, q.slot.height_m);
  EXPECT_DOUBLE_EQ(q.injection.schedule.duration_s, p.injection.schedule.duration_s / 4);
  EXPECT_DOUBLE_EQ(q.injection.schedule.pulse_s, p.injection.schedule.pulse_s / 4);
  EXPECT_DOUBLE_EQ(q.injection.schedule.gap_s, p.injection.schedule.gap_s / 4);
  // Both give their clock as a number (today's calibration, not a rule).
  ASSERT_FALSE(p.proppant.coating.softening.time_scale.rule);
  ASSERT_FALSE(q.proppant.coating.softening.time_scale.rule);
  EXPECT_DOUBLE_EQ(q.proppant.coating.softening.time_scale.value,
                   p.proppant.coating.softening.time_scale.value * 4);
  EXPECT_DOUBLE_EQ(q.injection.velocity_m_s, p.injection.velocity_m_s);
  EXPECT_DOUBLE_EQ(q.injection.concentration, p.injection.concentration);
  EXPECT_DOUBLE_EQ(q.fluid.viscosity_Pa_s, p.fluid.viscosity_Pa_s);
  EXPECT_DOUBLE_EQ(q.proppant.diameter_m, p.proppant.diameter_m);
  EXPECT_DOUBLE_EQ(q.proppant.density_kg_m3, p.proppant.density_kg_m3);
}

// The calibration scene is the base case at quarter scale with the calibrated coating.
TEST(ShippedDesigns, CalibrationSceneIsTheBaseCaseAtQuarterScale) {
  const Design b = load("paper-base-case.json");
  const Design q = load("calibration-quarter.json");
  expect_quarter_scale(b, q);
  // The coating calibrated at the quarter scale (docs/calibration.md), and a settle speed at
  // which both seeds form the bank (C is otherwise 0 or 0.85 by seed: reports/fidelity).
  EXPECT_DOUBLE_EQ(q.proppant.coating.max_adhesion_force_N, 1e-4);
  EXPECT_TRUE(q.proppant.coating.wall_adhesion);
  EXPECT_EQ(q.contact.rolling_model, RollingModel::kEpsd2);
  EXPECT_DOUBLE_EQ(q.bank.settle_speed_m_s, 5e-3);
}

// The quarter-scale studies are the paper's studies at quarter scale with the coating calibrated
// there (docs/calibration.md); the swept gaps are the paper-scale ones / 4.
TEST(ShippedDesigns, QuarterStudiesAreThePapersStudiesAtQuarterScale) {
  for (const char* study : {"velocity", "viscosity", "pulse-gap"}) {
    SCOPED_TRACE(study);
    const Design p = load((std::string("paper-") + study + "-study.json").c_str());
    const Design q = load((std::string("quarter-") + study + "-study.json").c_str());
    expect_quarter_scale(p, q);
    EXPECT_DOUBLE_EQ(q.proppant.coating.max_adhesion_force_N, 1e-4);
    EXPECT_TRUE(q.proppant.coating.wall_adhesion);
    EXPECT_EQ(q.contact.rolling_model, RollingModel::kEpsd2);
    // The settle speed of the flowing calibrated scenes (docs/calibration.md).
    EXPECT_DOUBLE_EQ(q.bank.settle_speed_m_s, 5e-3);
    ASSERT_TRUE(q.sweep && p.sweep);
    EXPECT_EQ(q.sweep->seeds.size(), 2u);
  }
  const Design g = load("quarter-pulse-gap-study.json");
  for (double gap : *g.sweep->vary.gap_s) EXPECT_LE(gap * 4, 1.0 + 1e-12);
}

TEST(ShippedDesigns, ConventionalSandDiffersOnlyInTheCoating) {
  const Design c = load("conventional-sand.json");
  const Design b = load("paper-base-case.json");
  EXPECT_FALSE(c.proppant.coating.enabled);
  EXPECT_EQ(c.injection.velocity_m_s, b.injection.velocity_m_s);
  EXPECT_EQ(c.injection.concentration, b.injection.concentration);
  EXPECT_EQ(c.fluid.viscosity_Pa_s, b.fluid.viscosity_Pa_s);
}

TEST(ShippedDesigns, WellXStageIsSection33) {
  const Design d = load("well-x-stage.json");
  ASSERT_TRUE(d.stage && d.optimization);
  EXPECT_EQ(d.stage->formation, "Longmaxi");
  EXPECT_DOUBLE_EQ(d.stage->measured_depth_m, 5230);
  EXPECT_DOUBLE_EQ(d.stage->horizontal_length_m, 1500);
  EXPECT_DOUBLE_EQ(d.stage->casing_od_m, 0.1397);
  // The main job runs the quarter-scale model (docs/calibration.md): the paper's gap, grains and
  // fluid on a 75 x 15 mm slot, so the paper's 0.1-1.0 s gap range is a quarter of it and the
  // field times (2000x here, 500x on the 300 mm slot) are the same. All four of the mission's
  // variables are searched (issue 17): pump rate, viscosity over the fluid system's 10-60 mPa s,
  // concentration and gap, for the continuous pore score, two proposals a round (two MPI ranks).
  expect_quarter_scale(
      load_design_file(fs::path(FRACOPT_SOURCE_DIR) / "tests/field/data/well-x-paper-scale.json"),
      d);
  EXPECT_DOUBLE_EQ(d.slot.length_m, 0.075);
  const auto& vars = d.optimization->variables;
  ASSERT_TRUE(vars[DesignVariable::kVelocity] && vars[DesignVariable::kGap] &&
              vars[DesignVariable::kViscosity] && vars[DesignVariable::kConcentration]);
  EXPECT_DOUBLE_EQ((*vars[DesignVariable::kViscosity])[0], 10);
  EXPECT_DOUBLE_EQ((*vars[DesignVariable::kViscosity])[1], 60);
  EXPECT_EQ(d.optimization->objective, Objective::kMaxPoreScore);
  EXPECT_EQ(d.optimization->batch_size, 2);
  EXPECT_GE(d.optimization->replicas, 3);
  ASSERT_TRUE(d.stage->reference_pump_rate_m3_s);
  EXPECT_DOUBLE_EQ(*d.stage->reference_pump_rate_m3_s * 60, 12.0);  // well X as pumped
  EXPECT_DOUBLE_EQ((*vars[DesignVariable::kGap])[0] * 4, 0.1);
  EXPECT_DOUBLE_EQ((*vars[DesignVariable::kGap])[1] * 4, 1.0);
  EXPECT_TRUE(d.proppant.coating.wall_adhesion);
  EXPECT_EQ(d.contact.rolling_model, RollingModel::kEpsd2);
  EXPECT_DOUBLE_EQ(d.bank.settle_speed_m_s, 5e-3);
}

}  // namespace
