#include "fracopt/io/simulation_output.hpp"

#include <stdexcept>

#include "fracopt/design/variables.hpp"
#include "fracopt/metrics/transport_stages.hpp"

namespace fracopt::io {

Summary make_summary(const sim::Scene& scene, const sim::RunResult& r) {
  Summary s;
  s.design = scene.name;
  s.status = !r.ok ? RunStatus::failed : r.interrupted ? RunStatus::interrupted : RunStatus::ok;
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
  s.fidelity["seed"] = scene.seed;
  s.fidelity["threads"] = scene.dem.threads;
  s.wall_time_s = r.wall_time_s;
  s.steps = {r.dem_steps, r.cfd_steps};
  s.diagnostics = r.diagnostics;
  const auto& t = r.timing;
  s.timing = TimingSummary{t.dem_neighbour_s, t.dem_forces_s, t.dem_other_s, t.fluid_s,
                           t.coupling_s,      t.observers_s,  t.other_s};
  return s;
}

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
  writer_ = std::make_unique<ResultsWriter>(path_, design_json_, std::string(design::kSchema), g);
}

void ResultsObserver::on_series(const sim::SeriesPoint& p) {
  writer_->append_series(
      {p.time_s, p.injected, p.settled, p.exited, p.bank_height_m, p.pore_volume_ratio});
}

void ResultsObserver::on_snapshot(const sim::SnapshotView& s) {
  const ParticleSnapshotView particles{s.x,  s.y,      s.z,     s.vx,     s.vy,
                                       s.vz, s.radius, s.age_s, s.cluster};
  if (s.has_fluid) {
    const FluidSnapshotView fluid{s.ux, s.uy, s.uz, s.pressure, s.void_fraction};
    writer_->write_snapshot(s.time_s, particles, &fluid);
  } else {
    writer_->write_snapshot(s.time_s, particles, nullptr);
  }
}

void ResultsObserver::finish(const Summary& summary) {
  if (!writer_) throw std::logic_error("ResultsObserver::finish before the run started");
  writer_->write_summary(summary);
  writer_->close();
}

}  // namespace fracopt::io
