#include "sections.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "fracopt/field/similarity.hpp"
#include "fracopt/field/softening_clock.hpp"
#include "fracopt/field/stage_design.hpp"
#include "fracopt/field/units.hpp"
#include "fracopt/sim/coating.hpp"

#include "charts.hpp"

namespace fracopt::report::sections {

using nlohmann::json;

double num_at(const json& j, const char* key) {
  if (!j.is_object() || !j.contains(key) || !j[key].is_number()) return NAN;
  return j[key].get<double>();
}

const json& sub(const json& j, const char* key) {
  static const json kNull;
  return j.is_object() && j.contains(key) ? j[key] : kNull;
}

namespace {

std::string sig(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[48];
  std::snprintf(buf, sizeof buf, "%.*g", digits, v);
  return buf;
}

std::string percent(double fraction, int digits) {
  return std::isfinite(fraction) ? fixed(100.0 * fraction, digits) + " %" : "–";
}

std::string unit_of(const std::string& variable) {
  if (variable == "velocity_m_s") return "m/s";
  if (variable == "viscosity_mPa_s") return "mPa·s";
  if (variable == "concentration") return "volume fraction";
  if (variable == "gap_s") return "model s";
  return "";
}

double median(std::vector<double> v) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !std::isfinite(x); }), v.end());
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

std::string design_string(const json& object, const char* key) {
  if (!object.is_object() || !object.contains(key)) return "";
  const auto& v = object[key];
  return v.is_string() ? v.get<std::string>() : v.dump();
}

bool stage_available(const json& sd) {
  return sd.is_object() && sd.contains("available") && sd["available"].is_boolean() &&
         sd["available"].get<bool>();
}

std::string fixed(double v, int digits) {
  if (!std::isfinite(v)) return "–";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*f", digits, v);
  return buf;
}

std::string objective_label(const ReportInput& in) {
  const bool score = in.design.optimization &&
                     in.design.optimization->objective == design::Objective::kMaxPoreScore;
  return score ? "pore score S" : "pore volume ratio C";
}

std::string capitalised(std::string text) {
  if (!text.empty() && text[0] >= 'a' && text[0] <= 'z')
    text[0] = static_cast<char>(text[0] - 'a' + 'A');
  return text;
}

Section overview(const ReportInput& in) {
  Section s{"Overview", {}};
  KeyValues kv;
  kv.items.push_back({"design", design_string(in.design_raw, "name")});
  kv.items.push_back({"results file", in.file_name});
  kv.items.push_back({"kind", in.optimize ? "optimization (fracopt optimize)"
                                          : "single simulation (fracopt simulate)"});
  if (in.optimize && in.extra.optimum) {
    const auto& pv = sub(*in.extra.optimum, "pore_volume_ratio");
    const double mean = pv.is_number() ? pv.get<double>() : num_at(pv, "mean");
    kv.items.push_back({"confirmed " + objective_label(in),
                        fixed(mean, 3) + " ± " + fixed(num_at(pv, "std_dev"), 3) +
                            " (std-dev over " + sig(num_at(pv, "replicas"), 3) + " replicas)"});
  } else if (in.summary) {
    kv.items.push_back({"pore volume ratio C", fixed(in.summary->pore_volume_ratio, 3)});
    if (in.summary->objective)
      kv.items.push_back({"pore score S (mean over the final window)",
                          fixed(in.summary->objective->pore_score_mean, 3)});
  }
  if (in.summary)
    kv.items.push_back({"simulation status", std::string(io::to_string(in.summary->status))});
  s.blocks.push_back(kv);
  if (in.design_name_invalid)
    s.blocks.push_back(Paragraph{
        "The design name stored in this file is not a valid design name ([A-Za-z0-9._-]+); it "
        "is shown escaped and was not used.",
        true});
  s.blocks.push_back(Paragraph{
      "C = 1 − V_p / (V_t φ_pack) (paper eqs. 15–16): the share of the sandbank envelope "
      "between its edges that is not packed proppant — higher means more open flow channels "
      "between the proppant pillars."});
  return s;
}

