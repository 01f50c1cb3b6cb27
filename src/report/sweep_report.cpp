#include "fracopt/report/sweep_report.hpp"

#include <charconv>
#include <cmath>
#include <optional>
#include <sstream>
#include <utility>
#include <vector>

#include <H5Cpp.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/atomic_file.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/optimize/trend_shape.hpp"

#include "sweep_charts.hpp"

namespace fracopt::report {
namespace {

// Shortest text that reads back as the same double; empty for NaN.
std::string num(double v) {
  if (!std::isfinite(v)) return "";
  char buf[32];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string num(const nlohmann::json& v) {
  return v.is_number() ? num(v.get<double>()) : std::string();
}

std::string quoted(const std::string& s) {
  if (s.find_first_of(",\"\n\r") == std::string::npos) return s;
  std::string out = "\"";
  for (char c : s) out += c == '"' ? std::string("\"\"") : std::string(1, c);
  return out + "\"";
}

struct SweepFile {
  io::EvaluationTable table;
  nlohmann::json sweep;
};

SweepFile read_sweep_file(const std::filesystem::path& path) {
  const std::string name = path.string();
  SweepFile f;
  const H5::H5File file = io::open_results_file(path);
  try {
    if (!file.nameExists("/sweep"))
      throw InputError(name + ": /sweep: missing (not a fracopt sweep results file)");
    const H5::Group g = file.openGroup("/sweep");
    f.sweep = nlohmann::json::parse(io::h5::read_string_attribute(g, "json"));
    f.table = io::read_evaluation_table(file);
  } catch (const H5::Exception& e) {
    throw InputError(name + ": cannot read the sweep results (" + e.getDetailMsg() + ")");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(name + ": /sweep attribute \"json\": not valid JSON (" + e.what() + ")");
  }
  return f;
}

SweepReportFiles write_sweep_report(const SweepFile& f, const std::filesystem::path& dir);

}  // namespace

std::string sweep_csv(const io::EvaluationTable& t) {
  std::ostringstream s;
  s << "index";
  for (const auto& n : t.variable_names) s << ',' << n;
  s << ",fidelity,seed,status,pore_volume_ratio,placed_fraction,pore_score,wall_time_s,"
       "diagnostic\n";
  for (const auto& r : t.records) {
    s << r.index;
    for (double v : r.x) s << ',' << num(v);
    s << ',' << quoted(r.fidelity) << ',' << r.seed << ',' << (r.ok ? "ok" : "failed") << ','
      << num(r.pore_volume_ratio) << ',' << num(r.placed_fraction) << ',' << num(r.pore_score)
      << ',' << num(r.wall_time_s) << ',' << quoted(r.diagnostic) << '\n';
  }
  return s.str();
}

std::string points_csv(const nlohmann::json& sweep) {
  static constexpr const char* kStats[] = {
      "mean_pore_volume_ratio", "std_pore_volume_ratio", "min_pore_volume_ratio",
      "max_pore_volume_ratio",  "mean_placed_fraction",  "mean_wall_time_s",
      "n_pore_score",           "mean_pore_score",       "std_pore_score",
      "min_pore_score",         "max_pore_score"};
  std::vector<std::string> names;
  for (const auto& a : sweep.at("axes")) names.push_back(a.at("name").get<std::string>());
  std::ostringstream s;
  for (const auto& n : names) s << n << ',';
  s << "n,n_ok";
  for (const char* k : kStats) s << ',' << k;
  s << '\n';
  for (const auto& p : sweep.at("points")) {
    for (const auto& n : names) s << num(p.at("variables").at(n)) << ',';
    s << p.at("n").get<int>() << ',' << p.at("n_ok").get<int>();
    // Files written before the pore score existed have no score columns: empty fields.
    for (const char* k : kStats) s << ',' << num(p.value(k, nlohmann::json()));
    s << '\n';
  }
  return s.str();
}

std::string shape_csv(const nlohmann::json& sweep) {
  std::ostringstream s;
  s << "quantity,variable,verdict,pooled_std_dev,dof,first_x,last_x,last_minus_first,"
       "last_minus_first_two_se,peak_x,peak_above_first,peak_above_first_two_se,peak_above_last,"
       "peak_above_last_two_se\n";
  if (sweep.at("axes").size() != 1) return s.str();
  // From the points themselves, so that files written before "shape" existed get one too.
  const std::string variable = sweep.at("axes")[0].at("name").get<std::string>();
  const auto number = [](const nlohmann::json& p, const std::string& k) {
    const auto& v = p.value(k, nlohmann::json());
    return v.is_number() ? v.get<double>() : std::nan("");
  };
  for (const std::string q : {"pore_volume_ratio", "pore_score"}) {
    std::vector<optimize::TrendPoint> pts;
    for (const auto& p : sweep.at("points")) {
      const int n = p.value(q == "pore_score" ? "n_pore_score" : "n_ok", 0);
      pts.push_back({p.at("variables").at(variable).get<double>(), n, number(p, "mean_" + q),
                     number(p, "std_" + q)});
    }
    const optimize::TrendShape t = optimize::trend_shape(q, variable, pts);
    const auto diff = [&](const optimize::MeanDifference& d, bool has) {
      return has ? num(d.difference) + ',' + num(d.two_se) : std::string(",");
    };
    const bool tested = t.not_tested.empty();
    s << q << ',' << variable << ',' << quoted(t.verdict()) << ','
      << (tested ? num(t.pooled_std_dev) + ',' + std::to_string(t.dof) : std::string(",")) << ','
      << (tested ? num(t.first_x) + ',' + num(t.last_x) : std::string(",")) << ','
      << diff(t.end_change, tested) << ',' << (tested && t.peak_x ? num(*t.peak_x) : "") << ','
      << diff(t.peak_above_first, tested && t.peak_x) << ','
      << diff(t.peak_above_last, tested && t.peak_x) << '\n';
  }
  return s.str();
}

bool is_sweep_results(const std::filesystem::path& results_path) {
  const H5::H5File file = io::open_results_file(results_path);
  return file.nameExists("/sweep");
}

SweepReportFiles write_sweep_report(const std::filesystem::path& results_path,
                                    const std::filesystem::path& dir) {
  const SweepFile f = read_sweep_file(results_path);
  // A /sweep JSON without the keys a sweep writes is bad input, said with the file and the key.
  try {
    return write_sweep_report(f, dir);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(results_path.string() + ": /sweep attribute \"json\": not a sweep's (" +
                     e.what() + ")");
  }
}

namespace {

SweepReportFiles write_sweep_report(const SweepFile& f, const std::filesystem::path& dir) {
  // Everything the JSON decides is built before the first file is written: a damaged /sweep
  // leaves the folder as it was.
  const bool one_axis = f.sweep.at("axes").size() == 1;
  std::vector<std::pair<std::string, std::string>> texts = {{"sweep.csv", sweep_csv(f.table)},
                                                            {"points.csv", points_csv(f.sweep)}};
  if (one_axis) texts.emplace_back("shape.csv", shape_csv(f.sweep));
  struct Chart {
    std::string stem;
    std::optional<ChartSpec> spec;
    bool score;
  };
  std::vector<Chart> chart_specs;
  for (const auto& axis : f.sweep.at("axes")) {
    const std::string name = axis.at("name").get<std::string>();
    for (const auto q :
         {charts::SweepQuantity::kPoreVolumeRatio, charts::SweepQuantity::kPoreScore}) {
      const bool score = q == charts::SweepQuantity::kPoreScore;
      chart_specs.push_back(
          {name + (score ? "-pore-score" : ""), charts::sweep_chart(f.sweep, name, q), score});
    }
  }
  SweepReportFiles out;
  std::filesystem::create_directories(dir);
  for (const auto& [file, text] : texts) {
    io::write_text_atomically(dir / file, text);
    out.written.push_back(dir / file);
  }
  const Gnuplot gnuplot;
  for (const auto& chart : chart_specs) {
    if (!chart.spec) {
      // A file from before the pore score has none to draw: no warning for what it never had.
      if (!chart.score)
        out.warnings.push_back("no chart for " + chart.stem + ": no successful evaluation to plot");
      continue;
    }
    for (bool png : {false, true}) {
      ChartSpec c = *chart.spec;
      c.png = png;
      const ChartImage img = gnuplot.draw(c);
      if (img.error) {
        out.warnings.push_back("chart " + chart.stem + (png ? ".png" : ".svg") + ": " + *img.error);
        continue;
      }
      const auto file = dir / (chart.stem + (png ? ".png" : ".svg"));
      io::write_text_atomically(file, img.content);
      out.written.push_back(file);
    }
  }
  return out;
}

}  // namespace

}  // namespace fracopt::report
