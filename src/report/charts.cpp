#include "charts.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace fracopt::report::charts {

namespace {

// Colour of a cluster: a fixed palette, cycled; unclustered particles grey.
unsigned cluster_rgb(std::int32_t cluster) {
  static constexpr unsigned kPalette[] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd, 0xff7f0e,
                                          0x17becf, 0x8c564b, 0xe377c2, 0xbcbd22, 0x393b79};
  if (cluster < 0) return 0xb8b8b8;
  return kPalette[static_cast<unsigned>(cluster) % (sizeof kPalette / sizeof kPalette[0])];
}

}  // namespace

std::optional<std::string> variable_label(const std::string& name) {
  if (name == "velocity_m_s") return "inlet velocity (m/s)";
  if (name == "viscosity_mPa_s") return "viscosity (mPa·s)";
  if (name == "concentration") return "concentration (volume fraction)";
  if (name == "gap_s") return "pulse gap (model s)";
  return std::nullopt;
}

std::optional<ChartSpec> bank_profile(const io::Summary& s, const design::Design& d) {
  const auto& b = s.bank;
  if (b.columns_x_m.empty()) return std::nullopt;
  std::ostringstream data;
  for (std::size_t j = 0; j < b.columns_x_m.size(); ++j)
    data << gnuplot_number(b.columns_x_m[j] * 1e3) << ' ' << gnuplot_number(b.height_m[j] * 1e3)
         << '\n';
  ChartSpec c;
  c.name = "bank_profile";
  c.data = {{"bank.dat", data.str()}};
  std::ostringstream g;
  g << kChartStyle << "set xlabel 'x along the slot (mm)'\nset ylabel 'bank height H (mm)'\n"
    << "set xrange [0:" << gnuplot_number(d.slot.length_m * 1e3)
    << "]\nset yrange [0:" << gnuplot_number(d.slot.height_m * 1e3) << "]\n";
  double col = d.numerics.cell_m[0] * 1e3;
  g << "set boxwidth " << gnuplot_number(col) << " absolute\nset style fill solid 0.85 noborder\n";
  std::string extra;
  if (b.left_m && b.right_m) {
    g << "set arrow from " << gnuplot_number(*b.left_m * 1e3) << ",0 to "
      << gnuplot_number(*b.left_m * 1e3) << ",graph 1 nohead dt 2 lc rgb '#888888'\n"
      << "set arrow from " << gnuplot_number(*b.right_m * 1e3) << ",0 to "
      << gnuplot_number(*b.right_m * 1e3) << ",graph 1 nohead dt 2 lc rgb '#888888'\n";
  }
  if (b.equilibrium_height_m)
    extra = ", " + gnuplot_number(*b.equilibrium_height_m * 1e3) +
            " with lines lw 2 dt 3 lc rgb '#d62728' title 'equilibrium height'";
  g << "plot 'bank.dat' using 1:2 with boxes lc rgb '#c89b5a' title 'H(x), settled particles'"
    << extra << '\n';
  c.script = g.str();
  return c;
}

std::optional<ChartSpec> sandbank(const io::Snapshot& s, const design::Design& d) {
  const std::size_t n = s.particle_count();
  if (n == 0) return std::nullopt;
  std::ostringstream data;
  for (std::size_t i = 0; i < n; ++i)
    data << gnuplot_number(s.position[3 * i] * 1e3) << ' '
         << gnuplot_number(s.position[3 * i + 1] * 1e3) << ' ' << cluster_rgb(s.cluster[i]) << '\n';
  ChartSpec c;
  c.name = "sandbank";
  c.png = true;
  const double aspect = d.slot.height_m / d.slot.length_m;
  c.width_px = 1100;
  c.height_px = std::clamp(static_cast<int>(900 * aspect) + 110, 240, 900);
  c.data = {{"particles.dat", data.str()}};
  std::ostringstream g;
  g << "set border lw 1 lc rgb '#555555'\nunset key\n"
    << "set xlabel 'x along the slot (mm)'\nset ylabel 'y (mm)'\n"
    << "set xrange [0:" << gnuplot_number(d.slot.length_m * 1e3)
    << "]\nset yrange [0:" << gnuplot_number(d.slot.height_m * 1e3) << "]\nset size ratio -1\n"
    << "set object 1 rectangle from graph 0,0 to graph 1,1 behind fc rgb '#f4f7fa' fs solid\n"
    << "plot 'particles.dat' using 1:2:3 with points pt 7 ps 0.22 lc rgb variable\n";
  c.script = g.str();
  return c;
}