Section stage_and_well(const ReportInput& in) {
  Section s{"Stage and well", {}};
  if (!in.design.stage) {
    s.blocks.push_back(
        Paragraph{"The design has no stage block: no well or stage to report.", true});
    return s;
  }
  const auto& st = *in.design.stage;
  const json& raw = sub(in.design_raw, "stage");
  const auto id = field::standard_casing_id_m(st.casing_od_m);
  KeyValues kv;
  kv.items = {
      {"well", design_string(raw, "well")},
      {"stage", std::to_string(st.stage_number)},
      {"formation", design_string(raw, "formation")},
      {"measured depth",
       fixed(st.measured_depth_m, 0) + " m (" + fixed(st.measured_depth_m / 0.3048, 0) + " ft)"},
      {"horizontal section", fixed(st.horizontal_length_m, 0) + " m"},
      {"casing",
       "OD " + fixed(st.casing_od_m * 1e3, 1) + " mm" +
           (id ? ", ID " + fixed(*id * 1e3, 1) + " mm (assumed wall, docs/field-mapping.md)"
               : ", ID unknown (size not in the casing table)")},
      {"clusters × wings", std::to_string(st.clusters) + " × " + std::to_string(st.wings)},
      {"fracture (each wing)", "height " + fixed(st.fracture_height_m, 1) + " m, half-length " +
                                   fixed(st.fracture_half_length_m, 0) + " m, width " +
                                   fixed(st.fracture_width_m * 1e3, 1) + " mm"},
      {"pump rate limits", fixed(st.pump_rate_limits_m3_s[0] * 60, 1) + "–" +
                               fixed(st.pump_rate_limits_m3_s[1] * 60, 1) + " m³/min"},
      {"planned clean fluid", fixed(st.stage_fluid_m3, 0) + " m³"},
      {"reference proppant (continuous design)", fixed(st.stage_proppant_kg / 1e3, 1) + " t"},
  };
  s.blocks.push_back(kv);
  return s;
}

Section optimum(const ReportInput& in) {
  Section s{"Optimum (model scale)", {}};
  if (!in.extra.optimum) {
    s.blocks.push_back(Paragraph{"The file holds no /optimum: the run did not finish.", true});
    return s;
  }
  const json& o = *in.extra.optimum;
  const json& pv = sub(o, "pore_volume_ratio");
  const json& ev = sub(o, "evaluations");
  KeyValues kv;
  kv.items.push_back({"algorithm", design_string(o, "algorithm")});
  kv.items.push_back(
      {"termination",
       design_string(o, "termination") +
           (o.contains("nlopt_result") ? " [" + design_string(o, "nlopt_result") + "]" : "")});
  kv.items.push_back({"completed", design_string(o, "completed")});
  kv.items.push_back({objective_label(in) + " at the optimum",
                      fixed(pv.is_number() ? pv.get<double>() : num_at(pv, "mean"), 3) + " ± " +
                          fixed(num_at(pv, "std_dev"), 3) + " (std-dev), " +
                          sig(num_at(pv, "replicas"), 3) + " replicas at fidelity " +
                          design_string(pv, "fidelity")});
  if (o.contains("feasible")) kv.items.push_back({"feasible", design_string(o, "feasible")});
  if (ev.is_object())
    kv.items.push_back({"evaluations", sig(num_at(ev, "total"), 6) + " (" +
                                           sig(num_at(ev, "new"), 6) + " new, " +
                                           sig(num_at(ev, "from_journal"), 6) + " resumed, " +
                                           sig(num_at(ev, "failed"), 6) + " failed, " +
                                           sig(num_at(ev, "cache_hits"), 6) + " cache hits)"});
  if (o.contains("wall_time_s"))
    kv.items.push_back({"wall time", fixed(num_at(o, "wall_time_s") / 60.0, 1) + " min"});
  if (o.contains("failure_policy"))
    kv.items.push_back({"failed evaluations", design_string(o, "failure_policy")});
  s.blocks.push_back(kv);

  Table t;
  t.caption = "Design variables";
  t.header = {"variable", "unit", "lower bound", "upper bound", "optimum"};
  t.numeric = {false, false, true, true, true};
  const json& bounds = sub(o, "bounds");
  const json& x = sub(o, "x");
  const auto* opt = in.design.optimization ? &*in.design.optimization : nullptr;
  for (const auto v : design::kAllVariables) {
    const std::string name(design::to_string(v));
    std::string lo = "–", hi = "–";
    if (bounds.is_object() && bounds.contains(name) && bounds[name].is_array() &&
        bounds[name].size() == 2 && bounds[name][0].is_number() && bounds[name][1].is_number()) {
      lo = sig(bounds[name][0].get<double>(), 4);
      hi = sig(bounds[name][1].get<double>(), 4);
    } else if (opt && opt->variables[v]) {
      lo = sig((*opt->variables[v])[0], 4);
      hi = sig((*opt->variables[v])[1], 4);
    }
    const double val = num_at(x, name.c_str());
    if (!std::isfinite(val) && lo == "–") continue;
    t.rows.push_back(
        {name, unit_of(name), lo, hi, std::isfinite(val) ? sig(val, 4) : "fixed (not varied)"});
  }
  s.blocks.push_back(t);
  return s;
}

