#include "fracopt/sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <numbers>
#include <sstream>

#include "fracopt/cfd/coupling.hpp"
#include "fracopt/cfd/fluid.hpp"
#include "fracopt/dem/system.hpp"
#include "fracopt/design/state_archive.hpp"
#include "fracopt/metrics/settle_tracker.hpp"
#include "fracopt/sim/stop.hpp"

namespace fracopt::sim {

namespace {

using Clock = std::chrono::steady_clock;

template <class T>
std::span<const T> view(const dem::Column<T>& c) {
  return {c.data(), c.size()};
}

cfd::ParticleArrays particle_arrays(const dem::Particles& pa) {
  return {view(pa.x),  view(pa.y),  view(pa.z),     view(pa.vx),
          view(pa.vy), view(pa.vz), view(pa.radius)};
}

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

double seconds(Clock::duration d) {
  return std::chrono::duration<double>(d).count();
}

// Adds the wall time from construction to destruction to one phase.
class PhaseTimer {
 public:
  explicit PhaseTimer(double& phase_s) : phase_s_(phase_s), start_(Clock::now()) {}
  ~PhaseTimer() { phase_s_ += seconds(Clock::now() - start_); }
  PhaseTimer(const PhaseTimer&) = delete;
  PhaseTimer& operator=(const PhaseTimer&) = delete;

 private:
  double& phase_s_;
  Clock::time_point start_;
};

std::string at_time(double t) {
  std::ostringstream s;
  s.precision(4);
  s << " at t = " << t << " s";
  return s.str();
}

// The fluid's state handed to the particles: drag coefficient, fluid velocity, fluid force.
void load_particle_terms(const cfd::ParticleTerms& terms, dem::Particles& pa) {
  const std::size_t n = pa.size();
  for (std::size_t i = 0; i < n; ++i) {
    pa.drag_k[i] = terms.k[i];
    pa.ufx[i] = terms.fluid_velocity[0][i];
    pa.ufy[i] = terms.fluid_velocity[1][i];
    pa.ufz[i] = terms.fluid_velocity[2][i];
    pa.fext_x[i] = terms.fluid_force[0][i];
    pa.fext_y[i] = terms.fluid_force[1][i];
    pa.fext_z[i] = terms.fluid_force[2][i];
  }
}

// Still fluid: drag towards rest and buoyancy, with the void fraction of the particles.
void load_still_fluid_terms(const cfd::Coupling& coupling, cfd::Fluid& fluid,
                            std::vector<double>& eps, cfd::ParticleTerms& terms,
                            dem::Particles& pa) {
  const auto arrays = particle_arrays(pa);
  coupling.void_fraction(arrays, eps);
  fluid.set_void_fraction(eps);
  coupling.particle_terms(fluid, arrays, terms);
  load_particle_terms(terms, pa);
}

// "clusters: 190 (412 particles), largest 12; sizes 2–3: 150, 4–7: 35, 8–15: 5".
std::string describe_clusters(const metrics::ClusterStats& c) {
  std::ostringstream s;
  s << "clusters: " << c.count << " (" << c.particles_in_clusters << " particles), largest "
    << c.largest << "; sizes";
  const char* sep = " ";
  for (std::size_t k = 1; k < c.histogram.size(); ++k) {
    if (c.histogram[k] == 0) continue;
    s << sep << (std::size_t{1} << k) << "–" << ((std::size_t{1} << (k + 1)) - 1) << ": "
      << c.histogram[k];
    sep = ", ";
  }
  return s.str();
}

class Loop {
 public:
  Loop(const Scene& scene, Observer* observer, const std::function<void(const Progress&)>& cb,
       const Checkpointing* checkpointing)
      : scene_(scene),
        observer_(observer),
        progress_(cb),
        checkpointing_(checkpointing),
        system_(scene.dem),
        tracker_(scene.settle) {
    if (scene.fill) system_.fill_random(*scene.fill);
    if (scene.injector) system_.set_injector(*scene.injector);
    if (scene.fluid_role != FluidRole::kNone) {
      fluid_ = std::make_unique<cfd::Fluid>(scene.fluid);
      coupling_ = std::make_unique<cfd::Coupling>(*fluid_, scene.coupling);
      system_.set_coupling(true);
      // The fluid starts in the fill's void fraction. Left at the clear fluid's 1, the first
      // step reads the fill's appearance as a sink of (1 − ε)/dt in every filled cell, and the
      // pressure that answers it kicks the grains at tens of m/s (docs/cfd.md).
      coupling_->void_fraction(particle_arrays(system_.particles()), eps_);
      fluid_->reset_void_fraction(eps_);
    }
    result_.dem_dt_s = system_.dt();
    result_.cfd_dt_s = scene.cfd_dt_s;
    result_.diagnostics = scene.notes;
    const double fall = free_fall_speed(scene.dem.gravity, scene.dem.box[1]);
    speed_limit_ = 50.0 * std::max({fall, scene.injector ? scene.injector->velocity : 0.0, 0.1});
  }

