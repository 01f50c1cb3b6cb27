#include "fracopt/report/fidelity_chart.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

namespace fracopt::report {

namespace {

// Only the characters a variant name may hold reach the script; anything else becomes '_'.
std::string safe_label(const std::string& s) {
  std::string out = s;
  for (char& c : out) {
    const bool ok = (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_' || c == '+';
    if (!ok) c = '_';
  }
  return out;
}

}  // namespace

ChartSpec fidelity_chart(const std::vector<FidelityPoint>& points, const std::string& scene,
                         std::optional<double> seed_scatter_dC) {
  std::ostringstream data;
  double worst = 1e-3;
  for (const auto& p : points) {
    // An error of exactly 0 (the reference itself) cannot sit on a log axis: 1e-4 marks it.
    const auto floor = [](double e) { return std::max(e, 1e-4); };
    data << gnuplot_number(p.wall_time_s) << ' ' << gnuplot_number(floor(p.abs_dC)) << ' '
         << gnuplot_number(floor(p.abs_dexited)) << ' ' << gnuplot_number(floor(p.abs_dplaced))
         << ' ' << gnuplot_number(floor(std::max({p.abs_dC, p.abs_dexited, p.abs_dplaced})))
         << " \"" << safe_label(p.name) << (p.seed ? " s" + std::to_string(p.seed) : "") << "\"\n";
    worst = std::max({worst, p.abs_dC, p.abs_dexited, p.abs_dplaced});
  }
  if (seed_scatter_dC) worst = std::max(worst, *seed_scatter_dC);
  ChartSpec c;
  c.name = "fidelity";
  c.png = true;
  c.width_px = 1000;
  c.height_px = 520;
  c.data = {{"fidelity.dat", data.str()}};
  std::ostringstream g;
  g << kChartStyle << "set key top right box opaque\nset logscale xy\n"
    << "set title 'speed against accuracy, scene " << safe_label(scene) << "'\n"
    << "set xlabel 'wall time (s, 2-core host)'\n"
    << "set ylabel 'error against reference (1e-4 = none)'\n"
    << "set yrange [5e-5:" << gnuplot_number(worst * 8.0) << "]\n"
    << "set arrow from graph 0, first 0.02 to graph 1, first 0.02 nohead dt 2 lc rgb '#d62728'\n"
    << "set label 'target |ΔC| 0.02' at graph 0.01, first 0.023 tc rgb '#d62728' font ',8'\n";
  if (seed_scatter_dC && *seed_scatter_dC > 0) {
    const std::string y = gnuplot_number(std::max(*seed_scatter_dC, 1e-4));
    g << "set arrow from graph 0, first " << y << " to graph 1, first " << y
      << " nohead dt 3 lc rgb '#555555'\n"
      << "set label \"reference's seed-to-seed |ΔC|\" at graph 0.99, first " << y
      << "/1.3 right tc rgb '#555555' font ',8'\n";
  }
  g << "plot 'fidelity.dat' using 1:2 with points pt 7 ps 1.4 lc rgb '#1f77b4' title '|ΔC|', "
    << "'' using 1:3 with points pt 5 ps 1.0 lc rgb '#2ca02c' title '|Δ exited fraction|', "
    << "'' using 1:4 with points pt 9 ps 1.0 lc rgb '#ff7f0e' title '|Δ placed fraction|', "
    << "'' using 1:5:6 with labels rotate by 35 left offset 0.6,0.6 font ',8' notitle\n";
  c.script = g.str();
  return c;
}

}  // namespace fracopt::report