Table fidelity_use_table(const io::EvaluationRows& r) {
  struct Use {
    int n = 0, failed = 0;
    std::vector<double> wall;
    double best = NAN;
  };
  std::map<std::string, Use> uses;
  for (std::size_t i = 0; i < r.size(); ++i) {
    Use& u = uses[r.fidelity[i].empty() ? "(unnamed)" : r.fidelity[i]];
    ++u.n;
    u.wall.push_back(r.wall_time_s[i]);
    if (r.status[i] != "ok" || !std::isfinite(r.pore_volume_ratio[i])) {
      ++u.failed;
      continue;
    }
    u.best =
        std::isfinite(u.best) ? std::max(u.best, r.pore_volume_ratio[i]) : r.pore_volume_ratio[i];
  }
  Table t;
  t.caption = "Fidelity presets used";
  t.header = {"fidelity", "evaluations", "failed", "median wall time (s)", "best C"};
  t.numeric = {false, true, true, true, true};
  for (const auto& [name, u] : uses)
    t.rows.push_back({name, std::to_string(u.n), std::to_string(u.failed), sig(median(u.wall), 3),
                      fixed(u.best, 3)});
  return t;
}

std::optional<Table> screen_vs_confirm_table(const io::EvaluationRows& r) {
  // Points by their exact variables: confirmations repeat the screened point with new seeds.
  std::map<std::vector<double>, std::pair<std::vector<double>, std::vector<double>>> points;
  std::map<std::vector<double>, std::string> confirm_fidelity;
  for (std::size_t i = 0; i < r.size(); ++i) {
    if (r.status[i] != "ok" || !std::isfinite(r.pore_volume_ratio[i])) continue;
    auto& p = points[r.x[i]];
    if (r.phase[i] == "confirm") {
      p.second.push_back(r.pore_volume_ratio[i]);
      confirm_fidelity[r.x[i]] = r.fidelity[i];
    } else {
      p.first.push_back(r.pore_volume_ratio[i]);
    }
  }
  Table t;
  t.caption = "Screening against confirmation at the same point";
  t.header = {"point", "screening C", "confirmation C (mean ± std-dev, n)", "fidelity",
              "difference"};
  t.numeric = {false, true, true, false, true};
  const auto mean = [](const std::vector<double>& v) {
    double s = 0;
    for (double x : v) s += x;
    return s / static_cast<double>(v.size());
  };
  for (const auto& [x, p] : points) {
    if (p.first.empty() || p.second.empty()) continue;
    const double ms = mean(p.first), mc = mean(p.second);
    double var = 0;
    for (double c : p.second) var += (c - mc) * (c - mc);
    const double sd = p.second.size() > 1 ? std::sqrt(var / (p.second.size() - 1)) : NAN;
    std::string label;
    for (std::size_t v = 0; v < x.size() && v < r.variable_names.size(); ++v)
      label += (v ? ", " : "") + r.variable_names[v] + " " + sig(x[v], 4);
    t.rows.push_back(
        {label, fixed(ms, 3),
         fixed(mc, 3) + " ± " + fixed(sd, 3) + " (" + std::to_string(p.second.size()) + ")",
         confirm_fidelity[x], fixed(ms - mc, 3)});
  }
  if (t.rows.empty()) return std::nullopt;
  return t;
}

