// `fracopt bench fidelity`: the speed-vs-accuracy study of DESIGN.md §3 on one calibration
// scene, as a command: the variants and their runs are sim::fidelity_study, the CSV is
// io::fidelity_csv; here they are put in order and printed. The CSV is rewritten after each run
// so a study killed part-way keeps what it measured, and --append picks it up from there.
#include "bench_fidelity.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <optional>
#include <utility>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/io/atomic_file.hpp"
#include "fracopt/io/fidelity_csv.hpp"
#include "fracopt/report/fidelity_chart.hpp"
#include "fracopt/sim/fidelity_study.hpp"

namespace fracopt::cli {

namespace {

void draw_chart(const std::vector<report::FidelityPoint>& points,
                const std::vector<std::pair<std::uint64_t, double>>& reference_c,
                const std::string& scene, const std::filesystem::path& dir) {
  const std::optional<double> scatter = sim::seed_scatter(reference_c);
  if (scatter) std::printf("reference's seed-to-seed |dC| (the noise floor): %.4f\n", *scatter);
  const report::ChartImage img =
      report::Gnuplot().draw(report::fidelity_chart(points, scene, scatter));
  if (img.error) {
    std::cerr << "fracopt bench fidelity: chart not drawn: " << *img.error << '\n';
  } else {
    io::write_text_atomically(dir / "fidelity.png", img.content);
  }
}

// The chart of every ok row, each against the reference it was measured against when it ran.
void chart_from_csv(const io::FidelityCsv& t, const std::string& scene,
                    const std::filesystem::path& dir) {
  std::vector<report::FidelityPoint> points;
  std::vector<std::pair<std::uint64_t, double>> reference_c;
  std::vector<std::uint64_t> seeds;
  for (const auto& p : io::ok_points(t)) {
    if (std::find(seeds.begin(), seeds.end(), p.seed) == seeds.end()) seeds.push_back(p.seed);
    points.push_back({p.variant, p.wall_s, p.abs_dc, p.abs_dexited, p.abs_dplaced, p.seed});
    if (p.variant == "reference") reference_c.emplace_back(p.seed, p.c);
  }
  if (seeds.size() < 2)
    for (auto& p : points) p.seed = 0;
  draw_chart(points, reference_c, scene, dir);
}

}  // namespace

int bench_fidelity(const std::string& design_path, const std::string& out_dir, int threads,
                   const std::vector<std::string>& only, std::vector<std::uint64_t> seeds,
                   bool append, const std::string& baseline) {
  const design::Design d = design::load_design_file(design_path);
  if (seeds.empty()) seeds.push_back(d.numerics.seed);
  const std::vector<sim::FidelityVariant> variants =
      sim::select_variants(sim::fidelity_variants(d), only, baseline);
  const std::filesystem::path dir(out_dir);
  const std::filesystem::path file = dir / "fidelity.csv";
  const std::string scene = io::scene_fingerprint(design_path);
  const io::KeptRows kept = append ? io::keep_rows(file, scene) : io::KeptRows{};
  std::filesystem::create_directories(dir);
  std::vector<std::string> lines = kept.lines();  // the kept rows first, in this version's columns
  std::vector<sim::FidelityMeasurement>
      done;  // this run's rows, and the kept references they are measured by
  // Each row is measured against the baseline of its own seed (run or kept first for the seed).
  const auto reference_of =
      [&](const sim::FidelityMeasurement& m) -> const sim::FidelityMeasurement& {
    for (const auto& x : done)
      if (x.seed == m.seed && x.variant.name == baseline) return x;
    return m;
  };
  std::printf("scene %s (%s)\n", d.name.c_str(), scene.c_str());
  std::printf("%-30s %5s %8s %9s %9s %9s %8s %8s %9s\n", "variant", "seed", "C", "|dC|", "|dexit|",
              "|dplace|", "wall_s", "cpu_s", "speed-up");
  for (const std::uint64_t seed : seeds) {
    for (const auto& v : variants) {
      if (const auto row = kept.find(v, seed)) {
        // Measured before on this scene with these knobs: not run again. Only a reference is
        // needed here, as the baseline of this run's rows of its seed.
        if (v.name == baseline) done.push_back(kept.measurement(*row, v, seed));
        std::printf("%-30s %5llu   kept from line %zu of %s\n", v.name.c_str(),
                    static_cast<unsigned long long>(seed), *row + 2, file.string().c_str());
        std::fflush(stdout);
        continue;
      }
      const sim::FidelityMeasurement m = sim::measure_variant(d, v, seed, threads);
      done.push_back(m);
      const sim::FidelityMeasurement& ref = reference_of(m);
      const double speed = m.wall_s > 0 ? ref.wall_s / m.wall_s : 0.0;
      std::printf("%-30s %5llu %8.4f %9.4f %9.4f %9.4f %8.1f %8.1f %8.2fx%s\n", v.name.c_str(),
                  static_cast<unsigned long long>(seed), m.c, std::fabs(m.c - ref.c),
                  std::fabs(m.exited_fraction - ref.exited_fraction),
                  std::fabs(m.placed - ref.placed), m.wall_s, m.cpu_s, speed,
                  m.ok ? "" : ("  FAILED: " + m.failure).c_str());
      std::fflush(stdout);
      lines.push_back(io::fidelity_csv_line(m, &ref, scene));
      io::write_text_atomically(file, io::fidelity_csv_text(lines));
    }
  }
  chart_from_csv(io::read_fidelity_csv(file), d.name, dir);
  return 0;
}

int redraw_fidelity_chart(const std::string& out_dir, const std::string& scene) {
  const std::filesystem::path dir(out_dir);
  chart_from_csv(io::read_fidelity_csv(dir / "fidelity.csv"), scene, dir);
  return 0;
}

}  // namespace fracopt::cli
