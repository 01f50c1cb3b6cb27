// `fracopt bench fidelity`: the speed-vs-accuracy study of DESIGN.md §3 on one calibration
// scene. Every variant runs the same design and seed; the CSV is rewritten after each run so a
// study killed part-way keeps what it measured, and --append picks it up from there: a variant
// already in the file for this scene, seed and knobs is not run again.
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

// The knob columns of a row as csv_line writes them: a row of the file is the same measurement
// as a variant only if these cells are equal, whatever fracopt version wrote the row.
std::string knob_cells(const sim::Fidelity& f) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s,%g,%g,%g,%.4g,%s",
                std::string(design::to_string(f.preset)).c_str(), f.stiffness_scale,
                f.rayleigh_fraction, f.steps_per_contact, f.cfd_dt_s,
                std::string(design::to_string(f.fluid_model)).c_str());
  return buf;
}

std::string csv_line(const Measured& m, const Measured* ref, const std::string& scene) {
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
                "%.2f,%.3g,%llu,%s",
                m.variant.name.c_str(), m.ok ? "ok" : "failed",
                std::string(design::to_string(f.preset)).c_str(), f.stiffness_scale, m.dem_dt_s,
                f.rayleigh_fraction, f.steps_per_contact, f.cfd_dt_s,
                std::string(design::to_string(f.fluid_model)).c_str(), m.c, m.placed,
                m.exited_fraction, static_cast<unsigned long long>(m.injected),
                static_cast<unsigned long long>(m.settled), m.clusters, m.largest, dc, dp, de,
                m.wall_s, speedup, static_cast<unsigned long long>(m.seed), scene.c_str());
  return buf;
}

constexpr const char* kHeader =
    "variant,status,preset,stiffness_scale,dem_dt_s,rayleigh_fraction,steps_per_contact,cfd_dt_s,"
    "fluid_model,pore_volume_ratio,placed_fraction,exited_fraction,injected,settled,clusters,"
    "largest_cluster,abs_dC,abs_dplaced,abs_dexited,wall_time_s,speedup_vs_reference,seed,scene";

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

// A fidelity.csv read back: the header and the rows, each as many cells as the header.
struct FidelityCsv {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  std::size_t column(const std::string& name) const {
    const auto it = std::find(header.begin(), header.end(), name);
    if (it == header.end())
      throw InputError(file.string() + ": line 1: expected a column named " + name);
    return static_cast<std::size_t>(it - header.begin());
  }
};

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

FidelityCsv read_fidelity_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read (run fracopt bench fidelity first)");
  FidelityCsv t;
  t.file = file;
  std::string line;
  std::getline(in, line);
  t.header = split_csv_line(line);
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::vector<std::string> cell = split_csv_line(line);
    if (cell.size() != t.header.size())
      throw InputError(file.string() + ": line " + std::to_string(row) + ": expected " +
                       std::to_string(t.header.size()) + " columns, found " +
                       std::to_string(cell.size()));
    t.rows.push_back(std::move(cell));
  }
  return t;
}

double number_cell(const FidelityCsv& t, std::size_t row, std::size_t col) {
  try {
    std::size_t used = 0;
    const double v = std::stod(t.rows[row][col], &used);
    if (used == t.rows[row][col].size()) return v;
  } catch (const std::logic_error&) {
  }
  throw InputError(t.file.string() + ": line " + std::to_string(row + 2) + ": column " +
                   t.header[col] + ": expected a number, found \"" + t.rows[row][col] + "\"");
}

// The chart of every ok row, each against the reference it was measured against when it ran.
void chart_from_csv(const FidelityCsv& t, const std::string& scene,
                    const std::filesystem::path& dir) {
  const std::size_t c_name = t.column("variant"), c_status = t.column("status"),
                    c_c = t.column("pore_volume_ratio"), c_dc = t.column("abs_dC"),
                    c_dx = t.column("abs_dexited"), c_dp = t.column("abs_dplaced"),
                    c_wall = t.column("wall_time_s"), c_seed = t.column("seed");
  std::vector<report::FidelityPoint> points;
  std::vector<std::pair<std::uint64_t, double>> reference_c;
  std::vector<std::uint64_t> seeds;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& cell = t.rows[r];
    if (cell[c_status] != "ok") continue;
    const auto seed = static_cast<std::uint64_t>(number_cell(t, r, c_seed));
    if (std::find(seeds.begin(), seeds.end(), seed) == seeds.end()) seeds.push_back(seed);
    points.push_back({cell[c_name], number_cell(t, r, c_wall), number_cell(t, r, c_dc),
                      number_cell(t, r, c_dx), number_cell(t, r, c_dp), seed});
    if (cell[c_name] == "reference") reference_c.emplace_back(seed, number_cell(t, r, c_c));
  }
  if (seeds.size() < 2)
    for (auto& p : points) p.seed = 0;
  draw_chart(points, reference_c, scene, dir);
}