Section stage_design(const ReportInput& in, const json& sd, bool from_file) {
  Section s{"Stage design (field units)", {}};
  if (!stage_available(sd)) {
    s.blocks.push_back(Paragraph{"No field mapping: " + design_string(sd, "reason") + ".", true});
    return s;
  }
  s.blocks.push_back(Paragraph{
      std::string(from_file ? "From /stage_design of the results file. "
                            : "Computed by the report from the design and ") +
      (from_file ? "" : (in.optimize ? "the stored /optimum. " : "its simulated point. ")) +
      "Pump rate by velocity similarity, times by the time scale factor (see the assumptions "
      "below)."});
  const std::string status = design_string(sd, "pump_rate_status");
  const json& lim = sub(sd, "pump_rate_limits_m3_min");
  KeyValues kv;
  kv.items.push_back({"pump rate", fixed(num_at(sd, "pump_rate_m3_min"), 2) + " m³/min = " +
                                       fixed(num_at(sd, "pump_rate_bbl_min"), 1) + " bbl/min"});
  if (lim.is_array() && lim.size() == 2 && lim[0].is_number() && lim[1].is_number())
    kv.items.push_back(
        {"stage pump-rate limits",
         fixed(lim[0].get<double>(), 1) + "–" + fixed(lim[1].get<double>(), 1) +
             " m³/min: " + (status == "within_limits" ? "within" : status + " (not clipped)")});
  kv.items.push_back({"fluid viscosity", fixed(num_at(sd, "viscosity_mPa_s"), 1) + " mPa·s"});
  if (sub(sd, "pulse_on_s").is_number()) {
    kv.items.push_back({"sand pulse (on)", fixed(num_at(sd, "pulse_on_s"), 0) + " s = " +
                                               fixed(num_at(sd, "pulse_on_s") / 60, 2) + " min"});
    kv.items.push_back({"clean gap (off)", fixed(num_at(sd, "pulse_gap_s"), 0) + " s = " +
                                               fixed(num_at(sd, "pulse_gap_s") / 60, 2) + " min"});
  } else {
    kv.items.push_back({"schedule", "continuous sand (no pulses)"});
  }
  const json& tot = sub(sd, "totals");
  kv.items.push_back({"clean fluid / slurry", fixed(num_at(tot, "clean_m3"), 0) + " m³ / " +
                                                  fixed(num_at(tot, "slurry_m3"), 0) + " m³"});
  kv.items.push_back(
      {"proppant", fixed(num_at(tot, "proppant_kg") / 1e3, 1) + " t (" +
                       fixed(field::tonnes_to_lbm(num_at(tot, "proppant_kg") / 1e3) / 1e3, 0) +
                       " klbm)"});
  kv.items.push_back({"pumping time", fixed(num_at(tot, "time_min"), 0) + " min"});
  kv.items.push_back({"proppant saved vs continuous injection",
                      percent(num_at(sd, "proppant_saved_fraction"), 1) +
                          " (same fluid, same concentration, no gaps: " +
                          fixed(num_at(sd, "continuous_proppant_kg") / 1e3, 1) + " t)"});
  const double vs_ref = num_at(sd, "proppant_saved_vs_reference_fraction");
  if (std::isfinite(vs_ref))
    kv.items.push_back(
        {"proppant vs the stage's reference mass",
         (vs_ref >= 0 ? percent(vs_ref, 1) + " less than " : percent(-vs_ref, 1) + " more than ") +
             fixed(num_at(sd, "reference_proppant_kg") / 1e3, 1) + " t"});
  const json& wb = sub(sd, "wellbore");
  const json& soft = sub(sd, "softening");
  if (sub(wb, "transit_min").is_number()) {
    kv.items.push_back({"wellbore volume / transit to the perforations",
                        fixed(num_at(wb, "volume_m3"), 1) + " m³ / " +
                            fixed(num_at(wb, "transit_min"), 1) + " min"});
  }
  if (soft.is_object())
    kv.items.push_back({"coating on arrival at the perforations",
                        "P = " + fixed(num_at(soft, "penetration_on_arrival"), 1) + " of P_max " +
                            fixed(num_at(soft, "penetration_max"), 1) + " (" +
                            percent(num_at(soft, "fraction_on_arrival"), 0) + " softened; " +
                            "saturates after " + fixed(num_at(soft, "saturation_min"), 0) +
                            " min)"});
  s.blocks.push_back(kv);
  for (auto& b : stage_comparison(sd)) s.blocks.push_back(std::move(b));

  Table c;
  c.caption = "Proppant concentration — the same slurry in four measures (say which one you quote)";
  c.header = {"measure", "basis", "value"};
  c.numeric = {false, false, true};
  c.rows = {
      {"volume fraction c", "grain volume / slurry volume (the model's concentration)",
       fixed(num_at(sd, "concentration_volume_fraction"), 4)},
      {"kg/m³ of slurry", "proppant mass / slurry volume = c ρ_p",
       fixed(num_at(sd, "concentration_kg_m3_slurry"), 1)},
      {"kg/m³ of clean fluid", "proppant mass / clean fluid volume = c ρ_p / (1 − c)",
       fixed(num_at(sd, "concentration_kg_m3_clean"), 1)},
      {"ppa (lbm/gal)", "pounds of proppant added per US gallon of clean fluid",
       fixed(num_at(sd, "concentration_ppa"), 3)},
      {"sand ratio",
       "bulk proppant volume / clean fluid volume (bulk density " +
           fixed(num_at(sd, "proppant_bulk_density_kg_m3"), 0) + " kg/m³)",
       percent(num_at(sd, "sand_ratio"), 1)},
  };
  s.blocks.push_back(c);
  const json& diags = sub(sd, "diagnostics");
  if (diags.is_array())
    for (const auto& d : diags)
      if (d.is_string()) s.blocks.push_back(Paragraph{d.get<std::string>(), true});
  return s;
}