  RunResult run() {
    start_ = Clock::now();
    auto last_report = start_;
    last_checkpoint_ = start_;
    const double end = scene_.duration_s;
    auto& timing = result_.timing;
    if (checkpointing_ && checkpointing_->resume) {
      restore(*checkpointing_->resume);
    } else {
      dem_start_ = system_.step_times();
      PhaseTimer timer(timing.observers_s);
      if (observer_) observer_->on_start(fluid_ ? &fluid_->grid() : nullptr);
      observe();
    }
    schedule_checkpoints();
    while (system_.time() < end - 0.5 * system_.dt()) {
      if (!coupled_step()) break;
      {
        PhaseTimer timer(timing.observers_s);
        observe();
      }
      PhaseTimer timer(timing.other_s);
      // Steady before the signal: a checkpoint taken below is resumed at the next step, so
      // everything this step decides comes before it.
      if (steady()) {
        result_.diagnostics.push_back("stopped early: bank steady" + at_time(system_.time()));
        break;
      }
      if (const int sig = stop_signal().load(); sig != 0) {
        if (checkpointing_ && checkpointing_->on_signal) save_checkpoint();
        result_.interrupted = true;
        result_.diagnostics.push_back("interrupted by signal " + std::to_string(sig) +
                                      at_time(system_.time()));
        break;
      }
      if (checkpoint_due()) save_checkpoint();
      const auto now = Clock::now();
      if (progress_ && now - last_report > std::chrono::seconds(1)) {
        last_report = now;
        const double wall = wall_before_ + seconds(now - start_);
        const double t = system_.time();
        progress_({t, end, system_.particles().size(), wall, t > 0 ? wall * (end - t) / t : 0.0});
      }
    }
    const dem::StepTimes& dem_end = system_.step_times();
    timing.dem_neighbour_s = dem_end.rebuild_s - dem_start_.rebuild_s;
    timing.dem_forces_s = dem_end.forces_s - dem_start_.forces_s;
    timing.dem_other_s = dem_end.other_s - dem_start_.other_s;
    finish(wall_before_ + seconds(Clock::now() - start_));
    return std::move(result_);
  }

  /// Every member that the next step or the summary reads, for checkpoints
  /// (design/state_archive.hpp). **A member added to the loop that outlives a step gets its line
  /// here**; those left out are named with the reason below.
  template <class Ar>
  void checkpoint_fields(Ar& ar) {
    ar("dem", system_);
    ar.same("fluid", static_cast<std::uint8_t>(fluid_ ? 1 : 0), "fluid (1) or none (0):");
    if (fluid_) ar("fluid", *fluid_);
    ar("eps", eps_);
    ar("terms", terms_);
    ar("fields", fields_);
    ar("correction", correction_);
    ar("settle", tracker_);
    ar("bank", bank_);
    ar("average", average_);
    ar("next_series", next_series_);
    ar("next_snapshot", next_snapshot_);
    ar("dem_start", dem_start_);
    ar("wall_s", wall_saved_);
    ar("result", result_);
    ar.same("observer", static_cast<std::uint8_t>(observer_ ? 1 : 0),
            "a results file (1) or none (0):");
    if (observer_) {
      if constexpr (Ar::loading())
        observer_->load_state(ar);
      else
        observer_->save_state(ar);
    }
    // Not stored: scene_, observer_, progress_, checkpointing_ (the caller's), coupling_ (built
    // from the scene, no state), speed_limit_ (from the scene), ids_ and settled_ (scratch of
    // record_series; settled_count_ too, set by update_bank for the same step), the wall clocks
    // start_, last_checkpoint_, next_checkpoint_s_.
    static_assert(
        state::SizeIs<sizeof(Loop) - sizeof(dem::System) - sizeof(RunResult), kLoopSize>::value,
        "a member was added to Loop: list it in checkpoint_fields (or say there why "
        "not) and update kLoopSize");
  }