std::optional<ChartSpec> pore_ratio_and_height(const io::Series& s) {
  if (s.time_s.size() < 2) return std::nullopt;
  std::ostringstream data;
  for (std::size_t i = 0; i < s.time_s.size(); ++i)
    data << gnuplot_number(s.time_s[i]) << ' ' << gnuplot_number(s.pore_volume_ratio[i]) << ' '
         << gnuplot_number(s.bank_height_m[i] * 1e3) << '\n';
  ChartSpec c;
  c.name = "pore_ratio_and_height";
  c.data = {{"series.dat", data.str()}};
  c.script = std::string(kChartStyle) +
             "set xlabel 'model time (s)'\nset ylabel 'pore volume ratio C'\n"
             "set y2label 'bank height (mm)'\nset ytics nomirror\nset y2tics\n"
             "set yrange [0:*]\nset y2range [0:*]\n"
             "plot 'series.dat' using 1:2 with lines lw 2 lc rgb '#1f77b4' title 'C(t)', "
             "'' using 1:3 axes x1y2 with lines lw 2 dt 2 lc rgb '#c8792a' "
             "title 'bank height'\n";
  return c;
}

std::optional<ChartSpec> particle_counts(const io::Series& s) {
  if (s.time_s.size() < 2) return std::nullopt;
  std::ostringstream data;
  for (std::size_t i = 0; i < s.time_s.size(); ++i) {
    const double in_flight = static_cast<double>(s.injected[i]) -
                             static_cast<double>(s.settled[i]) - static_cast<double>(s.exited[i]);
    data << gnuplot_number(s.time_s[i]) << ' ' << s.injected[i] << ' ' << s.settled[i] << ' '
         << s.exited[i] << ' ' << gnuplot_number(in_flight) << '\n';
  }
  ChartSpec c;
  c.name = "particle_counts";
  c.data = {{"counts.dat", data.str()}};
  c.script = std::string(kChartStyle) +
             "set xlabel 'model time (s)'\nset ylabel 'particles'\nset yrange [0:*]\n"
             "plot 'counts.dat' using 1:2 with lines lw 2 lc rgb '#333333' title 'injected', "
             "'' using 1:3 with lines lw 2 lc rgb '#c8792a' title 'settled', "
             "'' using 1:4 with lines lw 2 lc rgb '#d62728' title 'exited', "
             "'' using 1:5 with lines lw 2 dt 2 lc rgb '#1f77b4' title 'in flight'\n";
  return c;
}