Section pump_schedule(const json& sd) {
  Section s{"Pump schedule", {}};
  const json& rows = sub(sd, "schedule");
  if (!rows.is_array() || rows.empty()) {
    s.blocks.push_back(Paragraph{"No schedule (see the diagnostics above).", true});
    return s;
  }
  const json& rules = sub(sd, "schedule_rules");
  s.blocks.push_back(Paragraph{
      "Pad " + percent(num_at(rules, "pad_fraction_of_stage_fluid"), 0) +
      " of the planned clean fluid, then alternating sand pulses and clean gaps at the optimum "
      "concentration (" +
      sig(num_at(rules, "pulse_cycles"), 6) +
      " pulses, the last cut to the fluid left), then a flush of " +
      sig(num_at(rules, "flush_wellbore_volumes"), 3) +
      " wellbore volume. One rate throughout. Volumes per step; time cumulative."});
  // Long pulsed schedules are shown head and tail; every row is in /stage_design.
  std::vector<std::size_t> shown;
  const std::size_t n = rows.size();
  if (n <= 30) {
    for (std::size_t i = 0; i < n; ++i) shown.push_back(i);
  } else {
    for (std::size_t i = 0; i < 9; ++i) shown.push_back(i);
    shown.push_back(SIZE_MAX);
    for (std::size_t i = n - 5; i < n; ++i) shown.push_back(i);
  }
  const auto pulse = [](const json& r) {
    const json& p = sub(r, "pulse");
    return p.is_string() ? p.get<std::string>() : std::string("–");
  };
  Table m;
  m.caption = "Metric units";
  m.header = {
      "step",       "fluid",       "pulse",         "rate (m³/min)",       "duration (min)",
      "clean (m³)", "slurry (m³)", "proppant (kg)", "conc. (kg/m³ clean)", "cumulative (min)"};
  m.numeric = {true, false, false, true, true, true, true, true, true, true};
  Table f;
  f.caption = "Oilfield units";
  f.header = {"step",         "fluid",          "pulse",       "rate (bbl/min)",  "clean (bbl)",
              "slurry (bbl)", "proppant (lbm)", "conc. (ppa)", "cumulative (min)"};
  f.numeric = {true, false, false, true, true, true, true, true, true};
  for (const std::size_t i : shown) {
    if (i == SIZE_MAX) {
      const std::string gap =
          "… " + std::to_string(n - 14) + " more steps, the same pulse and gap …";
      m.rows.push_back({"", gap, "", "", "", "", "", "", "", ""});
      f.rows.push_back({"", gap, "", "", "", "", "", "", ""});
      continue;
    }
    const json& r = rows[i];
    m.rows.push_back({sig(num_at(r, "step"), 6), design_string(r, "fluid"), pulse(r),
                      fixed(num_at(r, "rate_m3_min"), 2), fixed(num_at(r, "duration_min"), 2),
                      fixed(num_at(r, "clean_m3"), 1), fixed(num_at(r, "slurry_m3"), 1),
                      fixed(num_at(r, "proppant_kg"), 0),
                      fixed(num_at(r, "concentration_kg_m3_clean"), 1),
                      fixed(num_at(r, "cumulative_min"), 1)});
    f.rows.push_back({sig(num_at(r, "step"), 6), design_string(r, "fluid"), pulse(r),
                      fixed(num_at(r, "rate_bbl_min"), 1), fixed(num_at(r, "clean_bbl"), 0),
                      fixed(num_at(r, "slurry_bbl"), 0), fixed(num_at(r, "proppant_lbm"), 0),
                      fixed(num_at(r, "concentration_ppa"), 2),
                      fixed(num_at(r, "cumulative_min"), 1)});
  }
  const json& tot = sub(sd, "totals");
  m.rows.push_back({"", "total", "", "", fixed(num_at(tot, "time_min"), 1),
                    fixed(num_at(tot, "clean_m3"), 1), fixed(num_at(tot, "slurry_m3"), 1),
                    fixed(num_at(tot, "proppant_kg"), 0), "", ""});
  f.rows.push_back({"", "total", "", "", fixed(num_at(tot, "clean_m3") / field::kBarrel_m3, 0),
                    fixed(num_at(tot, "slurry_m3") / field::kBarrel_m3, 0),
                    fixed(num_at(tot, "proppant_kg") / field::kPound_kg, 0), "", ""});
  s.blocks.push_back(m);
  s.blocks.push_back(f);
  return s;
}