 private:
  void restore(state::StateReader& reader) {
    checkpoint_fields(reader);
    reader.finish();  // nothing left over: a checkpoint of another fracopt is refused here
    wall_before_ = wall_saved_;
    result_.resumed_from_s = system_.time();
  }

  void schedule_checkpoints() {
    if (!checkpointing_ || checkpointing_->every_model_s <= 0) return;
    const double every = checkpointing_->every_model_s;
    const double t = system_.time() + 0.5 * system_.dt();
    next_checkpoint_s_ = (std::floor(t / every) + 1.0) * every;
  }

  bool checkpoint_due() {
    if (!checkpointing_ || !checkpointing_->save) return false;
    const auto& c = *checkpointing_;
    if (c.every_model_s > 0 && system_.time() + 0.5 * system_.dt() >= next_checkpoint_s_) {
      schedule_checkpoints();
      return true;
    }
    return c.every_wall_s > 0 && seconds(Clock::now() - last_checkpoint_) >= c.every_wall_s;
  }

  void save_checkpoint() {
    if (!checkpointing_ || !checkpointing_->save) return;
    wall_saved_ = wall_before_ + seconds(Clock::now() - start_);
    // The DEM clocks are read at the end of run(); what this process spent so far is saved.
    const dem::StepTimes& now = system_.step_times();
    const PhaseTimes kept = result_.timing;
    result_.timing.dem_neighbour_s = now.rebuild_s - dem_start_.rebuild_s;
    result_.timing.dem_forces_s = now.forces_s - dem_start_.forces_s;
    result_.timing.dem_other_s = now.other_s - dem_start_.other_s;
    checkpointing_->save(system_.time(), [this](state::StateWriter& w) { checkpoint_fields(w); });
    result_.timing = kept;
    ++result_.checkpoints;
    last_checkpoint_ = Clock::now();
  }

 private:
  // One fluid step with its DEM sub-steps; false when the run has failed.
  bool coupled_step() {
    auto& pa = system_.particles();
    auto& timing = result_.timing;
    auto t = Clock::now();
    // Adds the time since the last lap to a phase.
    const auto lap = [&t](double& phase_s) {
      const auto now = Clock::now();
      phase_s += seconds(now - t);
      t = now;
    };
    if (scene_.fluid_role == FluidRole::kSolved) {
      const auto arrays = particle_arrays(pa);
      const auto stats = coupling_->void_fraction(arrays, eps_);
      result_.clamped_cell_steps += static_cast<std::uint64_t>(stats.clamped_cells);
      fluid_->set_void_fraction(eps_);
      coupling_->particle_terms(*fluid_, arrays, terms_);
      coupling_->exchange_fields(arrays, terms_, fields_);
      // The momentum-corrected semi-implicit scheme (docs/cfd.md): K on the fluid's diagonal
      // keeps it stable in a packed bank; the correction from the last interval makes the
      // fluid's cumulative exchange equal to the particles' drag impulse.
      if (!correction_[0].empty()) fields_.force = correction_;
      lap(timing.coupling_s);
      fluid_->step(scene_.cfd_dt_s, fields_);
      ++result_.cfd_steps;
      lap(timing.fluid_s);
      coupling_->particle_terms(*fluid_, arrays, terms_);
      load_particle_terms(terms_, pa);
      pa.reset_drag_impulse();
    } else if (scene_.fluid_role == FluidRole::kStill) {
      load_still_fluid_terms(*coupling_, *fluid_, eps_, terms_, pa);
    }
    lap(timing.coupling_s);
    // The DEM phases come from the engine's own clocks (run() takes them at the end).
    for (std::uint64_t k = 0; k < scene_.substeps; ++k) system_.step();
    result_.dem_steps += scene_.substeps;
    // Grains that left during the sub-steps are dropped before anyone reads the arrays (their
    // drag impulse goes with them, as it did when each exit rebuilt at once).
    system_.flush_removals();
    t = Clock::now();
    if (scene_.fluid_role == FluidRole::kSolved) {
      coupling_->momentum_correction(*fluid_, particle_arrays(pa), view(pa.jx), view(pa.jy),
                                     view(pa.jz), scene_.cfd_dt_s, correction_);
    }
    lap(timing.coupling_s);
    const bool ok = healthy();
    lap(timing.other_s);
    return ok;
  }