std::optional<ChartSpec> history(const io::EvaluationRows& r, const std::string& objective_label) {
  if (r.size() == 0) return std::nullopt;
  std::ostringstream screen, confirm, failed, best;
  double best_so_far = -1.0;
  bool any_screen = false, any_confirm = false, any_failed = false, any_best = false;
  // What the optimizer maximised (the objective column: C in tables from before it).
  for (std::size_t i = 0; i < r.size(); ++i) {
    const double c = r.objective[i];
    const bool ok = r.status[i] == "ok" && std::isfinite(c);
    if (!ok) {
      failed << i + 1 << " 0\n";
      any_failed = true;
      continue;
    }
    if (r.phase[i] == "confirm") {
      confirm << i + 1 << ' ' << gnuplot_number(c) << '\n';
      any_confirm = true;
    } else {
      screen << i + 1 << ' ' << gnuplot_number(c) << '\n';
      any_screen = true;
    }
    best_so_far = std::max(best_so_far, c);
    best << i + 1 << ' ' << gnuplot_number(best_so_far) << '\n';
    any_best = true;
  }
  ChartSpec c;
  c.name = "history";
  c.height_px = 460;
  std::vector<std::string> plots;
  if (any_screen) {
    c.data.push_back({"screen.dat", screen.str()});
    plots.push_back(
        "'screen.dat' using 1:2 with points pt 7 ps 0.8 lc rgb '#1f77b4' "
        "title 'evaluation (screening phase)'");
  }
  if (any_confirm) {
    c.data.push_back({"confirm.dat", confirm.str()});
    plots.push_back(
        "'confirm.dat' using 1:2 with points pt 5 ps 0.9 lc rgb '#2ca02c' "
        "title 'confirmation (replica seeds)'");
  }
  if (any_failed) {
    c.data.push_back({"failed.dat", failed.str()});
    plots.push_back(
        "'failed.dat' using 1:2 with points pt 2 ps 1.2 lc rgb '#d62728' "
        "title 'failed (penalised)'");
  }
  if (any_best) {
    c.data.push_back({"best.dat", best.str()});
    plots.push_back("'best.dat' using 1:2 with steps lw 2 lc rgb '#333333' title 'best so far'");
  }
  std::ostringstream g;
  g << kChartStyle << "set key above nobox\n"
    << "set xlabel 'evaluation (order of completion)'\nset ylabel '" << objective_label << "'\n"
    << "set xrange [0:" << r.size() + 1 << "]\nset yrange [0:*]\nplot ";
  for (std::size_t i = 0; i < plots.size(); ++i) g << (i ? ", " : "") << plots[i];
  g << '\n';
  c.script = g.str();
  return c;
}

