#pragma once
// A single particle settling in still fluid, and an observer that keeps the last snapshot: the
// settling tests of grains and of parcels (coarse_grain_test.cpp) share them.

#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "fracopt/sim/simulation.hpp"

#include "scene_json.hpp"

namespace fracopt::sim::testing {

// Keeps the last snapshot's particle velocities.
class LastSnapshot : public Observer {
 public:
  void on_start(const cfd::Grid*) override {}
  void on_series(const SeriesPoint&) override {}
  void on_snapshot(const SnapshotView& s) override {
    time_s = s.time_s;
    vx.assign(s.vx.begin(), s.vx.end());
    vy.assign(s.vy.begin(), s.vy.end());
    vz.assign(s.vz.begin(), s.vz.end());
    cluster.assign(s.cluster.begin(), s.cluster.end());
  }
  double time_s = 0.0;
  std::vector<double> vx, vy, vz;
  std::vector<std::int32_t> cluster;
};

// One particle (or parcel of coarse_grain³ grains) of `diameter_mm` grains released in still
// fluid mid-slot, far from the floor.
inline design::Design settling_design(double viscosity_mPa_s, double diameter_mm = 0.4,
                                      double coarse_grain = 1.0) {
  return small_design(R"(
    "fluid": {"viscosity_mPa_s": )" +
                      std::to_string(viscosity_mPa_s) + R"(},
    "proppant": {"diameter_mm": )" +
                      std::to_string(diameter_mm) +
                      R"(, "coating": {"enabled": false}},
    "numerics": {"coarse_grain": )" +
                      std::to_string(coarse_grain) + R"(},
    "injection": {"velocity_m_s": 0, "concentration": 0, "inlet": {"y_min_mm": 0, "y_max_mm": 20},
                  "schedule": {"mode": "continuous", "duration_s": 0.15}},
    "initial": {"fill": {"count": 1, "x_mm": [14, 16], "y_mm": [17, 19]}})");
}

// Terminal velocity from the force balance (ρ_p − ρ_f) V g = 3 π μ d v (1 + 0.15 Re^0.687)
// (Schiller–Naumann), solved by fixed-point iteration.
inline double schiller_naumann_terminal(double d, double rho_p, double rho_f, double mu) {
  double v = (rho_p - rho_f) * 9.81 * d * d / (18 * mu);
  for (int k = 0; k < 100; ++k) {
    const double re = rho_f * v * d / mu;
    v = (rho_p - rho_f) * 9.81 * d * d / (18 * mu * (1 + 0.15 * std::pow(re, 0.687)));
  }
  return v;
}

}  // namespace fracopt::sim::testing