  bool healthy() {
    const auto& pa = system_.particles();
    const std::size_t n = pa.size();
    double vmax2 = 0.0;
    bool finite = true;
    for (std::size_t i = 0; i < n; ++i) {
      const double v2 = pa.vx[i] * pa.vx[i] + pa.vy[i] * pa.vy[i] + pa.vz[i] * pa.vz[i];
      finite = finite && std::isfinite(v2) && std::isfinite(pa.x[i] + pa.y[i] + pa.z[i]);
      vmax2 = std::max(vmax2, v2);
    }
    if (!finite) return fail("non-finite particle position or velocity");
    if (vmax2 > speed_limit_ * speed_limit_) {
      std::ostringstream s;
      s << "particle speed " << std::sqrt(vmax2) << " m/s exceeds the blow-up bound "
        << speed_limit_ << " m/s";
      return fail(s.str());
    }
    if (fluid_ && scene_.fluid_role == FluidRole::kSolved) {
      for (int a = 0; a < 3; ++a) {
        for (double u : fluid_->cell_velocity(a)) {
          if (!std::isfinite(u)) return fail("non-finite fluid velocity");
        }
      }
    }
    const auto d = system_.diagnostics();
    if (d.max_overlap_ratio > kMaxOverlapRatio) {
      std::ostringstream s;
      s << "overlap " << d.max_overlap_ratio << " of the particle radius exceeds "
        << kMaxOverlapRatio;
      return fail(s.str());
    }
    return true;
  }

  bool fail(const std::string& what) {
    result_.ok = false;
    result_.failure = what + at_time(system_.time());
    return false;
  }

  void observe() {
    double& next_series = next_series_;
    double& next_snapshot = next_snapshot_;
    const double t = system_.time();
    const double eps_t = 0.5 * system_.dt();
    const bool last = t >= scene_.duration_s - eps_t || !result_.ok;
    const bool series_due = t + eps_t >= next_series || last;
    // An instant of the final window's average is due (several when a fluid step spans them).
    bool average_due = false;
    const RunPlan& plan = scene_.plan;
    while (average_.next_sample <= plan.samples &&
           t + eps_t >= sample_time(plan, average_.next_sample)) {
      average_due = true;
      ++average_.next_sample;
    }
    if (series_due || average_due) {
      update_bank(t);
      if (average_due) add_sample(average_, t, bank_.pore_volume_ratio, bank_.pore_score);
    }
    if (series_due) {
      record_series(t);
      next_series += scene_.series_interval_s;
      while (next_series <= t + eps_t) next_series += scene_.series_interval_s;
    }
    if (observer_ && (t + eps_t >= next_snapshot || last)) {
      write_snapshot(t);
      next_snapshot += scene_.snapshot_interval_s;
      while (next_snapshot <= t + eps_t) next_snapshot += scene_.snapshot_interval_s;
    }
  }

  // Settling and the bank at t: the tracker sees every series row and every averaging instant.
  void update_bank(double t) {
    const auto& pa = system_.particles();
    const std::size_t n = pa.size();
    ids_.resize(n);
    settled_.resize(n);
    for (std::size_t i = 0; i < n; ++i) ids_[i] = static_cast<std::int64_t>(pa.id[i]);
    settled_count_ =
        tracker_.update(t, ids_, metrics::Positions{view(pa.x), view(pa.y), view(pa.z)},
                        view(pa.vx), view(pa.vy), view(pa.vz), settled_);
    const metrics::ParticleView pv{view(pa.x), view(pa.y), view(pa.z), view(pa.radius)};
    bank_ = metrics::compute_sandbank(pv, settled_, scene_.columns, scene_.bank);
  }

