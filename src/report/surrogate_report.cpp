#include "fracopt/report/surrogate_report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <sstream>

#include "fracopt/design/enums.hpp"

#include "charts.hpp"
#include "sections.hpp"

namespace fracopt::report {

namespace {

using nlohmann::json;
using sections::sub;

std::string sig(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

bool number_pair(const json& j) {
  return j.is_array() && j.size() == 2 && j[0].is_number() && j[1].is_number();
}

// The search box of the run: /optimum "bounds" (what the optimizer searched, the velocity
// already narrowed by the stage), else the design's bounds, else the rows' own range.
std::vector<optimize::Variable> search_box(const ReportInput& in, const io::EvaluationRows& r) {
  const json& bounds = in.extra.optimum ? sub(*in.extra.optimum, "bounds") : json();
  std::vector<optimize::Variable> vars;
  for (std::size_t v = 0; v < r.variable_names.size(); ++v) {
    const std::string& name = r.variable_names[v];
    optimize::Variable var{name, NAN, NAN};
    const auto dv = design::from_string<design::DesignVariable>(name);
    if (number_pair(sub(bounds, name.c_str()))) {
      var.lo = bounds[name][0].get<double>();
      var.hi = bounds[name][1].get<double>();
    } else if (dv && in.design.optimization && in.design.optimization->variables[*dv]) {
      var.lo = (*in.design.optimization->variables[*dv])[0];
      var.hi = (*in.design.optimization->variables[*dv])[1];
    } else {
      var.lo = INFINITY;
      var.hi = -INFINITY;
      for (const auto& row : r.x) {
        var.lo = std::min(var.lo, row[v]);
        var.hi = std::max(var.hi, row[v]);
      }
    }
    vars.push_back(var);
  }
  return vars;
}

std::vector<std::string> ladder_of(const ReportInput& in, const io::EvaluationRows& r) {
  std::vector<std::string> ladder;
  if (in.design.optimization) {
    for (auto p : in.design.optimization->ladder) ladder.emplace_back(design::to_string(p));
    return ladder;
  }
  for (const auto& f : r.fidelity)
    if (std::find(ladder.begin(), ladder.end(), f) == ladder.end()) ladder.push_back(f);
  return ladder;
}

}  // namespace

std::vector<io::EvaluationRecord> records_of(const io::EvaluationRows& r) {
  std::vector<io::EvaluationRecord> out;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (!std::isfinite(r.objective[i])) continue;
    io::EvaluationRecord rec;
    rec.index = i;
    rec.phase = r.phase[i];
    rec.x = r.x[i];
    rec.fidelity = r.fidelity[i];
    rec.seed = r.seed[i];
    rec.ok = r.status[i] == "ok";
    rec.pore_volume_ratio = r.pore_volume_ratio[i];
    rec.objective = r.objective[i];
    rec.wall_time_s = r.wall_time_s[i];
    out.push_back(std::move(rec));
  }
  return out;
}

RunAnalysis analyse_run(const ReportInput& in, const optimize::PartialDependenceOptions& pd_options,
                        const optimize::BoundWarningOptions& bound_options) {
  RunAnalysis a;
  a.pd_options = pd_options;
  a.bound_options = bound_options;
  if (!in.extra.evaluations) {
    a.reason = "the file holds no /evaluations table";
    return a;
  }
  const auto& rows = *in.extra.evaluations;
  if (rows.variable_names.empty()) {
    a.reason = "the /evaluations table names no variable";
    return a;
  }
  a.variables = search_box(in, rows);
  for (const auto& v : a.variables) {
    if (!(std::isfinite(v.lo) && std::isfinite(v.hi) && v.lo < v.hi)) {
      a.reason = "the search box of " + v.name + " has no width";
      return a;
    }
  }
  a.ladder = ladder_of(in, rows);
  a.records = records_of(rows);
  if (in.extra.optimum) {
    const json& x = sub(*in.extra.optimum, "x");
    std::vector<double> ox;
    for (const auto& v : a.variables)
      if (sub(x, v.name.c_str()).is_number()) ox.push_back(x[v.name].get<double>());
    if (ox.size() == a.variables.size()) a.optimum_x = ox;
  }
  try {
    const optimize::RunSurrogate s = optimize::fit_run_surrogate(a.variables, a.records, a.ladder);
    a.model = s.description;
    a.co_kriging = a.model.rfind("co-kriging", 0) == 0;
    a.partial_dependence = optimize::partial_dependence(s.predict, a.variables, pd_options);
    if (a.optimum_x)
      a.bound_warnings =
          optimize::bound_warnings(s.predict, a.variables, *a.optimum_x, bound_options);
  } catch (const std::exception& e) {
    a.partial_dependence.clear();
    a.bound_warnings.clear();
    a.reason = std::string("the surrogate could not be fitted: ") + e.what();
    return a;
  }
  a.available = true;
  return a;
}

namespace charts {

std::optional<ChartSpec> partial_dependence(const RunAnalysis& a, std::size_t v,
                                            const std::string& objective_label) {
  if (v >= a.partial_dependence.size() || v >= a.variables.size()) return std::nullopt;
  const auto& pd = a.partial_dependence[v];
  const auto label = variable_label(pd.variable);
  if (!label || pd.x.empty()) return std::nullopt;
  // Short stems by known name only: no design text reaches a file name or a script.
  static const std::pair<const char*, const char*> kStem[] = {
      {"velocity_m_s", "v"}, {"viscosity_mPa_s", "mu"}, {"concentration", "c"}, {"gap_s", "gap"}};
  std::string stem;
  for (const auto& [n, s] : kStem)
    if (pd.variable == n) stem = s;
  ChartSpec c;
  c.name = "pd_" + stem;
  c.height_px = 440;
  std::ostringstream curve;
  for (std::size_t g = 0; g < pd.x.size(); ++g)
    curve << gnuplot_number(pd.x[g]) << ' ' << gnuplot_number(pd.mean[g]) << ' '
          << gnuplot_number(pd.mean[g] - pd.band[g]) << ' '
          << gnuplot_number(pd.mean[g] + pd.band[g]) << '\n';
  c.data.push_back({"pd.dat", curve.str()});
  std::vector<std::string> plots = {
      "'pd.dat' using 1:3:4 with filledcurves fc rgb '#1f77b4' fs transparent solid 0.18 "
      "noborder title 'band: ± averaged posterior std-dev'",
      "'pd.dat' using 1:2 with lines lw 2.5 lc rgb '#1f77b4' title 'partial dependence'"};
  // The evaluated points by tier: the ladder's first level, its second, the rest; failed rows
  // at the penalty the search saw. Titles name a level only when it is a preset name.
  struct Group {
    const char* file;
    const char* style;
    std::string title;
    std::ostringstream data;
    bool any = false;
  };
  const auto level_title = [&](std::size_t k, const char* fallback) {
    if (k < a.ladder.size() && design::from_string<design::FidelityPreset>(a.ladder[k]))
      return "evaluations at " + a.ladder[k];
    return std::string(fallback);
  };
  Group groups[4] = {
      {"low.dat", "points pt 6 ps 0.8 lw 1.2 lc rgb '#7f7f7f'", level_title(0, "evaluations"), {}},
      {"high.dat", "points pt 7 ps 0.8 lc rgb '#2ca02c'", level_title(1, "second level"), {}},
      {"other.dat", "points pt 5 ps 0.7 lc rgb '#9467bd'", "other levels", {}},
      {"failed.dat", "points pt 2 ps 1.1 lw 1.5 lc rgb '#d62728'", "failed (penalty)", {}}};
  for (const auto& r : a.records) {
    if (v >= r.x.size()) continue;
    std::size_t gi = 2;
    if (!r.ok) {
      gi = 3;
    } else if (!a.ladder.empty() && r.fidelity == a.ladder[0]) {
      gi = 0;
    } else if (a.ladder.size() > 1 && r.fidelity == a.ladder[1]) {
      gi = 1;
    }
    groups[gi].data << gnuplot_number(r.x[v]) << ' ' << gnuplot_number(r.objective) << '\n';
    groups[gi].any = true;
  }
  for (auto& g : groups) {
    if (!g.any) continue;
    c.data.push_back({g.file, g.data.str()});
    plots.push_back("'" + std::string(g.file) + "' using 1:2 with " + g.style + " title '" +
                    g.title + "'");
  }
  const auto& var = a.variables[v];
  const double pad = 0.04 * (var.hi - var.lo);
  std::ostringstream s;
  s << kChartStyle << "set key above nobox\n"
    << "set xlabel '" << *label << "'\nset ylabel '" << objective_label << "'\n"
    << "set xrange [" << gnuplot_number(var.lo - pad) << ':' << gnuplot_number(var.hi + pad)
    << "]\n";
  for (double b : {var.lo, var.hi})
    s << "set arrow from " << gnuplot_number(b) << ",graph 0 to " << gnuplot_number(b)
      << ",graph 1 nohead dt 3 lw 1.5 lc rgb '#555555'\n";
  if (a.optimum_x && v < a.optimum_x->size())
    s << "set arrow from " << gnuplot_number((*a.optimum_x)[v]) << ",graph 0 to "
      << gnuplot_number((*a.optimum_x)[v]) << ",graph 1 nohead dt 2 lw 2 lc rgb '#d62728'\n";
  s << "plot ";
  for (std::size_t i = 0; i < plots.size(); ++i) s << (i ? ", " : "") << plots[i];
  s << '\n';
  c.script = s.str();
  return c;
}

}  // namespace charts

namespace sections {

Section search(const ReportInput& in) {
  Section s{"How the search ended", {}};
  const json& o = in.extra.optimum ? *in.extra.optimum : json();
  const std::string algorithm = design_string(o, "algorithm");
  const std::string termination = design_string(o, "termination");
  s.blocks.push_back(Paragraph{
      "The " + (algorithm.empty() ? std::string("search") : algorithm + " search") +
      " ended: " + (termination.empty() ? std::string("(not recorded)") : termination) + "."});
  const json& tiers = sub(o, "tiers");
  const bool mf = algorithm == "multi_fidelity";
  if (!mf && !tiers.is_array()) return s;
  Table t;
  t.caption = "Screening tiers of the multi-fidelity search";
  t.header = {"tier",
              "fidelity",
              "screening evaluations",
              "cost of one (× high tier)",
              "cost (high-tier evaluations)",
              "mean wall time (s)"};
  t.numeric = {false, false, true, true, true, true};
  const int budget = in.design.optimization ? in.design.optimization->max_evaluations : 0;
  if (tiers.is_array()) {
    for (std::size_t k = 0; k < tiers.size(); ++k) {
      const json& u = tiers[k];
      const double n = u.value("evaluations", 0.0), c = u.value("relative_cost", NAN);
      t.rows.push_back({k == 0                  ? "low"
                        : k + 1 == tiers.size() ? "high"
                                                : "tier " + std::to_string(k),
                        design_string(u, "fidelity"), sig(n, 6), sig(c, 3), sig(n * c, 4),
                        sig(u.value("mean_wall_time_s", NAN), 3)});
    }
    const json& cost = sub(o, "screen_cost");
    t.rows.push_back({"total", "", "", "",
                      (cost.is_number() ? sig(cost.get<double>(), 4) : "–") +
                          (budget > 0 ? " of " + std::to_string(budget) : ""),
                      ""});
    s.blocks.push_back(t);
    s.blocks.push_back(Paragraph{
        "The budget (max_evaluations) counts cost in evaluations at the high tier: a low-tier "
        "evaluation charges its relative cost (given by /optimization/fidelity_costs, or "
        "measured from the tiers' mean wall times; the table shows the ratio last used)."});
  } else if (in.extra.evaluations) {
    // A file written before /optimum had "tiers": the counts from the rows, no costs.
    const auto& r = *in.extra.evaluations;
    std::vector<std::pair<std::string, int>> counts;
    for (std::size_t i = 0; i < r.size(); ++i) {
      if (r.phase[i] != "screen") continue;
      auto it = std::find_if(counts.begin(), counts.end(),
                             [&](const auto& p) { return p.first == r.fidelity[i]; });
      if (it == counts.end()) counts.push_back({r.fidelity[i], 0}), it = counts.end() - 1;
      ++it->second;
    }
    for (const auto& [f, n] : counts) t.rows.push_back({"", f, std::to_string(n), "–", "–", "–"});
    s.blocks.push_back(t);
    s.blocks.push_back(Paragraph{"This file does not record the tiers' costs.", true});
  }
  return s;
}

std::vector<Block> surrogate_text(const ReportInput& in, const RunAnalysis& a) {
  std::vector<Block> b;
  if (!a.available) {
    b.push_back(Paragraph{"No surrogate analysis: " + a.reason + ".", true});
    return b;
  }
  b.push_back(Paragraph{
      "The report refits the search's surrogate to this file's evaluations (" +
      std::to_string(a.records.size()) +
      " rows; failed ones at the penalty the search saw): " + a.model +
      ". Each chart below is a variable's partial dependence: the surrogate's mean "
      "averaged over the other variables (Friedman 2001), so it shows the variable's average "
      "effect across the search box, not a slice through the optimum."});
  if (!a.optimum_x) {
    b.push_back(Paragraph{"The file holds no optimum point: no bound check.", true});
  } else if (a.bound_warnings.empty()) {
    b.push_back(Paragraph{"The optimum lies inside the search box in every variable (none within " +
                          sig(100 * a.bound_options.tolerance, 2) +
                          " % of its range from a bound)."});
  }
  for (const auto& w : a.bound_warnings) {
    const auto& var = a.variables[w.variable];
    const double widen = a.bound_options.widen * (var.hi - var.lo);
    const double new_bound = w.upper ? var.hi + widen : var.lo - widen;
    std::string need = "Widening it means /optimization/variables/" + w.name + " = [" +
                       sig(w.upper ? var.lo : new_bound, 4) + ", " +
                       sig(w.upper ? new_bound : var.hi, 4) + "] and a new run";
    // The velocity box may be the stage's pump-rate limits mapped by similarity
    // (optimize::design_variables narrows it): then those limits are what must move.
    const auto dv = design::from_string<design::DesignVariable>(w.name);
    if (dv == design::DesignVariable::kVelocity && in.design.stage && in.design.optimization &&
        in.design.optimization->variables[*dv]) {
      const double design_bound = (*in.design.optimization->variables[*dv])[w.upper ? 1 : 0];
      if (std::abs(design_bound - w.bound) > 1e-12 * std::max(1.0, std::abs(w.bound)))
        need +=
            "; this bound is the stage's pump-rate limit mapped to the model, so "
            "/stage/pump_rate_limits_m3_min must allow it too";
    }
    if (dv == design::DesignVariable::kConcentration && w.upper && new_bound >= 0.5)
      need += " (the concentration stays below 0.5)";
    if (!w.upper && new_bound <= 0 && dv != design::DesignVariable::kConcentration)
      need += " (the variable must stay above 0)";
    b.push_back(Paragraph{"Bound warning: " + w.message + ". " + need + ".", true});
  }
  return b;
}

std::string partial_dependence_caption(const RunAnalysis& a, std::size_t v) {
  const auto& var = a.variables[v];
  return "Partial dependence of the objective on " + var.name + " over its search box [" +
         sig(var.lo, 4) + ", " + sig(var.hi, 4) + "] (dotted lines), from " +
         (a.co_kriging ? "the co-kriging model of both tiers (its high tier)"
                       : "a single Gaussian process") +
         "; mean over " + std::to_string(a.pd_options.samples) +
         " quasi-random (Halton) points of the other variables. Band: ± the averaged posterior "
         "std-dev (1 σ), an upper bound on the std-dev of the averaged mean, so conservative. "
         "Points: every evaluation, by fidelity level, at its own values of the other variables; "
         "red dashed line: the confirmed optimum.";
}

}  // namespace sections

}  // namespace fracopt::report