// Which scene a row was measured on: FNV-1a (64 bit) of the design file's bytes. Any edit of
// the file, even one that changes nothing, makes its rows another scene's: --append then
// refuses rather than put two scenes' errors on one chart.
std::string scene_fingerprint(const std::string& design_path) {
  std::ifstream in(design_path, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;
  for (char ch; in.get(ch);) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

// The rows kept from an earlier fidelity.csv, and which of them measured what.
struct KeptRows {
  FidelityCsv csv;
  bool present = false;

  // The row measuring `v` with `seed` on this scene, if the file has one that ran to the end.
  std::optional<std::size_t> find(const sim::FidelityVariant& v, std::uint64_t seed) const {
    if (!present) return std::nullopt;
    const std::size_t c_name = csv.column("variant"), c_status = csv.column("status"),
                      c_seed = csv.column("seed"), c_preset = csv.column("preset");
    const std::string knobs = knob_cells(v.fidelity);
    for (std::size_t r = 0; r < csv.rows.size(); ++r) {
      const auto& cell = csv.rows[r];
      if (cell[c_name] != v.name || cell[c_status] != "ok") continue;
      if (number_cell(csv, r, c_seed) != static_cast<double>(seed)) continue;
      // preset, stiffness_scale, dem_dt_s, rayleigh_fraction, steps_per_contact, cfd_dt_s,
      // fluid_model: everything but the measured step must be what this variant asks for.
      const std::string row_knobs = cell[c_preset] + "," + cell[c_preset + 1] + "," +
                                    cell[c_preset + 3] + "," + cell[c_preset + 4] + "," +
                                    cell[c_preset + 5] + "," + cell[c_preset + 6];
      if (row_knobs == knobs) return r;
    }
    return std::nullopt;
  }
};

KeptRows keep_rows(const std::filesystem::path& file, const std::string& scene) {
  KeptRows k;
  if (!std::filesystem::exists(file)) return k;
  k.csv = read_fidelity_csv(file);
  k.present = true;
  const std::size_t c_scene = k.csv.column("scene");
  for (std::size_t r = 0; r < k.csv.rows.size(); ++r)
    if (k.csv.rows[r][c_scene] != scene)
      throw InputError(file.string() + ": line " + std::to_string(r + 2) +
                       ": --append: the row was measured on another scene (" +
                       k.csv.rows[r][c_scene] + ", this design is " + scene +
                       "); use another --out");
  const char* knobs[] = {
      "preset",   "stiffness_scale", "dem_dt_s", "rayleigh_fraction", "steps_per_contact",
      "cfd_dt_s", "fluid_model"};
  const std::size_t c_preset = k.csv.column("preset");
  for (std::size_t i = 0; i < std::size(knobs); ++i)
    if (c_preset + i >= k.csv.header.size() || k.csv.header[c_preset + i] != knobs[i])
      throw InputError(file.string() +
                       ": line 1: expected the knob columns preset .. fluid_model "
                       "in the order fracopt bench fidelity writes them");
  return k;
}

Measured measured_from_row(const KeptRows& k, std::size_t r, const sim::FidelityVariant& v,
                           std::uint64_t seed) {
  const FidelityCsv& t = k.csv;
  Measured m;
  m.variant = v;
  m.seed = seed;
  m.ok = true;
  m.c = number_cell(t, r, t.column("pore_volume_ratio"));
  m.placed = number_cell(t, r, t.column("placed_fraction"));
  m.exited_fraction = number_cell(t, r, t.column("exited_fraction"));
  m.wall_s = number_cell(t, r, t.column("wall_time_s"));
  m.dem_dt_s = number_cell(t, r, t.column("dem_dt_s"));
  return m;
}

}  // namespace

int bench_fidelity(const std::string& design_path, const std::string& out_dir, int threads,
                   const std::vector<std::string>& only, std::vector<std::uint64_t> seeds,
                   bool append) {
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
  const std::filesystem::path file = dir / "fidelity.csv";
  const std::string scene = scene_fingerprint(design_path);
  const KeptRows kept = append ? keep_rows(file, scene) : KeptRows{};
  std::filesystem::create_directories(dir);
  std::vector<std::string> lines;  // the kept rows first, as they were written
  if (kept.present)
    for (const auto& cell : kept.csv.rows) {
      std::string line;
      for (std::size_t k = 0; k < cell.size(); ++k) line += (k ? "," : "") + cell[k];
      lines.push_back(line);
    }
  std::vector<Measured> done;  // this run's rows, and the kept references they are measured by
  // Each row is measured against the reference of its own seed (the first run of that seed).
  const auto reference_of = [&](const Measured& m) -> const Measured& {
    for (const auto& x : done)
      if (x.seed == m.seed) return x;
    return m;
  };
  std::printf("scene %s (%s)\n", d.name.c_str(), scene.c_str());
  std::printf("%-30s %5s %8s %9s %9s %9s %8s %9s\n", "variant", "seed", "C", "|dC|", "|dexit|",
              "|dplace|", "wall_s", "speed-up");
  for (const std::uint64_t seed : seeds) {
    for (const auto& v : variants) {
      if (const auto row = kept.find(v, seed)) {
        // Measured before on this scene with these knobs: not run again. Only a reference is
        // needed here, as the baseline of this run's rows of its seed.
        if (v.name == "reference") done.push_back(measured_from_row(kept, *row, v, seed));
        std::printf("%-30s %5llu   kept from line %zu of %s\n", v.name.c_str(),
                    static_cast<unsigned long long>(seed), *row + 2, file.string().c_str());
        std::fflush(stdout);
        continue;
      }
      const sim::Scene sc = sim::make_scene(d, v.fidelity, seed, threads);
      const auto t0 = std::chrono::steady_clock::now();
      const sim::RunResult r = sim::run_simulation(sc, nullptr);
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
      lines.push_back(csv_line(m, &ref, scene));
      std::ostringstream csv;
      csv << kHeader << '\n';
      for (const auto& line : lines) csv << line << '\n';
      io::write_text_atomically(file, csv.str());
    }
  }
  chart_from_csv(read_fidelity_csv(file), d.name, dir);
  return 0;
}

int redraw_fidelity_chart(const std::string& out_dir, const std::string& scene) {
  const std::filesystem::path dir(out_dir);
  chart_from_csv(read_fidelity_csv(dir / "fidelity.csv"), scene, dir);
  return 0;
}

}  // namespace fracopt::cli