// C and the pore score at the end and over the final window, and the formulation that made them
// (issue 16; docs/metrics.md "Pore score").
namespace {
void objective_rows(const io::ObjectiveSummary& o, KeyValues& kv) {
  const auto text = [&](const char* key) {
    const auto it = o.formulation.find(key);
    return it != o.formulation.end() && it->is_string() ? it->get<std::string>() : std::string("?");
  };
  const auto number = [&](const char* key) {
    const auto it = o.formulation.find(key);
    return it != o.formulation.end() && it->is_number() ? it->get<double>() : 0.0;
  };
  kv.items.push_back({"pore score S = V_h / (V_t + V_ref) at the end", fixed(o.pore_score, 3)});
  const std::string window = "over " + fixed(o.window_start_s, 3) + "–" + fixed(o.window_end_s, 3) +
                             " s, " + std::to_string(o.samples) + " samples";
  kv.items.push_back({"C mean ± std " + window, fixed(o.pore_volume_ratio_mean, 3) + " ± " +
                                                    fixed(o.pore_volume_ratio_std, 3)});
  kv.items.push_back(
      {"S mean ± std " + window, fixed(o.pore_score_mean, 3) + " ± " + fixed(o.pore_score_std, 3)});
  std::string settle = text("settle_rule");
  if (settle == "displacement")
    settle += " below " + sig(number("settle_displacement_m") * 1e3, 3) + " mm over " +
              sig(number("settle_window_s"), 3) + " s";
  else if (settle == "speed")
    settle += " below " + sig(number("settle_speed_m_s") * 1e3, 3) + " mm/s for " +
              sig(number("settle_dwell_s"), 3) + " s";
  kv.items.push_back({"formulation", "outline " + text("outline") + ", V_ref " +
                                         sig(o.reference_volume_m3 * 1e6, 3) + " cm³, window " +
                                         text("average_window") + ", settled: " + settle +
                                         ", stop " + text("stop_rule") + " (run ended at " +
                                         fixed(o.end_time_s, 3) + " s)"});
}
}  // namespace

Section simulation(const ReportInput& in) {
  const io::Summary& sm = *in.summary;
  Section s{in.optimize ? "Simulation at the optimum" : "Simulation result", {}};
  KeyValues kv;
  kv.items.push_back({"status", std::string(io::to_string(sm.status))});
  kv.items.push_back({"pore volume ratio C", fixed(sm.pore_volume_ratio, 3)});
  const auto mm = [](const std::optional<double>& v) {
    return v ? fixed(*v * 1e3, 1) + " mm" : "none";
  };
  std::string extent = mm(sm.bank.left_m) + " / " + mm(sm.bank.right_m);
  if (sm.bank.left_m && sm.bank.right_m && in.design.slot.length_m > 0) {
    // A bank of a column or two makes C the porosity of a few grains: say how much of the slot
    // it covers so nobody reads a marginal deposit as a sandbank (seen in the well-X report).
    const double share = (*sm.bank.right_m - *sm.bank.left_m) / in.design.slot.length_m;
    extent += " (" + fixed(100 * share, 0) + " % of the slot length" +
              (share < 0.2 ? ": a marginal deposit, C describes a few grains" : "") + ")";
  }
  kv.items.push_back({"bank from / to", extent});
  kv.items.push_back({"equilibrium bank height", mm(sm.bank.equilibrium_height_m)});
  kv.items.push_back({"bank envelope V_t / particle volume V_p",
                      sig(sm.bank.volume_m3 * 1e6, 4) + " cm³ / " +
                          sig(sm.bank.particle_volume_m3 * 1e6, 4) + " cm³"});
  kv.items.push_back({"particles injected / settled / exited / in flight",
                      std::to_string(sm.particles.injected) + " / " +
                          std::to_string(sm.particles.settled) + " / " +
                          std::to_string(sm.particles.exited) + " / " +
                          std::to_string(sm.particles.in_flight)});
  kv.items.push_back({"adhesive clusters (2+ particles)", std::to_string(sm.particles.clusters)});
  if (sm.objective) objective_rows(*sm.objective, kv);
  kv.items.push_back({"wall time", fixed(sm.wall_time_s, 1) + " s (" +
                                       std::to_string(sm.steps.dem) + " DEM, " +
                                       std::to_string(sm.steps.cfd) + " CFD steps)"});
  s.blocks.push_back(kv);
  if (!sm.stages.empty()) {
    Table t;
    t.caption = "Transport stages (paper section 3.1), detected from the bank's growth";
    t.header = {"stage", "begins at (model s)"};
    t.numeric = {false, true};
    for (const auto& st : sm.stages) t.rows.push_back({st.name, fixed(st.start_s, 2)});
    s.blocks.push_back(t);
  }
  for (const auto& d : sm.diagnostics) s.blocks.push_back(Paragraph{d, true});
  return s;
}