  void record_series(double t) {
    const std::size_t n = system_.particles().size();
    const std::size_t settled = settled_count_;
    const auto& flow = system_.flow();
    SeriesPoint row;
    row.time_s = t;
    row.injected = flow.injected;
    row.exited = exited();
    row.settled = settled;
    row.in_flight = n - settled;
    row.bank_height_m = bank_.max_height_m;
    row.bank_length_m = bank_.length_m;
    row.pore_volume_ratio = bank_.pore_volume_ratio;
    row.pore_score = bank_.pore_score;
    row.contacts = system_.contact_count();
    if (!result_.series.empty() && result_.series.back().time_s >= t) return;
    result_.series.push_back(row);
    if (observer_) observer_->on_series(row);
  }

  std::uint64_t exited() const {
    std::uint64_t e = 0;
    for (auto c : system_.flow().exited) e += c;
    return e;
  }

  std::vector<std::int32_t> cluster_labels() const {
    const auto c = system_.clusters();
    std::vector<std::int32_t> labels(c.label.size(), -1);
    for (std::size_t i = 0; i < labels.size(); ++i) {
      if (c.sizes[c.label[i]] >= 2) labels[i] = static_cast<std::int32_t>(c.label[i]);
    }
    return labels;
  }

  void write_snapshot(double t) {
    const auto& pa = system_.particles();
    const auto labels = cluster_labels();
    SnapshotView s;
    s.time_s = t;
    s.x = view(pa.x);
    s.y = view(pa.y);
    s.z = view(pa.z);
    s.vx = view(pa.vx);
    s.vy = view(pa.vy);
    s.vz = view(pa.vz);
    s.radius = view(pa.radius);
    s.age_s = view(pa.age);
    s.cluster = labels;
    std::vector<double> pressure;
    if (fluid_ && scene_.fluid_snapshots) {
      pressure = fluid_->cell_pressure();
      s.has_fluid = true;
      s.ux = fluid_->cell_velocity(0);
      s.uy = fluid_->cell_velocity(1);
      s.uz = fluid_->cell_velocity(2);
      s.pressure = pressure;
      s.void_fraction = fluid_->void_fraction();
    }
    observer_->on_snapshot(s);
  }

  // Steady once the schedule has ended and H and C have held still over the window.
  bool steady() const {
    const auto& f = scene_.fidelity;
    if (!f.steady_stop || result_.series.size() < 3) return false;
    const double t = system_.time();
    if (scene_.injector && t < scene_.injector->start_s + scene_.injector->duration_s) return false;
    const auto& last = result_.series.back();
    for (auto it = result_.series.rbegin(); it != result_.series.rend(); ++it) {
      if (last.time_s - it->time_s > f.steady_window_s) return true;
      const double dh = std::abs(it->bank_height_m - last.bank_height_m);
      const double dc = std::abs(it->pore_volume_ratio - last.pore_volume_ratio);
      if (dh > f.steady_tolerance * std::max(last.bank_height_m, 1e-9) || dc > f.steady_tolerance)
        return false;
    }
    return false;
  }

