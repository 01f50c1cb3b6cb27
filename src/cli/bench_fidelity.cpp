// `fracopt bench fidelity`: the speed-vs-accuracy study of DESIGN.md §3 on one calibration
// scene. Every variant runs the same design and seed; the CSV is rewritten after each run so a
// study killed part-way keeps what it measured.
#include "bench_fidelity.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <optional>
#include <sstream>
#include <utility>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/io/atomic_file.hpp"
#include "fracopt/report/fidelity_chart.hpp"
#include "fracopt/sim/fidelity_study.hpp"
#include "fracopt/sim/scene.hpp"
#include "fracopt/sim/simulation.hpp"

namespace fracopt::cli {

namespace {

struct Measured {
  sim::FidelityVariant variant;
  bool ok = false;
  std::string failure;
  double c = 0.0, placed = 0.0, exited_fraction = 0.0, wall_s = 0.0, dem_dt_s = 0.0;
  std::size_t clusters = 0, largest = 0;
  std::uint64_t injected = 0, settled = 0, seed = 0;
};

std::string csv_line(const Measured& m, const Measured* ref) {
  const auto d = [&](double a, double b) {
    return ref && ref->ok && m.ok ? std::fabs(a - b) : NAN;
  };
  const double dc = d(m.c, ref ? ref->c : 0.0);
  const double dp = d(m.placed, ref ? ref->placed : 0.0);
  const double de = d(m.exited_fraction, ref ? ref->exited_fraction : 0.0);
  const double speedup = ref && m.wall_s > 0 ? ref->wall_s / m.wall_s : NAN;
  const auto& f = m.variant.fidelity;
  char buf[1024];
  std::snprintf(buf, sizeof buf,
                "%s,%s,%s,%g,%.4g,%g,%g,%.4g,%s,%.6f,%.6f,%.6f,%llu,%llu,%zu,%zu,%.6g,%.6g,%.6g,"
                "%.2f,%.3g,%llu",
                m.variant.name.c_str(), m.ok ? "ok" : "failed",
                std::string(design::to_string(f.preset)).c_str(), f.stiffness_scale, m.dem_dt_s,
                f.rayleigh_fraction, f.steps_per_contact, f.cfd_dt_s,
                std::string(design::to_string(f.fluid_model)).c_str(), m.c, m.placed,
                m.exited_fraction, static_cast<unsigned long long>(m.injected),
                static_cast<unsigned long long>(m.settled), m.clusters, m.largest, dc, dp, de,
                m.wall_s, speedup, static_cast<unsigned long long>(m.seed));
  return buf;
}

constexpr const char* kHeader =
    "variant,status,preset,stiffness_scale,dem_dt_s,rayleigh_fraction,steps_per_contact,cfd_dt_s,"
    "fluid_model,pore_volume_ratio,placed_fraction,exited_fraction,injected,settled,clusters,"
    "largest_cluster,abs_dC,abs_dplaced,abs_dexited,wall_time_s,speedup_vs_reference,seed";

// The noise floor: how far the reference itself moves from seed to seed. A variant's error
// below it cannot be told from a change of seed.
std::optional<double> seed_scatter(const std::vector<std::pair<std::uint64_t, double>>& ref_c) {
  std::optional<double> scatter;
  for (const auto& a : ref_c)
    for (const auto& b : ref_c)
      if (a.first < b.first)
        scatter = std::max(scatter.value_or(0.0), std::fabs(a.second - b.second));
  return scatter;
}

void draw_chart(const std::vector<report::FidelityPoint>& points,
                const std::vector<std::pair<std::uint64_t, double>>& reference_c,
                const std::string& scene, const std::filesystem::path& dir) {
  const std::optional<double> scatter = seed_scatter(reference_c);
  if (scatter) std::printf("reference's seed-to-seed |dC| (the noise floor): %.4f\n", *scatter);
  const report::ChartImage img =
      report::Gnuplot().draw(report::fidelity_chart(points, scene, scatter));
  if (img.error) {
    std::cerr << "fracopt bench fidelity: chart not drawn: " << *img.error << '\n';
  } else {
    io::write_text_atomically(dir / "fidelity.png", img.content);
  }
}

}  // namespace

int bench_fidelity(const std::string& design_path, const std::string& out_dir, int threads,
                   const std::vector<std::string>& only, std::vector<std::uint64_t> seeds) {
  const design::Design d = design::load_design_file(design_path);
  if (seeds.empty()) seeds.push_back(d.numerics.seed);
  std::vector<sim::FidelityVariant> variants = sim::fidelity_variants(d);
  if (!only.empty()) {
    std::vector<sim::FidelityVariant> kept;
    for (const auto& v : variants) {
      if (v.name == "reference" || std::find(only.begin(), only.end(), v.name) != only.end())
        kept.push_back(v);
    }
    for (const auto& name : only) {
      const bool known = std::any_of(variants.begin(), variants.end(),
                                     [&](const auto& v) { return v.name == name; });
      if (!known) throw InputError("fracopt bench fidelity: --only: no variant named " + name);
    }
    variants = kept;
  }
  const std::filesystem::path dir(out_dir);
  std::filesystem::create_directories(dir);
  std::vector<Measured> done;
  // Each row is measured against the reference of its own seed (the first run of that seed).
  const auto reference_of = [&](const Measured& m) -> const Measured& {
    for (const auto& x : done)
      if (x.seed == m.seed) return x;
    return m;
  };
  std::printf("%-30s %5s %8s %9s %9s %9s %8s %9s\n", "variant", "seed", "C", "|dC|", "|dexit|",
              "|dplace|", "wall_s", "speed-up");
  for (const std::uint64_t seed : seeds) {
    for (const auto& v : variants) {
      const sim::Scene scene = sim::make_scene(d, v.fidelity, seed, threads);
      const auto t0 = std::chrono::steady_clock::now();
      const sim::RunResult r = sim::run_simulation(scene, nullptr);
      Measured m;
      m.variant = v;
      m.seed = seed;
      m.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      m.ok = r.ok;
      m.failure = r.failure;
      m.c = r.bank.pore_volume_ratio;
      m.placed = r.placed_fraction;
      m.injected = r.injected;
      m.settled = r.settled;
      m.exited_fraction = r.injected ? static_cast<double>(r.exited) / r.injected : 0.0;
      m.clusters = r.clusters.count;
      m.largest = r.clusters.largest;
      m.dem_dt_s = r.dem_dt_s;
      done.push_back(m);
      const Measured& ref = reference_of(m);
      const double speed = m.wall_s > 0 ? ref.wall_s / m.wall_s : 0.0;
      std::printf("%-30s %5llu %8.4f %9.4f %9.4f %9.4f %8.1f %8.2fx%s\n", v.name.c_str(),
                  static_cast<unsigned long long>(seed), m.c, std::fabs(m.c - ref.c),
                  std::fabs(m.exited_fraction - ref.exited_fraction),
                  std::fabs(m.placed - ref.placed), m.wall_s, speed,
                  m.ok ? "" : ("  FAILED: " + m.failure).c_str());
      std::fflush(stdout);
      std::ostringstream csv;
      csv << kHeader << '\n';
      for (const auto& x : done) csv << csv_line(x, &reference_of(x)) << '\n';
      io::write_text_atomically(dir / "fidelity.csv", csv.str());
    }
  }
  std::vector<report::FidelityPoint> points;
  std::vector<std::pair<std::uint64_t, double>> reference_c;
  for (const auto& m : done) {
    if (!m.ok) continue;
    const Measured& ref = reference_of(m);
    points.push_back({m.variant.name, m.wall_s, std::fabs(m.c - ref.c),
                      std::fabs(m.exited_fraction - ref.exited_fraction),
                      std::fabs(m.placed - ref.placed), seeds.size() > 1 ? m.seed : 0});
    if (m.variant.name == "reference") reference_c.emplace_back(m.seed, m.c);
  }
  draw_chart(points, reference_c, d.name, dir);
  return 0;
}

int redraw_fidelity_chart(const std::string& out_dir, const std::string& scene) {
  const std::filesystem::path dir(out_dir);
  const std::filesystem::path file = dir / "fidelity.csv";
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read (run fracopt bench fidelity first)");
  const auto split = [](const std::string& line) {
    std::vector<std::string> out;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
    return out;
  };
  std::string line;
  std::getline(in, line);
  const std::vector<std::string> header = split(line);
  const auto column = [&](const std::string& name) -> std::size_t {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw InputError(file.string() + ": line 1: expected a column named " + name);
    return static_cast<std::size_t>(it - header.begin());
  };
  const std::size_t c_name = column("variant"), c_status = column("status"),
                    c_c = column("pore_volume_ratio"), c_dc = column("abs_dC"),
                    c_dx = column("abs_dexited"), c_dp = column("abs_dplaced"),
                    c_wall = column("wall_time_s"), c_seed = column("seed");
  std::vector<report::FidelityPoint> points;
  std::vector<std::pair<std::uint64_t, double>> reference_c;
  std::vector<std::uint64_t> seeds;
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    const std::vector<std::string> cell = split(line);
    if (cell.size() != header.size())
      throw InputError(file.string() + ": line " + std::to_string(row) + ": expected " +
                       std::to_string(header.size()) + " columns, found " +
                       std::to_string(cell.size()));
    if (cell[c_status] != "ok") continue;
    try {
      const std::uint64_t seed = std::stoull(cell[c_seed]);
      if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
      points.push_back({cell[c_name], std::stod(cell[c_wall]), std::stod(cell[c_dc]),
                        std::stod(cell[c_dx]), std::stod(cell[c_dp]), seed});
      if (cell[c_name] == "reference") reference_c.emplace_back(seed, std::stod(cell[c_c]));
    } catch (const std::logic_error&) {
      throw InputError(file.string() + ": line " + std::to_string(row) +
                       ": expected numbers in the seed, C, error and wall-time columns");
    }
  }
  if (seeds.size() < 2)
    for (auto& p : points) p.seed = 0;
  draw_chart(points, reference_c, scene, dir);
  return 0;
}

}  // namespace fracopt::cli