Section design_inputs(const ReportInput& in) {
  const auto& d = in.design;
  Section s{in.optimize ? "Model inputs (the design file; the optimizer varied the variables "
                          "of the optimum table)"
                        : "Model inputs (the design as simulated)",
            {}};
  Table t;
  t.header = {"quantity", "value"};
  t.numeric = {false, true};
  const auto& sch = d.injection.schedule;
  t.rows = {
      {"slot length × height × width", fixed(d.slot.length_m * 1e3, 0) + " × " +
                                           fixed(d.slot.height_m * 1e3, 0) + " × " +
                                           fixed(d.slot.width_m * 1e3, 1) + " mm"},
      {"inlet velocity", sig(d.injection.velocity_m_s, 4) + " m/s"},
      {"fluid viscosity / density", sig(d.fluid.viscosity_Pa_s * 1e3, 4) + " mPa·s / " +
                                        sig(d.fluid.density_kg_m3, 4) + " kg/m³"},
      {"concentration", sig(d.injection.concentration, 4) + " (volume fraction)"},
      {"schedule", sch.mode == design::ScheduleMode::kPulsed
                       ? "pulsed " + sig(sch.pulse_s, 3) + " s on / " + sig(sch.gap_s, 3) + " s off"
                       : "continuous"},
      {"model time simulated", sig(sch.duration_s, 4) + " s"},
      {"proppant diameter / density", sig(d.proppant.diameter_m * 1e3, 3) + " mm / " +
                                          sig(d.proppant.density_kg_m3, 4) + " kg/m³"},
      {"coating", d.proppant.coating.enabled
                      ? "on, F_vis,max " + sig(d.proppant.coating.max_adhesion_force_N, 3) + " N"
                      : "off (conventional sand)"},
      {"packed solid fraction φ_pack", sig(d.bank.packed_solid_fraction, 3)},
  };
  s.blocks.push_back(t);
  return s;
}

Section fidelity(const ReportInput& in) {
  Section s{"Fidelity (numerical knobs)", {}};
  nlohmann::ordered_json knobs;
  std::string source;
  if (in.summary) {
    knobs = in.summary->fidelity;
    source = "of the simulation reported above";
  } else if (in.extra.evaluations) {
    // The most expensive preset the run used: that of the last confirmed evaluation.
    const auto& r = *in.extra.evaluations;
    for (std::size_t i = r.size(); i-- > 0;) {
      if (r.summary_json[i].empty()) continue;
      try {
        const auto j = nlohmann::ordered_json::parse(r.summary_json[i]);
        if (j.contains("fidelity") && j["fidelity"].is_object()) {
          knobs = j["fidelity"];
          source = "of the last evaluation (row " + std::to_string(i + 1) + ")";
          break;
        }
      } catch (const nlohmann::json::exception&) {
      }
    }
  }
  if (!knobs.is_object()) {
    s.blocks.push_back(Paragraph{"The file records no fidelity knobs.", true});
    return s;
  }
  Table t;
  t.caption = "Knobs " + source;
  t.header = {"knob", "value"};
  t.numeric = {false, true};
  for (const auto& [k, v] : knobs.items())
    t.rows.push_back({k, v.is_string() ? v.get<std::string>() : v.dump()});
  s.blocks.push_back(t);
  s.blocks.push_back(Paragraph{
      "The accuracy each knob costs is measured against the reference preset on a calibration "
      "scene (the project's reports/ folder); this file holds only the preset used."});
  return s;
}

