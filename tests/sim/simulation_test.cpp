#include "fracopt/sim/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"
#include "fracopt/sim/fidelity.hpp"
#include "fracopt/sim/scene.hpp"

#include "scene_json.hpp"
#include "still_settling.hpp"

namespace fracopt::sim {
namespace {

using testing::LastSnapshot;
using testing::schiller_naumann_terminal;
using testing::settling_design;
using testing::small_design;

TEST(Simulation, StillFluidSceneSolvesNoFluidAndSettlesAtTerminalVelocity) {
  for (double mu_mPa : {20.0, 60.0}) {
    const auto d = settling_design(mu_mPa);
    const Scene scene = make_scene(d, make_fidelity(d), 1, 1);
    ASSERT_EQ(scene.fluid_role, FluidRole::kStill);
    LastSnapshot last;
    const RunResult r = run_simulation(scene, &last);
    ASSERT_TRUE(r.ok) << r.failure;
    EXPECT_EQ(r.cfd_steps, 0u) << "a still-fluid scene must not solve the fluid";
    ASSERT_EQ(last.vy.size(), 1u);
    const double expected = schiller_naumann_terminal(4e-4, 2200, 1000, mu_mPa * 1e-3);
    // 20 mPa·s: 5.07 mm/s; 60 mPa·s: 1.73 mm/s (issue 4). The relaxation time ρ_p d²/(18 μ) is
    // under 1.3 ms, so 0.15 s is a hundred of them.
    EXPECT_NEAR(-last.vy[0], expected, 0.03 * expected) << "mu = " << mu_mPa << " mPa s";
  }
}

// A coupled run through the inlet: small enough for CI.
design::Design flowing_design(bool coated) {
  return small_design(R"(
    "fluid": {"viscosity_mPa_s": 20},
    "proppant": {"coating": {"enabled": )" +
                      std::string(coated ? "true" : "false") + R"(,
                 "max_adhesion_force_N": 1e-4, "reference_overlap_um": 0.05,
                 "softening": {"time_scale": 60, "age_at_inlet_min": 10}}},
    "injection": {"velocity_m_s": 0.05, "concentration": 0.08, "inlet": {"y_min_mm": 0, "y_max_mm": 20},
                  "schedule": {"mode": "continuous", "duration_s": 0.1, "stop": "duration"}},
    "initial": {"fill": {"count": 300, "x_mm": [0, 30], "y_mm": [0, 3]}, "age_s": 1})");
}

// A packed fill under a flow from its first step. The fluid must start in the fill's void
// fraction: when it started clear, the first step read the fill as a sink of (1 − ε)/dt and its
// pressure kicked the grains at 42 m/s (bench/engine/settled-bed.json failed its blow-up check).
// Starting at rest, a grain can gain no more than the fastest fluid's speed from drag, the gap's
// centreline 1.5 ū over the open 17 of the slot's 20 mm, plus g t = 4 mm/s from gravity.
TEST(Simulation, APackedFillStartsInTheFluidWithoutAKick) {
  const auto d = small_design(R"(
    "fluid": {"viscosity_mPa_s": 20},
    "proppant": {"coating": {"enabled": false}},
    "injection": {"velocity_m_s": 0.27, "concentration": 0, "inlet": {"y_min_mm": 0, "y_max_mm": 20},
                  "schedule": {"mode": "continuous", "duration_s": 3e-4, "stop": "duration"}},
    "initial": {"fill": {"count": 2000, "x_mm": [0, 30], "y_mm": [0, 3]}})");
  for (auto preset : {design::FidelityPreset::kScreening, design::FidelityPreset::kReference}) {
    const Scene scene = make_scene(d, make_fidelity(d, preset), 1, 1);
    ASSERT_EQ(scene.fluid_role, FluidRole::kSolved);
    LastSnapshot last;
    const RunResult r = run_simulation(scene, &last);
    ASSERT_TRUE(r.ok) << r.failure;
    ASSERT_GT(last.vx.size(), 1500u) << "the fill packs the lower 3 mm";
    double vmax = 0.0;
    for (std::size_t i = 0; i < last.vx.size(); ++i)
      vmax = std::max(vmax, std::hypot(last.vx[i], last.vy[i], last.vz[i]));
    EXPECT_LT(vmax, 1.5 * 0.27 * 20.0 / 17.0 + 9.81 * last.time_s) << "at t = " << last.time_s;
  }
}

TEST(Simulation, SameSeedAndThreadsGiveTheSameRun) {
  const auto d = flowing_design(true);
  const Scene scene = make_scene(d, make_fidelity(d, design::FidelityPreset::kScreening), 7, 1);
  const RunResult a = run_simulation(scene, nullptr);
  const RunResult b = run_simulation(scene, nullptr);
  ASSERT_TRUE(a.ok) << a.failure;
  EXPECT_GT(a.cfd_steps, 0u);
  EXPECT_GT(a.injected, 0u);
  ASSERT_EQ(a.series.size(), b.series.size());
  for (std::size_t k = 0; k < a.series.size(); ++k) {
    EXPECT_EQ(a.series[k].injected, b.series[k].injected);
    EXPECT_EQ(a.series[k].settled, b.series[k].settled);
    EXPECT_EQ(a.series[k].pore_volume_ratio, b.series[k].pore_volume_ratio);
  }
  EXPECT_EQ(a.bank.pore_volume_ratio, b.bank.pore_volume_ratio);
}

// Every phase is timed where it runs (none is a remainder), so the sum may fall short of the wall
// time only by the loop's bookkeeping: ≥ 80 % here, on a scene of a few hundred particles where
// that bookkeeping weighs most.
TEST(Simulation, PhaseTimesAreNonNegativeAndAccountForTheWallTime) {
  const auto d = flowing_design(true);
  const Scene scene = make_scene(d, make_fidelity(d, design::FidelityPreset::kScreening), 7, 1);
  ASSERT_EQ(scene.fluid_role, FluidRole::kSolved);
  LastSnapshot observer;
  const RunResult r = run_simulation(scene, &observer);
  ASSERT_TRUE(r.ok) << r.failure;
  const PhaseTimes& t = r.timing;
  for (double s : {t.dem_neighbour_s, t.dem_forces_s, t.dem_other_s, t.fluid_s, t.coupling_s,
                   t.observers_s, t.other_s})
    EXPECT_GE(s, 0.0);
  // Each phase ran, so each took some time.
  EXPECT_GT(t.dem_neighbour_s, 0.0);
  EXPECT_GT(t.dem_forces_s, 0.0);
  EXPECT_GT(t.fluid_s, 0.0);
  EXPECT_GT(t.coupling_s, 0.0);
  EXPECT_GT(t.observers_s, 0.0);
  EXPECT_LE(t.total_s(), r.wall_time_s * (1 + 1e-12));
  EXPECT_GE(t.total_s(), 0.8 * r.wall_time_s)
      << "neighbour " << t.dem_neighbour_s << " forces " << t.dem_forces_s << " dem other "
      << t.dem_other_s << " fluid " << t.fluid_s << " coupling " << t.coupling_s << " observers "
      << t.observers_s << " other " << t.other_s << " wall " << r.wall_time_s;
}

TEST(Simulation, StillFluidSceneSpendsNoTimeInTheFluidSolve) {
  const auto d = settling_design(20.0);
  const Scene scene = make_scene(d, make_fidelity(d), 1, 1);
  ASSERT_EQ(scene.fluid_role, FluidRole::kStill);
  const RunResult r = run_simulation(scene, nullptr);
  ASSERT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(r.timing.fluid_s, 0.0);
  EXPECT_GT(r.timing.coupling_s, 0.0) << "the still fluid's drag terms are coupling";
  EXPECT_GT(r.timing.dem_forces_s, 0.0);
  EXPECT_LE(r.timing.total_s(), r.wall_time_s * (1 + 1e-12));
}

TEST(Simulation, UncoatedSandFormsNoClustersAndCoatedSandDoes) {
  const auto sand = flowing_design(false);
  const Scene s_sand =
      make_scene(sand, make_fidelity(sand, design::FidelityPreset::kScreening), 3, 1);
  EXPECT_FALSE(s_sand.dem.adhesion.enabled);
  const RunResult r_sand = run_simulation(s_sand, nullptr);
  ASSERT_TRUE(r_sand.ok) << r_sand.failure;
  EXPECT_EQ(r_sand.clusters.count, 0u);

  const auto coated = flowing_design(true);
  const Scene s_coat =
      make_scene(coated, make_fidelity(coated, design::FidelityPreset::kScreening), 3, 1);
  EXPECT_TRUE(s_coat.dem.adhesion.enabled);
  LastSnapshot last;
  const RunResult r_coat = run_simulation(s_coat, &last);
  ASSERT_TRUE(r_coat.ok) << r_coat.failure;
  // The fill rests on the floor touching its neighbours, fully softened: it sticks together.
  EXPECT_GT(r_coat.clusters.count, 0u);
  EXPECT_GE(r_coat.clusters.largest, 2u);
  std::size_t labelled = 0;
  for (auto c : last.cluster) labelled += c >= 0;
  EXPECT_EQ(labelled, r_coat.clusters.particles_in_clusters);
  // The diagnostics list the clusters with their sizes.
  const auto listed =
      std::find_if(r_coat.diagnostics.begin(), r_coat.diagnostics.end(),
                   [](const std::string& d) { return d.rfind("clusters: ", 0) == 0; });
  ASSERT_NE(listed, r_coat.diagnostics.end());
  EXPECT_NE(listed->find("largest " + std::to_string(r_coat.clusters.largest)), std::string::npos)
      << *listed;
  for (const auto& d : r_sand.diagnostics) EXPECT_NE(d.rfind("clusters: ", 0), 0u) << d;
}

TEST(Simulation, UnstableStepFailsWithADiagnostic) {
  // A DEM step of 50 µs against a Hertz contact time of about 20 µs: contacts blow up.
  auto d = flowing_design(false);
  d.numerics.dem_dt_s = 5e-5;
  const Scene scene = make_scene(d, make_fidelity(d), 1, 1);
  const RunResult r = run_simulation(scene, nullptr);
  EXPECT_FALSE(r.ok);
  EXPECT_FALSE(r.failure.empty());
  EXPECT_LT(r.end_time_s, d.injection.schedule.duration_s);
}

TEST(Fidelity, StiffnessReductionKeepsTheAdhesiveEquilibriumForce) {
  // Equilibrium of (4/3) E* √R* δ^{3/2} = K π R* δ (small δ): δ_eq ∝ (K/E*)², so the force
  // K π R* δ_eq ∝ K³/E*² is kept when K scales as s^{2/3} with E* ∝ s.
  const auto d = flowing_design(true);
  Fidelity f = make_fidelity(d, design::FidelityPreset::kStandard);
  const Scene full = make_scene(d, f, 1, 1);
  f.stiffness_scale = 0.1;
  const Scene soft = make_scene(d, f, 1, 1);
  const double e_ratio = soft.dem.particle.youngs / full.dem.particle.youngs;
  const double k_ratio = soft.dem.adhesion.k / full.dem.adhesion.k;
  EXPECT_NEAR(e_ratio, 0.1, 1e-12);
  EXPECT_NEAR(std::pow(k_ratio, 3) / (e_ratio * e_ratio), 1.0, 1e-9);
  EXPECT_GT(soft.dem.dt, full.dem.dt) << "a softer contact allows a longer step";
}

// Lever 4b: every preset resolves the resting adhesive contact with at least 4.5 steps, where
// AdhesiveStep.RestingClusterIsStableDownToItsDampedFloorAndJittersBelowIt holds a resting
// packing (its floor is 4.45): reference and standard with their steps_per_contact (the knob at
// 0), screening with the knob at 5 above its impact count of 4. The summary's fidelity record
// lists the knob, and it sets the step exactly by the ratio of the counts while the coating sets
// it (the calibration coating on the calibration scene).
TEST(Fidelity, EveryPresetHoldsARestingPackingAndTheAdhesiveStepKnobActsOnTheCoatingsLimit) {
  const auto d = design::load_design_file(std::string(FRACOPT_SOURCE_DIR) +
                                          "/designs/calibration-quarter.json");
  for (const auto preset : {design::FidelityPreset::kReference, design::FidelityPreset::kStandard,
                            design::FidelityPreset::kScreening}) {
    const Fidelity f = make_fidelity(d, preset);
    EXPECT_GE(f.adhesive_steps(), 4.5) << design::to_string(preset);
    EXPECT_EQ(to_json(f).at("adhesive_steps_per_contact"), f.adhesive_steps_per_contact);
  }
  EXPECT_EQ(make_fidelity(d, design::FidelityPreset::kScreening).adhesive_steps_per_contact, 5.0);
  Fidelity f = make_fidelity(d, design::FidelityPreset::kScreening);
  const Scene base = make_scene(d, f, 1, 1);
  f.adhesive_steps_per_contact = 2.0;
  const Scene lever = make_scene(d, f, 1, 1);
  EXPECT_NEAR(lever.dem.dt / base.dem.dt, 5.0 / 2.0, 1e-12);
  EXPECT_TRUE(std::any_of(lever.notes.begin(), lever.notes.end(), [](const std::string& n) {
    return n.find("adhesive contact resolved with 2 steps") != std::string::npos;
  })) << ::testing::PrintToString(lever.notes);
}

// numerics.contact_damping and numerics.adhesive_steps_per_contact override the preset's knobs,
// reach the engine and are named in the summary's fidelity; without them every preset keeps the
// dashpot explicit.
TEST(Fidelity, ContactDampingAndTheAdhesiveCountAreDesignKeys) {
  auto d = design::load_design_file(std::string(FRACOPT_SOURCE_DIR) +
                                    "/designs/calibration-quarter.json");
  for (const auto preset : {design::FidelityPreset::kReference, design::FidelityPreset::kStandard,
                            design::FidelityPreset::kScreening}) {
    const Fidelity f = make_fidelity(d, preset);
    EXPECT_EQ(f.contact_damping, design::ContactDamping::kExplicit);
    EXPECT_FALSE(make_scene(d, f, 1, 1).dem.implicit_damping);
    EXPECT_EQ(to_json(f).at("contact_damping"), "explicit");
  }
  const Scene base = make_scene(d, make_fidelity(d, design::FidelityPreset::kScreening), 1, 1);
  d.numerics.contact_damping = design::ContactDamping::kImplicit;
  d.numerics.adhesive_steps_per_contact = 2.5;
  const Fidelity f = make_fidelity(d, design::FidelityPreset::kScreening);
  EXPECT_EQ(f.adhesive_steps_per_contact, 2.5);
  EXPECT_EQ(to_json(f).at("contact_damping"), "implicit");
  const Scene s = make_scene(d, f, 1, 1);
  EXPECT_TRUE(s.dem.implicit_damping);
  EXPECT_NEAR(s.dem.dt / base.dem.dt, 5.0 / 2.5, 1e-12);
}

// The paper's base case under the "resting" reading (issue 16): the scene reports its bond against
// a grain's weight and the slurry's drag. By hand (0.4 mm grains, 2200 kg/m³, G 100 MPa, ν 0.25,
// F_vis,max 1e-5 N, 20 mPa s water at 0.27 m/s): pull-off (4/27) F_vis,max (1 + O(δ/R*)) =
// 1.4818e-6 N; submerged weight 4/3 π (2e-4)³ · 1200 · 9.81 = 3.9448e-7 N (ratio 3.756);
// Re = 1000 · 4e-4 · 0.27 / 0.02 = 5.4, C_D = 24/5.4 (1 + 0.15 · 5.4^0.687) = 6.5680, Wen–Yu
// at ε_l = 1: ½ C_D ρ U² π d²/4 = 3.0084e-5 N (ratio 0.04926); Stokes 3π μ d U = 2.0358e-5 N.
TEST(Scene, ReportsTheBondAgainstWeightAndDragAndTheClock) {
  auto d =
      design::load_design_file(std::string(FRACOPT_SOURCE_DIR) + "/designs/paper-base-case.json");
  d.proppant.coating.reference_overlap_m = {design::ReferenceOverlapRule::kResting, 0.0};
  Fidelity f = make_fidelity(d, design::FidelityPreset::kReference);
  f.stiffness_scale = 1.0;
  const Scene s = make_scene(d, f, 1, 1);
  ASSERT_TRUE(s.bond);
  EXPECT_NEAR(s.bond->pull_off_N, 1.4818e-6, 1e-10);
  EXPECT_NEAR(s.bond->weight_N, 3.9448e-7, 1e-11);
  EXPECT_NEAR(s.bond->pull_off_over_weight(), 3.756, 1e-3);
  ASSERT_TRUE(s.bond->drag_N);
  EXPECT_NEAR(*s.bond->drag_N, 3.0084e-5, 1e-9);
  EXPECT_NEAR(*s.bond->stokes_drag_N, 2.0358e-5, 1e-9);
  EXPECT_NEAR(*s.bond->pull_off_over_drag(), 0.04926, 1e-5);
  auto has = [&](const std::string& text) {
    return std::any_of(s.notes.begin(), s.notes.end(),
                       [&](const std::string& n) { return n.find(text) != std::string::npos; });
  };
  EXPECT_TRUE(has("delta_n,max = 0.0316 um (resting")) << ::testing::PrintToString(s.notes);
  EXPECT_TRUE(
      has("pull-off 1.48e-06 N = 3.76 submerged grain weights (3.94e-07 N) = 0.0493 x "
          "the drag on a grain at rest in the slurry (3.01e-05 N; Stokes 2.04e-05 N)"))
      << ::testing::PrintToString(s.notes);
  // The file gives its clock: 2 min per model s, the inlet age 0.
  EXPECT_TRUE(has("softening clock 2 min per model s (given); age at the slot inlet 0 min (given)"))
      << ::testing::PrintToString(s.notes);
  EXPECT_DOUBLE_EQ(s.dem.adhesion.law.time_scale, 2.0);
  // Today's reading is one key away: the file's own 0.05 µm gives 0.95 grain weights.
  const auto old =
      design::load_design_file(std::string(FRACOPT_SOURCE_DIR) + "/designs/paper-base-case.json");
  EXPECT_NEAR(make_scene(old, f, 1, 1).bond->pull_off_over_weight(), 0.951, 1e-3);
}

// With face adhesion the scene also reports what holds a grain on a fracture face (the paper's
// base case, resting reading, F_vis,max 3e-4 N, reports/paper-calibration/). By hand: K =
// 3.12949e6 Pa; the face (R* = R = 0.2 mm, E* = 262.7 MPa against the paper's fracture model)
// rests where K π (Rδ − δ²/4) = 4/3 E* √R δ^{3/2}, δ = 1.57463e-7 m, at 3.09561e-4 N; pull-off
// 4 (KπR)³ / (27 (4/3 E* √R)²) = 4.5888e-5 N; the caps μ_w F = 0.194 F = 6.00549e-5 N and
// μ_r,w F R = 0.005 F · 2e-4 = 3.09561e-10 N m, the Stokes drag (3π · 0.02 · 4e-4 = 7.5398e-5
// N s/m) of a 0.7965 m/s slip and its torque at 0.020528 m/s: such a grain rolls.
TEST(Scene, ReportsWhatHoldsAGrainOnAFace) {
  auto d =
      design::load_design_file(std::string(FRACOPT_SOURCE_DIR) + "/designs/paper-base-case.json");
  d.proppant.coating.reference_overlap_m = {design::ReferenceOverlapRule::kResting, 0.0};
  d.proppant.coating.max_adhesion_force_N = 3e-4;
  Fidelity f = make_fidelity(d, design::FidelityPreset::kReference);
  f.stiffness_scale = 1.0;
  EXPECT_FALSE(make_scene(d, f, 1, 1).bond->face);  // the file's wall_adhesion is false
  d.proppant.coating.wall_adhesion = true;
  const Scene s = make_scene(d, f, 1, 1);
  ASSERT_TRUE(s.bond && s.bond->face);
  const FaceCheck& face = *s.bond->face;
  EXPECT_NEAR(face.rest_force_N / 3.09561e-4, 1.0, 1e-5);
  EXPECT_NEAR(face.pull_off_N / 4.5888e-5, 1.0, 1e-3);  // the closed form is O(δ/R) off
  EXPECT_NEAR(face.sliding_cap_N / 6.00549e-5, 1.0, 1e-5);
  EXPECT_NEAR(face.rolling_cap_Nm / 3.09561e-10, 1.0, 1e-5);
  ASSERT_TRUE(face.sliding_slip_m_s && face.rolling_slip_m_s);
  EXPECT_NEAR(*face.sliding_slip_m_s, 0.7965, 1e-4);
  EXPECT_NEAR(*face.rolling_slip_m_s, 0.020528, 1e-6);
  EXPECT_TRUE(std::any_of(s.notes.begin(), s.notes.end(), [](const std::string& n) {
    return n.find("face contact of a mean grain at full softening: rests at 0.00031 N") !=
               std::string::npos &&
           n.find(
               "rolls beyond 3.1e-10 N m (the Stokes drag's torque about the contact at a "
               "0.0205 m/s slip)") != std::string::npos;
  })) << ::testing::PrintToString(s.notes);
  // Without a rolling model nothing resists the roll.
  d.contact.rolling_model = design::RollingModel::kNone;
  const Scene free = make_scene(d, f, 1, 1);
  EXPECT_EQ(free.bond->face->rolling_cap_Nm, 0.0);
  EXPECT_TRUE(std::any_of(free.notes.begin(), free.notes.end(), [](const std::string& n) {
    return n.find("rolls freely") != std::string::npos;
  }));
}

// With the resting reading the fidelity's soft contacts keep what the reading defines: the
// adhesion at the pair's resting overlap (F_vis,max) and the bond's pull-off.
TEST(Fidelity, StiffnessReductionKeepsTheRestingReadingsForceAndPullOff) {
  auto d = flowing_design(true);
  d.proppant.coating.reference_overlap_m = {design::ReferenceOverlapRule::kResting, 0.0};
  Fidelity f = make_fidelity(d, design::FidelityPreset::kReference);
  f.stiffness_scale = 1.0;
  const Scene full = make_scene(d, f, 1, 1);
  f.stiffness_scale = 0.25;
  const Scene soft = make_scene(d, f, 1, 1);
  EXPECT_NEAR(soft.dem.particle.youngs / full.dem.particle.youngs, 0.25, 1e-12);
  EXPECT_NEAR(soft.bond->pull_off_N / full.bond->pull_off_N, 1.0, 1e-3);
  EXPECT_NEAR(full.bond->pull_off_N / (4.0 / 27.0 * 1e-4), 1.0, 2e-3);  // + 3δ/(4R*)
  // The equilibrium of each pair (bisection on Hertz − adhesion at full softening).
  auto resting_force = [](const Scene& sc) {
    const double r_star = 1e-4;
    const double e = sc.dem.particle.youngs;
    const double e_star = physics::effective_youngs(e, 0.25, e, 0.25);
    double lo = 1e-12, hi = 1e-5;
    for (int it = 0; it < 200; ++it) {
      const double mid = std::sqrt(lo * hi);
      const bool attract = physics::hertz_elastic_force(e_star, r_star, mid) <
                           physics::paper_adhesion_force(sc.dem.adhesion.k, r_star, mid, 1.0);
      (attract ? lo : hi) = mid;
    }
    return physics::paper_adhesion_force(sc.dem.adhesion.k, r_star, lo, 1.0);
  };
  EXPECT_NEAR(resting_force(full) / 1e-4, 1.0, 1e-3);  // the reading's definition
  EXPECT_NEAR(resting_force(soft) / 1e-4, 1.0, 2e-3);  // kept to O(s^{-2/3} δ/R*)
}

TEST(Fidelity, SleepingIsOffInEveryPresetAndNeverInReference) {
  const auto d = flowing_design(true);
  for (auto preset : {design::FidelityPreset::kReference, design::FidelityPreset::kStandard,
                      design::FidelityPreset::kScreening}) {
    const Fidelity f = make_fidelity(d, preset);
    EXPECT_FALSE(f.sleeping);
    EXPECT_EQ(to_json(f).at("sleeping"), false);
    EXPECT_FALSE(make_scene(d, f, 1, 1).dem.sleep.enabled);
  }
  Fidelity on = make_fidelity(d, design::FidelityPreset::kStandard);
  on.sleeping = true;
  EXPECT_EQ(to_json(on).at("sleeping"), true);
  const Scene sc = make_scene(d, on, 1, 1);
  EXPECT_TRUE(sc.dem.sleep.enabled);
  // A tenth of the settle speed, 20 resolved contact times.
  EXPECT_NEAR(sc.dem.sleep.speed, 0.1 * d.bank.settle_speed_m_s, 1e-15);
  EXPECT_NEAR(sc.dem.sleep.dwell_s, 20.0 * on.steps_per_contact * sc.dem.dt, 1e-15);
}

}  // namespace
}  // namespace fracopt::sim
