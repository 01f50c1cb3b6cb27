#include "fracopt/io/simulation_output.hpp"

#include <cerrno>
#include <cstring>
#include <stdexcept>
#include <system_error>

#include <H5Cpp.h>

#include "fracopt/design/enums.hpp"
#include "fracopt/design/errors.hpp"
#include "fracopt/design/state_archive.hpp"
#include "fracopt/design/variables.hpp"
#include "fracopt/io/atomic_file.hpp"
#include "fracopt/metrics/transport_stages.hpp"

namespace fracopt::io {

nlohmann::ordered_json formulation_json(const sim::Scene& scene) {
  nlohmann::ordered_json f;
  f["outline"] = design::to_string(scene.bank.outline);
  f["score"] = "V_h / (V_t + V_ref)";
  f["reference_volume_m3"] = scene.bank.reference_volume_m3;
  f["average_window"] = scene.plan.window_rule;
  f["window_s"] = scene.plan.window_s;
  f["samples_planned"] = scene.plan.samples;
  f["settle_rule"] = design::to_string(scene.settle.rule);
  if (scene.settle.rule == design::SettleRule::kDisplacement) {
    f["settle_displacement_m"] = scene.settle.displacement_m;
    f["settle_window_s"] = scene.settle.window_s;
  } else {
    f["settle_speed_m_s"] = scene.settle.speed_m_s;
    f["settle_dwell_s"] = scene.settle.dwell_s;
  }
  f["stop_rule"] = scene.plan.stop_rule;
  f["last_pulse_end_s"] = scene.plan.last_pulse_end_s;
  f["planned_end_s"] = scene.plan.end_s;
  return f;
}

ObjectiveSummary make_objective_summary(const sim::Scene& scene, const sim::RunResult& r) {
  ObjectiveSummary o;
  o.pore_score = r.bank.pore_score;
  o.pore_volume_m3 = r.bank.pore_volume_m3;
  o.reference_volume_m3 = r.bank.reference_volume_m3;
  o.end_time_s = r.end_time_s;
  o.window_start_s = r.average.window_start_s;
  o.window_end_s = r.average.window_end_s;
  o.samples = r.average.samples;
  o.pore_volume_ratio_mean = r.average.pore_volume_ratio_mean;
  o.pore_volume_ratio_std = r.average.pore_volume_ratio_std;
  o.pore_score_mean = r.average.pore_score_mean;
  o.pore_score_std = r.average.pore_score_std;
  o.formulation = formulation_json(scene);
  return o;
}

Summary make_summary(const sim::Scene& scene, const sim::RunResult& r) {
  Summary s;
  s.design = scene.name;
  s.status = !r.ok ? RunStatus::kFailed : r.interrupted ? RunStatus::kInterrupted : RunStatus::kOk;
  s.pore_volume_ratio = r.bank.pore_volume_ratio;
  if (r.bank.has_bank) {
    s.bank.left_m = r.bank.left_m;
    s.bank.right_m = r.bank.right_m;
    s.bank.equilibrium_height_m = r.bank.equilibrium_height_m;
  }
  s.bank.volume_m3 = r.bank.volume_m3;
  s.bank.particle_volume_m3 = r.bank.particle_volume_m3;
  s.bank.columns_x_m = r.bank.columns_x_m;
  s.bank.height_m = r.bank.height_m;
  s.particles.injected = r.injected;
  s.particles.settled = r.settled;
  s.particles.exited = r.exited;
  s.particles.in_flight = r.in_flight;
  s.particles.clusters = r.clusters.count;
  for (const auto& st : r.stages.stages) {
    s.stages.push_back({std::string(metrics::to_string(st.stage)), st.start_s});
  }
  s.fidelity = nlohmann::ordered_json(sim::to_json(scene.fidelity));
  s.fidelity["dem_dt_used_s"] = r.dem_dt_s;
  s.fidelity["cfd_dt_used_s"] = r.cfd_dt_s;
  s.fidelity["substeps"] = scene.substeps;
  s.fidelity["drag"] = std::string(design::to_string(scene.coupling.drag));
  s.fidelity["fluid_force"] = std::string(design::to_string(scene.coupling.fluid_force));
  s.fidelity["seed"] = scene.seed;
  s.fidelity["threads"] = scene.dem.threads;
  s.wall_time_s = r.wall_time_s;
  s.steps = {r.dem_steps, r.cfd_steps};
  s.diagnostics = r.diagnostics;
  s.objective = make_objective_summary(scene, r);
  const auto& t = r.timing;
  s.timing = TimingSummary{t.dem_neighbour_s, t.dem_forces_s, t.dem_other_s, t.fluid_s,
                           t.coupling_s,      t.observers_s,  t.other_s};
  return s;
}

namespace {

// The reason the system gave, when the failed call left one: HDF5's own messages ("H5Dwrite
// failed") do not say that the disk is full.
std::string system_reason() {
  return errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : std::string();
}

// Runs one write of the results file. On failure the half-written <path>.partial is removed (a
// full disk is not left fuller, and no reader mistakes it for a run) unless it was never ours
// (`created` false: creating it failed, perhaps because another process holds it), and the
// failure becomes an OutputError naming the file and the reason.
template <class F>
void write_or_fail(const std::filesystem::path& path, std::unique_ptr<ResultsWriter>& writer,
                   bool created, const char* what, F&& f) {
  errno = 0;
  std::string detail;
  try {
    f();
    return;
  } catch (const H5::Exception& e) {
    detail = e.getDetailMsg();
  } catch (const std::runtime_error& e) {
    detail = e.what();
  }
  const std::string reason = system_reason();
  writer.reset();
  if (created) {
    std::error_code ec;
    std::filesystem::remove(partial_path(path), ec);
  }
  const std::string file = partial_path(path).string();
  throw OutputError((detail.rfind(file, 0) == 0 ? detail : file + ": " + what + ": " + detail) +
                    reason + (created ? "; the partial file was removed" : ""));
}

}  // namespace

ResultsObserver::ResultsObserver(std::filesystem::path path, const design::Design& design)
    : path_(std::move(path)), design_json_(design::design_json_with_variables(design).dump()) {}

ResultsObserver::~ResultsObserver() = default;

void ResultsObserver::on_start(const cfd::Grid* grid) {
  GridInfo g;
  if (grid) {
    g.shape = {static_cast<std::uint64_t>(grid->nx), static_cast<std::uint64_t>(grid->ny),
               static_cast<std::uint64_t>(grid->nz)};
    g.origin_m = grid->origin;
    g.spacing_m = grid->spacing;
  }
  write_or_fail(path_, writer_, false, "cannot create the results file", [&] {
    writer_ = std::make_unique<ResultsWriter>(path_, design_json_, std::string(design::kSchema), g);
  });
}

void ResultsObserver::on_series(const sim::SeriesPoint& p) {
  write_or_fail(path_, writer_, true, "cannot write the series", [&] {
    writer_->append_series(
        {p.time_s, p.injected, p.settled, p.exited, p.bank_height_m, p.pore_volume_ratio});
  });
}

void ResultsObserver::on_snapshot(const sim::SnapshotView& s) {
  const ParticleSnapshotView particles{s.x,  s.y,      s.z,     s.vx,     s.vy,
                                       s.vz, s.radius, s.age_s, s.cluster};
  const FluidSnapshotView fluid{s.ux, s.uy, s.uz, s.pressure, s.void_fraction};
  write_or_fail(path_, writer_, true, "cannot write a snapshot", [&] {
    writer_->write_snapshot(s.time_s, particles, s.has_fluid ? &fluid : nullptr);
  });
}

void ResultsObserver::save_state(state::StateWriter& w) {
  if (!writer_) throw std::logic_error("ResultsObserver::save_state before the run started");
  ResultsWriterState st;
  write_or_fail(path_, writer_, true, "cannot flush the results file", [&] {
    writer_->flush();
    st = writer_->state();
  });
  w("results.writer", st);
  w.file_bytes("results.file", partial_path(path_));
}

void ResultsObserver::load_state(state::StateReader& r) {
  ResultsWriterState st;
  r("results.writer", st);
  write_or_fail(path_, writer_, false, "cannot restore the results file",
                [&] { ResultsWriter::refuse_if_locked(path_); });
  r.file_bytes("results.file", partial_path(path_));
  write_or_fail(path_, writer_, true, "cannot continue the results file",
                [&] { writer_ = std::make_unique<ResultsWriter>(path_, st); });
}

void ResultsObserver::finish(const Summary& summary) {
  if (!writer_) throw std::logic_error("ResultsObserver::finish before the run started");
  write_or_fail(path_, writer_, true, "cannot finish the results file", [&] {
    writer_->write_summary(summary);
    writer_->close();
  });
}

}  // namespace fracopt::io