Section assumptions(const ReportInput& in, const json& sd) {
  const auto& d = in.design;
  const auto& soft = d.proppant.coating.softening;
  Section s{"Similarity assumptions and calibration values", {}};
  Bullets b;
  b.items.push_back(
      "Velocity similarity: the model keeps the field fracture's width and fluid, so the slot "
      "velocity equals the field's (same Reynolds number); pump rate Q = v · clusters · wings · "
      "fracture height · width.");
  if (stage_available(sd)) {
    b.items.push_back(
        "Time scale factor " + fixed(num_at(sd, "time_scale_factor"), 1) +
        " (field s per model s), by fracture " +
        (design_string(sd, "time_scaling") == "height" ? "height / slot height"
                                                       : "half-length / slot length") +
        ": pulse and gap times in field seconds are the model's times × this factor.");
  } else {
    b.items.push_back("No stage block: no time scale factor, no field quantities.");
  }
  if (d.proppant.coating.enabled) {
    // The clock the model ran: the stage design's (at the mapped point) or the design's own.
    const std::string clock =
        stage_available(sd) && sub(sd, "softening_clock").contains("model_clock")
            ? design_string(sub(sd, "softening_clock"), "model_clock")
            : field::softening_clock(d).describe();
    b.items.push_back("Softening law P(t) = " + sig(soft.a, 5) + " ln(t) + " + sig(soft.b, 5) +
                      " (t in minutes), saturating at " + sig(soft.saturation_min, 3) +
                      " min. The model ran the " + clock +
                      ". A number is a calibration (2: the paper's 10-minute lab softening "
                      "compressed into its 5 s run); \"similarity\" is the field clock, which "
                      "runs " +
                      (stage_available(sd)
                           ? fixed(num_at(sub(sd, "softening_clock"), "field_min_per_model_s"), 2) +
                                 " field minutes per model second"
                           : std::string("at a rate set by the stage")) +
                      ".");
    b.items.push_back(std::string("Particle–wall adhesion ") +
                      (d.proppant.coating.wall_adhesion
                           ? "on: the coating also holds grains to the fracture faces"
                           : "off: the coating acts between grains only") +
                      "; rolling resistance model " +
                      std::string(design::to_string(d.contact.rolling_model)) + " (μ_r " +
                      sig(d.contact.particle_particle.rolling_friction, 3) + " grain–grain, " +
                      sig(d.contact.particle_wall.rolling_friction, 3) + " grain–wall).");
    const sim::CoatingAdhesion adh = sim::coating_adhesion(d);
    b.items.push_back(
        "Maximum adhesion force F_vis,max = " + sig(d.proppant.coating.max_adhesion_force_N, 3) +
        " N at reference overlap δ_n,max = " + sig(adh.reference_overlap_m * 1e6, 3) +
        " µm (paper eq. 9; " +
        (adh.resting ? "\"resting\": the adhesive equilibrium overlap, so F_vis,max is the "
                       "adhesion of a resting contact"
                     : "given in the design") +
        "); a calibration value.");
  } else {
    b.items.push_back("Uncoated proppant: no adhesion, no softening.");
  }
  b.items.push_back("Packed solid fraction φ_pack = " + sig(d.bank.packed_solid_fraction, 3) +
                    " in C = 1 − V_p / (V_t φ_pack); a particle counts as settled below " +
                    sig(d.bank.settle_speed_m_s * 1e3, 3) + " mm/s for " +
                    sig(d.bank.settle_dwell_s, 3) + " s.");
  b.items.push_back(
      "Wellbore transit: plug flow down the production casing at the pump rate, surface lines "
      "ignored; the casing wall is assumed from its OD (docs/field-mapping.md).");
  s.blocks.push_back(b);
  return s;
}

Section limitations(const ReportInput& in) {
  const auto& slot = in.design.slot;
  Section s{"What the model does not capture", {}};
  Bullets b;
  b.items = {
      "A " + fixed(slot.length_m * 1e3, 0) + " × " + fixed(slot.height_m * 1e3, 0) + " × " +
          fixed(slot.width_m * 1e3, 0) +
          " mm slot stands for a fracture wing of tens of metres: rigid, parallel, "
          "smooth walls of constant width — no fracture propagation, width taper, roughness, "
          "tortuosity, natural fractures or leak-off into the formation.",
      "Closure: the bank is measured while the fracture is open; proppant embedment, crushing "
      "and the compaction of the pillars under closure stress are not modelled, so the pore "
      "volume ratio is not a conductivity.",
      "One perforation cluster's wing is simulated; the uneven split of rate and proppant "
      "between clusters (stress shadowing, perforation erosion) is not.",
      "The fluid is Newtonian at the stated viscosity; shear thinning, viscoelastic suspension "
      "of the crosslinked or friction-reduced fluids used in the field, temperature and "
      "breaker effects are absent.",
      "The coating's softening follows one laboratory fit; its dependence on temperature, "
      "fluid chemistry and shear in the wellbore and perforations is not modelled, nor is "
      "cluster break-up at the perforations.",
      "Field times come from one similarity ratio; gravity settling and fluid transport do not "
      "scale alike, so field pulse times are indicative. The paper's field optimum "
      "(\"2–3 s\" pulse intervals) is not reproduced by its own conversion "
      "(docs/field-mapping.md).",
      "DEM results are noisy: the optimum's spread is that of the replicas at the confirming "
      "fidelity, not a full uncertainty.",
  };
  if (in.design.proppant.coating.enabled) {
    b.items.push_back(
        "The coating's strength F_vis,max is not given by the paper; it is calibrated on a "
        "model slot to form a floor bank, not against the paper's timeline (its bank starts "
        "later than the paper's). Pore volume ratios compare designs under that one "
        "calibration; their absolute values are not the paper's (docs/calibration.md).");
  }
  s.blocks.push_back(b);
  return s;
}

}  // namespace fracopt::report::sections