  void finish(double wall) {
    const auto& pa = system_.particles();
    result_.end_time_s = system_.time();
    result_.bank = bank_;
    result_.plan = scene_.plan;
    if (average_.taken == 0) {
      // Stopped (steady, failed, interrupted) before the window began: the last instant stands.
      add_sample(average_, result_.end_time_s, bank_.pore_volume_ratio, bank_.pore_score);
      result_.diagnostics.push_back(
          "time average: the run ended" + at_time(result_.end_time_s) +
          " before its final window began; the last instant stands for it (1 sample)");
    } else if (average_.taken < scene_.plan.samples) {
      result_.diagnostics.push_back("time average: " + std::to_string(average_.taken) + " of " +
                                    std::to_string(scene_.plan.samples) +
                                    " samples (the run ended" + at_time(result_.end_time_s) +
                                    " before its planned end)");
    }
    result_.average = time_average(scene_.plan, average_);
    const auto labels = cluster_labels();
    result_.clusters = metrics::cluster_statistics(labels);
    std::vector<double> t, h, l;
    for (const auto& r : result_.series) {
      t.push_back(r.time_s);
      h.push_back(r.bank_height_m);
      l.push_back(r.bank_length_m);
    }
    if (t.size() >= 3) result_.stages = metrics::detect_transport_stages(t, h, l);
    result_.injected = system_.flow().injected;
    result_.exited = exited();
    result_.settled = result_.series.empty() ? 0 : result_.series.back().settled;
    result_.in_flight = pa.size() - result_.settled;
    // Injected volume: every particle that entered, by the injector's mean radius (the size
    // spread is symmetric in radius, so this is exact in expectation) plus the initial fill.
    const double r_inj = scene_.injector ? scene_.injector->radius : 0.0;
    result_.injected_volume_m3 = static_cast<double>(result_.injected) * sphere_volume(r_inj);
    if (scene_.fill) {
      result_.injected_volume_m3 +=
          static_cast<double>(scene_.fill->count) * sphere_volume(scene_.fill->radius);
    }
    result_.placed_fraction =
        metrics::placed_fraction(bank_.settled_volume_m3, result_.injected_volume_m3);
    result_.wall_time_s = wall;
    for (const auto& d : bank_.diagnostics) result_.diagnostics.push_back("bank: " + d);
    for (const auto& d : result_.stages.diagnostics) result_.diagnostics.push_back("stages: " + d);
    if (result_.clusters.count > 0)
      result_.diagnostics.push_back(describe_clusters(result_.clusters));
    if (result_.clamped_cell_steps > 0) {
      result_.diagnostics.push_back("void fraction clamped to the floor in " +
                                    std::to_string(result_.clamped_cell_steps) + " cell-steps");
    }
    if (scene_.dem.sleep.enabled) {
      result_.diagnostics.push_back("sleeping: " + std::to_string(system_.asleep_count()) + " of " +
                                    std::to_string(pa.size()) + " asleep at the end; " +
                                    std::to_string(system_.sleeps()) + " sleeps, " +
                                    std::to_string(system_.wakes()) + " wakes");
    }
    if (!result_.ok) result_.diagnostics.push_back("failed: " + result_.failure);
  }

  static constexpr double kMaxOverlapRatio = 0.5;

  const Scene& scene_;
  Observer* observer_;
  const std::function<void(const Progress&)>& progress_;
  const Checkpointing* checkpointing_;
  dem::System system_;
  std::unique_ptr<cfd::Fluid> fluid_;
  std::unique_ptr<cfd::Coupling> coupling_;
  std::vector<double> eps_;
  cfd::ParticleTerms terms_;
  cfd::ExchangeFields fields_;
  std::array<std::vector<double>, 3> correction_;
  metrics::SettleTracker tracker_;
  std::vector<std::int64_t> ids_;
  std::vector<std::uint8_t> settled_;
  metrics::Sandbank bank_;
  std::size_t settled_count_ = 0;
  /// The time average's observer state: everything a checkpoint must keep of it.
  ObjectiveAverageState average_;
  RunResult result_;
  double speed_limit_ = 0.0;
  double next_series_ = 0.0, next_snapshot_ = 0.0;
  dem::StepTimes dem_start_{};  ///< the DEM clocks when the run began (t = 0)
  double wall_before_ = 0.0;    ///< wall seconds of the processes before this one [s]
  double wall_saved_ = 0.0;     ///< wall seconds at the checkpoint [s]
  Clock::time_point start_{}, last_checkpoint_{};
  double next_checkpoint_s_ = 0.0;
  static constexpr std::size_t kLoopSize = 1152;  // less System and RunResult
};

}  // namespace

RunResult run_simulation(const Scene& scene, Observer* observer,
                         const std::function<void(const Progress&)>& progress,
                         const Checkpointing* checkpointing) {
  Loop loop(scene, observer, progress, checkpointing);
  return loop.run();
}

}  // namespace fracopt::sim