std::optional<ChartSpec> variables(const io::EvaluationRows& r, const nlohmann::json& optimum,
                                   const std::string& objective_label) {
  std::vector<std::size_t> shown;
  for (std::size_t v = 0; v < r.variable_names.size(); ++v)
    if (variable_label(r.variable_names[v])) shown.push_back(v);
  if (shown.empty() || r.size() == 0) return std::nullopt;
  const auto& ox = optimum.contains("x") ? optimum["x"] : nlohmann::json::object();
  double c_opt = NAN;
  if (optimum.contains("pore_volume_ratio")) {
    const auto& p = optimum["pore_volume_ratio"];
    if (p.is_number()) c_opt = p.get<double>();
    if (p.is_object() && p.contains("mean") && p["mean"].is_number())
      c_opt = p["mean"].get<double>();
  }
  // Range of each variable over the evaluations, to measure "near the optimum".
  const std::size_t nv = r.variable_names.size();
  std::vector<double> lo(nv, INFINITY), hi(nv, -INFINITY), at(nv, NAN);
  for (const auto& row : r.x)
    for (std::size_t v = 0; v < nv; ++v) {
      lo[v] = std::min(lo[v], row[v]);
      hi[v] = std::max(hi[v], row[v]);
    }
  for (std::size_t v = 0; v < nv; ++v)
    if (ox.contains(r.variable_names[v]) && ox[r.variable_names[v]].is_number())
      at[v] = ox[r.variable_names[v]].get<double>();
  // The search bounds frame each panel (points on a bound stay visible).
  std::vector<double> bounds_lo(nv, NAN), bounds_hi(nv, NAN);
  const auto& bounds = optimum.contains("bounds") ? optimum["bounds"] : nlohmann::json::object();
  for (std::size_t v = 0; v < nv; ++v) {
    const auto& name = r.variable_names[v];
    if (bounds.is_object() && bounds.contains(name) && bounds[name].is_array() &&
        bounds[name].size() == 2 && bounds[name][0].is_number() && bounds[name][1].is_number()) {
      bounds_lo[v] = bounds[name][0].get<double>();
      bounds_hi[v] = bounds[name][1].get<double>();
    }
  }

  ChartSpec c;
  c.name = "variables";
  const std::size_t cols = shown.size() == 1 ? 1 : 2;
  const std::size_t rows_n = (shown.size() + cols - 1) / cols;
  c.width_px = 1000;
  c.height_px = static_cast<int>(330 * rows_n);
  // Margins in pixels, not canvas fractions: with one row a tenth of the canvas left no room
  // for the x label under the tick labels (seen in the well-X report).
  const double h = c.height_px;
  std::ostringstream g;
  g << "set border lw 1 lc rgb '#555555'\nset grid lc rgb '#dddddd'\nset key off\n"
    << "set multiplot layout " << rows_n << ',' << cols << " margins 0.08,0.98,"
    << gnuplot_number(60.0 / h) << ',' << gnuplot_number(1.0 - 15.0 / h) << " spacing 0.09,"
    << gnuplot_number(75.0 / h) << "\n";
  for (std::size_t k = 0; k < shown.size(); ++k) {
    const std::size_t v = shown[k];
    std::ostringstream all, near, best;
    bool any_all = false, any_near = false;
    for (std::size_t i = 0; i < r.size(); ++i) {
      const double cv = r.objective[i];
      if (r.status[i] != "ok" || !std::isfinite(cv)) continue;
      bool is_near = true;
      for (std::size_t w = 0; w < nv; ++w) {
        if (w == v || !std::isfinite(at[w]) || hi[w] <= lo[w]) continue;
        if (std::abs(r.x[i][w] - at[w]) > 0.25 * (hi[w] - lo[w])) is_near = false;
      }
      (is_near ? near : all) << gnuplot_number(r.x[i][v]) << ' ' << gnuplot_number(cv) << '\n';
      (is_near ? any_near : any_all) = true;
    }
    const std::string tag = std::to_string(k);
    std::vector<std::string> plots;
    if (any_all) {
      c.data.push_back({"far" + tag + ".dat", all.str()});
      plots.push_back("'far" + tag + ".dat' using 1:2 with points pt 7 ps 0.6 lc rgb '#bbbbbb'");
    }
    if (any_near) {
      c.data.push_back({"near" + tag + ".dat", near.str()});
      plots.push_back("'near" + tag + ".dat' using 1:2 with points pt 7 ps 0.8 lc rgb '#1f77b4'");
    }
    if (std::isfinite(at[v]) && std::isfinite(c_opt)) {
      best << gnuplot_number(at[v]) << ' ' << gnuplot_number(c_opt) << '\n';
      c.data.push_back({"opt" + tag + ".dat", best.str()});
      plots.push_back("'opt" + tag +
                      ".dat' using 1:2 with points pt 3 ps 2.5 lw 2 lc rgb '#d62728'");
    }
    const double blo = std::isfinite(bounds_lo[v]) ? bounds_lo[v] : lo[v];
    const double bhi = std::isfinite(bounds_hi[v]) ? bounds_hi[v] : hi[v];
    if (bhi > blo) {
      const double pad = 0.04 * (bhi - blo);
      g << "set xrange [" << gnuplot_number(blo - pad) << ':' << gnuplot_number(bhi + pad) << "]\n";
    } else {
      g << "set xrange [*:*]\n";
    }
    g << "set xlabel '" << *variable_label(r.variable_names[v]) << "'\n"
      << "set ylabel '" << objective_label << "'\nset yrange [0:*]\n";
    if (plots.empty()) {
      g << "plot [0:1][0:1] -1 notitle\n";
      continue;
    }
    g << "plot ";
    for (std::size_t i = 0; i < plots.size(); ++i) g << (i ? ", " : "") << plots[i];
    g << '\n';
  }
  g << "unset multiplot\n";
  c.script = g.str();
  return c;
}

}  // namespace fracopt::report::charts
