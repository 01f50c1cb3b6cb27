// When a run stops and which window its time averages span (issue 16): the plan from the design
// alone, and one tiny coupled run that must end where the plan says.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/sim/fidelity.hpp"
#include "fracopt/sim/objective_average.hpp"
#include "fracopt/sim/scene.hpp"
#include "fracopt/sim/simulation.hpp"

#include "scene_json.hpp"

namespace fracopt::sim {
namespace {

using testing::small_design;

// Pulses of 0.02 s every 0.05 s; `schedule` adds keys to the schedule object.
design::Design pulsed(double duration_s, const std::string& schedule = "",
                      const std::string& more = "") {
  return small_design(R"(
    "fluid": {"viscosity_mPa_s": 20},
    "proppant": {"coating": {"enabled": false}},
    "injection": {"velocity_m_s": 0.05, "concentration": 0.08,
                  "inlet": {"y_min_mm": 0, "y_max_mm": 20},
                  "schedule": {"mode": "pulsed", "pulse_s": 0.02, "gap_s": 0.03,
                               "duration_s": )" +
                      std::to_string(duration_s) + schedule + "}}" + more);
}

TEST(RunPlan, EndsTheSettleTimeAfterTheLastPulseWithinTheDuration) {
  // Pulses at [0, 0.02) and [0.05, 0.07); the gap after the last is cut at 0.09.
  const RunPlan p = plan_run(pulsed(0.09, R"(, "settle_after_s": 0.01)"), true);
  EXPECT_NEAR(p.last_pulse_end_s, 0.07, 1e-12);
  EXPECT_NEAR(p.end_s, 0.08, 1e-12);
  EXPECT_EQ(p.stop_rule, "settle_after");
  // A pulse cut by duration_s ends there.
  EXPECT_NEAR(plan_run(pulsed(0.06, R"(, "settle_after_s": 0.01)"), true).end_s, 0.07, 1e-12);
  // A duration of whole periods: the last pulse starts one period before it.
  EXPECT_NEAR(plan_run(pulsed(0.1), true).last_pulse_end_s, 0.07, 1e-12);
  EXPECT_NEAR(plan_run(pulsed(0.1), true).end_s, 1.07, 1e-12);  // default settle_after_s 1 s
}

TEST(RunPlan, TheDurationRuleAndSceneWithoutSandEndAtTheDuration) {
  EXPECT_NEAR(plan_run(pulsed(0.09, R"(, "stop": "duration")"), true).end_s, 0.09, 1e-12);
  EXPECT_NEAR(plan_run(pulsed(0.09), false).end_s, 0.09, 1e-12);  // nothing injected
  auto continuous = pulsed(0.09, R"(, "settle_after_s": 0.2)");
  continuous.injection.schedule.mode = design::ScheduleMode::kContinuous;
  const RunPlan c = plan_run(continuous, true);
  EXPECT_NEAR(c.end_s, 0.29, 1e-12);  // sand to duration_s, then the settle time
  EXPECT_NEAR(c.window_s, 0.2, 1e-12);
  EXPECT_EQ(c.window_rule, "settle_after_s");
}

TEST(RunPlan, TheWindowIsOnePulsePeriodWithAtLeastTenSamples) {
  const RunPlan p = plan_run(pulsed(0.09, R"(, "settle_after_s": 0.01)"), true);
  EXPECT_NEAR(p.window_s, 0.05, 1e-12);
  EXPECT_EQ(p.window_rule, "final pulse period");
  EXPECT_EQ(p.samples, 10u);  // 0.05 s at a 0.01 s series interval gives 5: raised to 10
  EXPECT_NEAR(sample_time(p, 1), 0.035, 1e-12);
  EXPECT_NEAR(sample_time(p, p.samples), p.end_s, 1e-12);
  const RunPlan w = plan_run(pulsed(0.09, "", R"(, "bank": {"average_window_s": 0.5})"), true);
  EXPECT_EQ(w.window_rule, "design");
  EXPECT_NEAR(w.window_s, 0.5, 1e-12);
  EXPECT_EQ(w.samples, 50u);
}

TEST(RunPlan, AverageAndScatterOfTheSamples) {
  RunPlan p;
  p.end_s = 1.0;
  p.window_s = 0.5;
  ObjectiveAverageState s;
  for (int k = 0; k < 4; ++k) add_sample(s, 0.6 + 0.1 * k, 0.1 * k, 0.2 * k);
  const TimeAverage a = time_average(p, s);
  EXPECT_EQ(a.samples, 4u);
  EXPECT_NEAR(a.window_start_s, 0.5, 1e-15);
  EXPECT_NEAR(a.pore_volume_ratio_mean, 0.15, 1e-15);
  EXPECT_NEAR(a.pore_volume_ratio_std, std::sqrt(0.05 / 3.0) * 1.0, 1e-12);  // 0, .1, .2, .3
  EXPECT_NEAR(a.pore_score_mean, 0.3, 1e-15);
  EXPECT_NEAR(a.pore_score_std, 2 * a.pore_volume_ratio_std, 1e-12);
}

// The tiny coupled scene stops at the last pulse's end plus the settle time, not at duration_s,
// and averages its final window over the planned samples.
TEST(RunPlan, ATinyRunStopsWhereThePlanSays) {
  const auto d = pulsed(0.09, R"(, "settle_after_s": 0.01)");
  const Scene scene = make_scene(d, make_fidelity(d, design::FidelityPreset::kScreening), 1, 1);
  EXPECT_NEAR(scene.duration_s, 0.08, 1e-12);
  const RunResult r = run_simulation(scene, nullptr);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_NEAR(r.end_time_s, 0.08, scene.cfd_dt_s);
  EXPECT_GT(r.injected, 0u);
  EXPECT_EQ(r.average.samples, scene.plan.samples);
  EXPECT_NEAR(r.average.last_s, r.end_time_s, 1e-12);
  EXPECT_NEAR(r.average.first_s, sample_time(scene.plan, 1), scene.cfd_dt_s);
  EXPECT_GE(r.average.pore_volume_ratio_std, 0.0);
  EXPECT_NEAR(r.series.back().time_s, r.end_time_s, 1e-12);
}

}  // namespace
}  // namespace fracopt::sim
