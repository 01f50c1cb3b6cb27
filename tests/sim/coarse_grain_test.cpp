// Coarse graining (sim::Fidelity::coarse_grain): a parcel of k³ grains, k grain diameters across.
// What the scaling must keep, each against the grain it stands for: a free parcel's settling
// speed (the drag of its grains, not of a grain its size), the injected volume (in k³ fewer
// elements), and the contact and adhesive time scales, which grow by exactly k.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/hertz_mindlin.hpp"
#include "fracopt/sim/fidelity.hpp"
#include "fracopt/sim/scene.hpp"
#include "fracopt/sim/simulation.hpp"

#include "scene_json.hpp"
#include "still_settling.hpp"

namespace fracopt::sim {
namespace {

using testing::LastSnapshot;
using testing::schiller_naumann_terminal;
using testing::settling_design;
using testing::small_design;

double settling_speed(const design::Design& d) {
  const Scene scene = make_scene(d, make_fidelity(d), 1, 1);
  LastSnapshot last;
  const RunResult r = run_simulation(scene, &last);
  EXPECT_TRUE(r.ok) << r.failure;
  EXPECT_EQ(last.vy.size(), 1u);
  return last.vy.empty() ? 0.0 : -last.vy[0];
}

// A parcel of 8 grains of 0.4 mm is 0.8 mm across, with the drag of its 8 grains: it settles at
// the 0.4 mm grain's Schiller–Naumann speed (5.07 mm/s at 20 mPa s), where a 0.8 mm grain settles
// at 18.6 mm/s. The relaxation time m / k is the grain's (under 1.3 ms): 0.15 s is a hundred.
// The parcel's own volume lowers the void fraction it samples k³ times more than a grain's
// (about 1 − 0.4 V_p / V_cell: 0.991 against 0.999 in 3 × 2 × 2 mm cells), and Gidaspow's dilute
// branch multiplies the drag by ε^−2.65: about 2 % slower, measured 1.4 %.
TEST(CoarseGrain, AFreeParcelSettlesLikeItsGrainsNotLikeAGrainOfItsSize) {
  const double mu = 20e-3;
  const double grain = settling_speed(settling_design(20.0, 0.4, 1.0));
  const double parcel = settling_speed(settling_design(20.0, 0.4, 2.0));
  const double big_grain = settling_speed(settling_design(20.0, 0.8, 1.0));
  const double expected = schiller_naumann_terminal(4e-4, 2200, 1000, mu);
  EXPECT_NEAR(parcel, expected, 0.03 * expected);
  EXPECT_NEAR(parcel / grain, 1.0, 0.025);
  EXPECT_LT(parcel, grain);
  EXPECT_NEAR(big_grain, schiller_naumann_terminal(8e-4, 2200, 1000, mu), 0.03 * big_grain);
  EXPECT_GT(big_grain / parcel, 3.0) << "the parcel must not take the drag of a grain its size";
}

// A flowing slurry at 8 % for 0.2 s: the injector places the same volume of proppant whatever
// the element, so k³ fewer parcels than grains. Batches go in every 2r / U (2 ms for grains, 4 ms
// for parcels), and what is owed after the last one is not placed: up to 2 % of the parcels.
design::Design injecting_design(double coarse_grain) {
  return small_design(R"(
    "fluid": {"viscosity_mPa_s": 20},
    "proppant": {"coating": {"enabled": false}},
    "numerics": {"coarse_grain": )" +
                      std::to_string(coarse_grain) + R"(},
    "injection": {"velocity_m_s": 0.2, "concentration": 0.08, "inlet": {"y_min_mm": 0, "y_max_mm": 20},
                  "schedule": {"mode": "continuous", "duration_s": 0.2, "stop": "duration"}})");
}

TEST(CoarseGrain, ParcelsCarryTheInjectedVolumeInKCubedFewerElements) {
  RunResult by[2];
  const double k[2] = {1.0, 2.0};
  for (int i = 0; i < 2; ++i) {
    const auto d = injecting_design(k[i]);
    by[i] = run_simulation(
        make_scene(d, make_fidelity(d, design::FidelityPreset::kScreening), 3, 1), nullptr);
    ASSERT_TRUE(by[i].ok) << by[i].failure;
  }
  const double grains = static_cast<double>(by[0].injected);
  const double parcels = static_cast<double>(by[1].injected);
  ASSERT_GT(grains, 500.0);
  EXPECT_NEAR(8.0 * parcels / grains, 1.0, 0.03);
  EXPECT_NEAR(by[1].injected_volume_m3 / by[0].injected_volume_m3, 1.0, 0.03);
}

// Every limit on the DEM step is a time scale linear in the radius at fixed materials: the
// Hertz impact (∝ R at a given speed), the Rayleigh time (∝ R), and the adhesive resting contact
// (δ_eq ∝ R*, S = 1.5 K π R*, m ∝ R³: T ∝ R). So the step grows by k exactly, the coating's K is
// the design's, and the pull-off force grows by k² (the cluster's strength per unit area kept).
TEST(CoarseGrain, TheStepGrowsByKAndTheBondByKSquared) {
  const auto d = design::load_design_file(std::string(FRACOPT_SOURCE_DIR) +
                                          "/designs/calibration-quarter.json");
  for (const auto preset :
       {design::FidelityPreset::kReference, design::FidelityPreset::kScreening}) {
    Fidelity f = make_fidelity(d, preset);
    EXPECT_EQ(f.coarse_grain, 1.0) << "no preset coarse-grains";
    const Scene grains = make_scene(d, f, 1, 1);
    f.coarse_grain = 1.5;
    const Scene parcels = make_scene(d, f, 1, 1);
    EXPECT_NEAR(parcels.dem.dt / grains.dem.dt, 1.5, 1e-9);
    EXPECT_NEAR(parcels.dem.max_radius / grains.dem.max_radius, 1.5, 1e-12);
    EXPECT_EQ(parcels.dem.adhesion.k, grains.dem.adhesion.k);
    ASSERT_TRUE(parcels.injector && grains.injector);
    EXPECT_NEAR(parcels.injector->radius / grains.injector->radius, 1.5, 1e-12);
    EXPECT_EQ(parcels.coupling.coarse_grain, 1.5);
    EXPECT_EQ(grains.coupling.coarse_grain, 1.0);
    const double e_star =
        physics::effective_youngs(parcels.dem.particle.youngs, parcels.dem.particle.poisson,
                                  parcels.dem.particle.youngs, parcels.dem.particle.poisson);
    const double r = grains.injector->radius;
    EXPECT_NEAR(physics::adhesive_pull_off_force(parcels.dem.adhesion.k, 0.75 * r, e_star) /
                    physics::adhesive_pull_off_force(grains.dem.adhesion.k, 0.5 * r, e_star),
                1.5 * 1.5, 1e-9);
  }
}

TEST(CoarseGrain, TheFillKeepsItsVolumeInParcels) {
  const auto d = small_design(R"(
    "fluid": {"viscosity_mPa_s": 20},
    "proppant": {"coating": {"enabled": false}},
    "numerics": {"coarse_grain": 2},
    "injection": {"velocity_m_s": 0, "concentration": 0, "inlet": {"y_min_mm": 0, "y_max_mm": 20},
                  "schedule": {"mode": "continuous", "duration_s": 0.01}},
    "initial": {"fill": {"count": 300, "x_mm": [0, 30], "y_mm": [0, 6]}})");
  const Scene s = make_scene(d, make_fidelity(d), 1, 1);
  ASSERT_TRUE(s.fill.has_value());
  EXPECT_EQ(s.fill->count, 38u);  // 300 / 8 = 37.5, rounded
  EXPECT_NEAR(s.fill->radius, 4e-4, 1e-15);
}

TEST(CoarseGrain, TheDesignKeySetsItAndTheRecordNamesIt) {
  const auto d = settling_design(20.0, 0.4, 1.5);
  EXPECT_EQ(make_fidelity(d).coarse_grain, 1.5);
  EXPECT_EQ(make_fidelity(d, design::FidelityPreset::kReference).coarse_grain, 1.5);
  EXPECT_EQ(to_json(make_fidelity(d)).at("coarse_grain"), 1.5);
  EXPECT_EQ(to_json(make_fidelity(settling_design(20.0))).at("coarse_grain"), 1.0);
}

// The design key is checked with its pointer (tests/design/bad/parcel-not-below-width.json);
// a knob set in code, as `fracopt bench fidelity` sets it, is checked where the scene is made.
TEST(CoarseGrain, AParcelWiderThanTheSlotOrSmallerThanAGrainIsRefused) {
  const auto d = settling_design(20.0);
  for (const double k : {5.0, 0.5}) {
    Fidelity f = make_fidelity(d);
    f.coarse_grain = k;
    try {
      (void)make_scene(d, f, 1, 1);
      ADD_FAILURE() << "accepted coarse_grain " << k;
    } catch (const InputError& e) {
      EXPECT_NE(std::string(e.what()).find("coarse_grain"), std::string::npos) << e.what();
    }
  }
}

}  // namespace
}  // namespace fracopt::sim
