#pragma once
/// @file
/// @brief The coupled CFD-DEM time loop of one evaluation and what it hands back.
///
/// One fluid step of cfd_dt holds `substeps` DEM steps (DESIGN.md §2 "Coupling"):
///   void fraction → fluid at the particles → exchange fields → fluid step (drag coefficient on
///   the momentum diagonal) → fluid at the particles again → DEM sub-steps with the drag
///   integrated exactly (physics::implicit_drag_velocity).
/// Observers see the state every series interval (settling, bank, C) and every snapshot interval
/// (particles and fluid). Nothing here prints: progress goes through a callback.

#include <cstdint>
#include <functional>
#include <span>
#include <string>
#include <vector>

#include "fracopt/cfd/grid.hpp"
#include "fracopt/design/state_archive.hpp"
#include "fracopt/metrics/clusters.hpp"
#include "fracopt/metrics/sandbank.hpp"
#include "fracopt/metrics/transport_stages.hpp"
#include "fracopt/sim/objective_average.hpp"
#include "fracopt/sim/scene.hpp"

namespace fracopt::sim {

/// @brief One row of the time series.
struct SeriesPoint {
  double time_s = 0.0;
  std::uint64_t injected = 0, settled = 0, exited = 0, in_flight = 0;
  double bank_height_m = 0.0;      ///< highest column of the bank [m]
  double bank_length_m = 0.0;      ///< g_R − g_L extent [m]
  double pore_volume_ratio = 0.0;  ///< C at this time
  double pore_score = 0.0;         ///< S = V_h / (V_t + V_ref) at this time
  std::uint64_t contacts = 0;
};

/// @brief Particle and fluid state at one instant; spans valid only during the callback.
struct SnapshotView {
  double time_s = 0.0;
  std::span<const double> x, y, z, vx, vy, vz, radius, age_s;
  std::span<const std::int32_t> cluster;  ///< adhesive cluster label, −1 outside any cluster
  bool has_fluid = false;
  std::span<const double> ux, uy, uz, pressure, void_fraction;  ///< per fluid cell
};

/// @brief Receives observations as the run goes (e.g. the results-file writer).
class Observer {
 public:
  virtual ~Observer() = default;
  /// @brief Before the first observation; `grid` is the fluid grid, null in a dry scene.
  virtual void on_start(const cfd::Grid* grid) = 0;
  virtual void on_series(const SeriesPoint& point) = 0;
  virtual void on_snapshot(const SnapshotView& snapshot) = 0;
  /// @brief Its state in a checkpoint, written after every observation the checkpoint covers
  /// (the results writer: its counters and the file so far). The default has none.
  virtual void save_state(state::StateWriter& /*writer*/) {}
  /// @brief Continue from a checkpoint: called instead of on_start, with what save_state wrote.
  virtual void load_state(state::StateReader& /*reader*/) {}
};

/// @brief What the progress line shows.
struct Progress {
  double time_s = 0.0;      ///< model time reached [s]
  double duration_s = 0.0;  ///< model time to reach [s]
  std::size_t particles = 0;
  double wall_s = 0.0;  ///< wall time so far [s]
  double eta_s = 0.0;   ///< estimated wall time left [s]
};

/// @brief Wall seconds of one run's time loop by phase (docs/profile.md). Each phase is timed
/// where it runs, none is a remainder, so their sum falls short of wall_time_s only by the loop's
/// own bookkeeping between the clock reads.
struct PhaseTimes {
  double dem_neighbour_s = 0.0;  ///< neighbour-list builds and particle re-sorts [s]
  double dem_forces_s = 0.0;     ///< contact, wall and adhesion forces and the integration [s]
  double dem_other_s = 0.0;      ///< rest of the DEM step: outlet removal, injection, softening [s]
  double fluid_s = 0.0;          ///< the fluid step, pressure solve included [s]
  /// void fraction, fluid at the particles, exchange fields, momentum correction [s]
  double coupling_s = 0.0;
  /// series (settling, bank, C), snapshots with cluster labels, the observer's writes [s]
  double observers_s = 0.0;
  double other_s = 0.0;  ///< health checks, the steady test, the progress callback [s]
  /// @brief The sum of every phase [s].
  double total_s() const {
    return dem_neighbour_s + dem_forces_s + dem_other_s + fluid_s + coupling_s + observers_s +
           other_s;
  }
};

/// @brief The outcome of one evaluation.
struct RunResult {
  bool ok = true;
  std::string failure;  ///< what failed and when (empty when ok)
  /// true: sim::stop_signal() ended the run before its duration; what exists is consistent
  /// (the last full step), but it is not the run the design asked for.
  bool interrupted = false;
  double end_time_s = 0.0;
  metrics::Sandbank bank;  ///< at the end: C and the pore score of the last instant
  RunPlan plan;            ///< the planned end and averaging window (scene.plan)
  /// C and the pore score averaged over the final window (objective_average.hpp)
  TimeAverage average;
  metrics::ClusterStats clusters;  ///< adhesive clusters of ≥ 2 particles at the end
  metrics::StageDetection stages;
  std::vector<SeriesPoint> series;
  std::uint64_t injected = 0, settled = 0, exited = 0, in_flight = 0;
  double injected_volume_m3 = 0.0;
  double placed_fraction = 0.0;  ///< settled / injected particle volume
  double wall_time_s = 0.0;
  PhaseTimes timing;  ///< where wall_time_s went
  std::uint64_t dem_steps = 0, cfd_steps = 0;
  double dem_dt_s = 0.0, cfd_dt_s = 0.0;
  std::uint64_t clamped_cell_steps = 0;  ///< fluid steps × cells where ε hit the floor
  std::vector<std::string> diagnostics;
  /// Model time of the checkpoint this run continued from; negative for a run from t = 0. Not
  /// part of the summary (a resumed run's summary is the uninterrupted run's).
  double resumed_from_s = -1.0;
  std::uint64_t checkpoints = 0;  ///< checkpoints this process wrote
};

/// @brief A run's result so far, for checkpoints (design/state_archive.hpp): a member added to
/// RunResult gets its line here. bank, clusters, stages and average are left out: finish()
/// computes them from the rest at the end (average from the loop's ObjectiveAverageState); plan
/// is the scene's. resumed_from_s and checkpoints belong to one process.
inline constexpr std::size_t kRunResultSize = 872;  // see the static_assert below
template <class Ar>
void checkpoint_fields(Ar& ar, RunResult& r) {
  ar("ok", r.ok);
  ar("failure", r.failure);
  ar("interrupted", r.interrupted);
  ar("end_time_s", r.end_time_s);
  ar("series", r.series);
  ar("injected", r.injected);
  ar("settled", r.settled);
  ar("exited", r.exited);
  ar("in_flight", r.in_flight);
  ar("injected_volume_m3", r.injected_volume_m3);
  ar("placed_fraction", r.placed_fraction);
  ar("wall_time_s", r.wall_time_s);
  ar("timing", r.timing);
  ar("dem_steps", r.dem_steps);
  ar("cfd_steps", r.cfd_steps);
  ar("dem_dt_s", r.dem_dt_s);
  ar("cfd_dt_s", r.cfd_dt_s);
  ar("clamped_cell_steps", r.clamped_cell_steps);
  ar("diagnostics", r.diagnostics);
  static_assert(state::SizeIs<sizeof(RunResult), kRunResultSize>::value,
                "a member was added to RunResult: list it above and update kRunResultSize");
}

/// @brief When a run writes checkpoints (docs/robustness.md "Checkpoints") and the one it
/// continues from. A checkpoint is taken between fluid steps, after the observations of the step;
/// taking one changes nothing in the run.
struct Checkpointing {
  double every_model_s = 0.0;  ///< each time model time reaches a multiple of this [s]; 0: never
  double every_wall_s = 0.0;   ///< once this much wall time passed since the last [s]; 0: never
  bool on_signal = true;       ///< a last one when sim::stop_signal() ends the run
  /// Writes one checkpoint at model time t [s]: the envelope and identity, then `fields` (the
  /// run's records).
  std::function<void(double t, const std::function<void(state::StateWriter&)>& fields)> save;
  /// Non-null: continue from this checkpoint (envelope and identity checked, the reader at the
  /// run's first record) instead of from t = 0. Throws InputError if its records do not fit.
  state::StateReader* resume = nullptr;
};

/// @brief Run the scene to its duration (or until it fails, or, with steady_stop, is steady, or
/// sim::stop_signal() is set: then it ends after the fluid step in flight, `interrupted`).
/// @param observer  may be null
/// @param progress  may be empty; called about once per wall-clock second
/// @param checkpointing  may be null: no checkpoints
RunResult run_simulation(const Scene& scene, Observer* observer,
                         const std::function<void(const Progress&)>& progress = {},
                         const Checkpointing* checkpointing = nullptr);

}  // namespace fracopt::sim
