#include "sweep_charts.hpp"

#include <cmath>
#include <cstdio>
#include <map>
#include <sstream>
#include <vector>

#include "charts.hpp"

namespace fracopt::report::charts {
namespace {

constexpr unsigned kPalette[] = {0x1f77b4, 0xd62728, 0x2ca02c, 0x9467bd,
                                 0xff7f0e, 0x17becf, 0x8c564b, 0xe377c2};

// Short name of a known variable for a chart's file stem ([a-z0-9_]+), never the design's text.
std::string short_label(const std::string& name) {
  if (name == "velocity_m_s") return "v";
  if (name == "viscosity_mPa_s") return "mu";
  if (name == "concentration") return "c";
  return "gap";
}

}  // namespace

std::optional<ChartSpec> sweep_chart(const nlohmann::json& sweep, const std::string& variable,
                                     SweepQuantity quantity) {
  const bool score = quantity == SweepQuantity::kPoreScore;
  const std::string stat = score ? "pore_score" : "pore_volume_ratio";
  const char* n_key = score ? "n_pore_score" : "n_ok";
  const auto label = variable_label(variable);
  if (!label) return std::nullopt;
  std::vector<std::string> others;
  for (const auto& a : sweep.at("axes")) {
    const std::string n = a.at("name").get<std::string>();
    if (n == variable) continue;
    if (!variable_label(n)) return std::nullopt;
    others.push_back(n);
  }
  // One series per combination of the other variables, in the plan's order.
  std::map<std::vector<double>, std::size_t> series_of;
  std::vector<std::string> titles;
  std::vector<std::ostringstream> data;
  bool any = false;
  for (const auto& p : sweep.at("points")) {
    const auto& mean = p.value("mean_" + stat, nlohmann::json());
    if (!mean.is_number()) continue;
    std::vector<double> key;
    std::string title;
    for (const auto& o : others) {
      key.push_back(p.at("variables").at(o).get<double>());
      title += (title.empty() ? "" : ", ") + o + " = " + gnuplot_number(key.back());
    }
    auto [it, fresh] = series_of.emplace(key, data.size());
    if (fresh) {
      data.emplace_back();
      titles.push_back(title.empty()
                           ? (score ? "pore score, mean of the seeds" : "C, mean of the seeds")
                           : title);
    }
    const auto& sd = p.at("std_" + stat);
    const auto& placed = p.value("mean_placed_fraction", nlohmann::json());
    data[it->second] << gnuplot_number(p.at("variables").at(variable).get<double>()) << ' '
                     << gnuplot_number(mean.get<double>()) << ' '
                     << gnuplot_number(sd.is_number() ? sd.get<double>() : 0.0) << ' '
                     << p.at(n_key).get<int>() << ' ' << p.at("n").get<int>() << ' '
                     << (placed.is_number() ? gnuplot_number(placed.get<double>()) : "NaN") << '\n';
    any = true;
  }
  if (!any) return std::nullopt;
  ChartSpec c;
  c.name = "sweep_" + short_label(variable) + (score ? "_score" : "");
  c.height_px = 480;
  std::ostringstream g;
  g << kChartStyle << "set key above nobox\nset xlabel '" << *label << "'\nset ylabel '"
    << (score ? "pore score (time-averaged; mean, error bar: ± sample std)"
              : "pore volume ratio C (mean, error bar: ± sample std)")
    << "'\n"
    << "set y2label 'placed fraction (mean, dashed)'\nset y2tics\nset ytics nomirror\n"
    << "set y2range [0:*]\n"
    << "set offsets graph 0.05, graph 0.05, graph 0.1, graph 0.05\nset yrange [0:*]\nplot ";
  for (std::size_t s = 0; s < data.size(); ++s) {
    const std::string file = "series" + std::to_string(s) + ".dat";
    c.data.push_back({file, data[s].str()});
    char rgb[16];
    std::snprintf(rgb, sizeof rgb, "#%06x", kPalette[s % (sizeof kPalette / sizeof kPalette[0])]);
    g << (s ? ", " : "") << "'" << file << "' using 1:2:3 with yerrorlines lw 2 pt 7 lc rgb '"
      << rgb << "' title '" << titles[s] << "', '" << file
      << "' using 1:($2+$3):(sprintf('n=%d/%d', $4, $5)) with labels offset 0,0.9 tc rgb '" << rgb
      << "' notitle, '" << file
      << "' using 1:6 axes x1y2 with linespoints lw 1.5 dt 2 pt 6 lc rgb '" << rgb << "' title '"
      << (data.size() > 1 ? titles[s] + ": " : std::string()) << "placed fraction'";
  }
  g << '\n';
  c.script = g.str();
  return c;
}

}  // namespace fracopt::report::charts
