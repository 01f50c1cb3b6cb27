#include "cross_rules.hpp"

#include <cmath>

namespace fracopt::design::detail {
namespace {

using nlohmann::json;

std::string mm(double m) {
  return format_number(m * 1e3);
}

bool present(const json& root, const std::string& pointer) {
  return root.contains(json::json_pointer(pointer));
}

// multi_fidelity (optimize/options.cpp refuses the same at run time; here `validate` says it
// with the pointer): two distinct tiers, no constraint, a budget for its initial designs, and
// its own keys only with it.
template <class Ok>
void check_multi_fidelity(const Optimization& o, const json& root, const Ok& ok,
                          std::vector<Issue>& out) {
  if (!ok({"/optimization/algorithm"})) return;
  const bool mf = o.algorithm == "multi_fidelity";
  if (!mf) {
    // A value other than the default: the resolved echo (results files) writes every default,
    // and it must read back whatever the algorithm.
    const Optimization defaults;
    const std::pair<const char*, bool> given[] = {
        {"/optimization/fidelity_costs", o.fidelity_costs.has_value()},
        {"/optimization/initial_high_points",
         o.initial_high_points != defaults.initial_high_points}};
    for (const auto& [p, set] : given) {
      if (set && present(root, p)) {
        out.push_back({p, "applies only to /optimization/algorithm \"multi_fidelity\", got \"" +
                              o.algorithm + "\" (remove it or choose multi_fidelity)"});
      }
    }
    // The stop rule is the surrogate's too; `auto` may resolve to NLopt, which has none. A 1
    // is let through: the resolved echo of every results file written before the key became
    // optional holds the old default 1, whatever the algorithm.
    if (o.stop_ei_noise && *o.stop_ei_noise != 1.0 && o.algorithm != "surrogate" &&
        present(root, "/optimization/stop_ei_noise"))
      out.push_back({"/optimization/stop_ei_noise",
                     "applies only to /optimization/algorithm \"surrogate\" or "
                     "\"multi_fidelity\", got \"" +
                         o.algorithm + "\" (remove it or choose one of them)"});
  }
  if (ok({"/optimization/ladder"})) {
    if (mf && o.ladder.size() < 2) {
      out.push_back({"/optimization/ladder",
                     "must have at least 2 levels (low, high) for /optimization/algorithm "
                     "\"multi_fidelity\", got " +
                         std::to_string(o.ladder.size()) +
                         " (e.g. [\"screening\", \"standard\"])"});
    } else if (mf && o.ladder[0] == o.ladder[1]) {
      out.push_back({"/optimization/ladder",
                     "must start with two different levels for /optimization/algorithm "
                     "\"multi_fidelity\" (its tiers are told apart by their fidelity), got \"" +
                         std::string(to_string(o.ladder[0])) + "\" twice"});
    }
    if (o.fidelity_costs && ok({"/optimization/fidelity_costs"}) &&
        o.fidelity_costs->size() != o.ladder.size()) {
      out.push_back(
          {"/optimization/fidelity_costs", "must give one cost per /optimization/ladder level (" +
                                               std::to_string(o.ladder.size()) + "), got " +
                                               std::to_string(o.fidelity_costs->size())});
    }
  }
  if (!mf) return;
  if (ok({"/optimization/constraints/min_placed_fraction"}) && o.min_placed_fraction > 0) {
    out.push_back({"/optimization/constraints/min_placed_fraction",
                   "must be 0 (absent) with /optimization/algorithm \"multi_fidelity\": the "
                   "search has no constraint model (\"surrogate\" has one), got " +
                       format_number(o.min_placed_fraction)});
  }
  if (ok({"/optimization/max_evaluations"}) && o.max_evaluations < 4) {
    out.push_back({"/optimization/max_evaluations",
                   "must be >= 4 for /optimization/algorithm \"multi_fidelity\", got " +
                       std::to_string(o.max_evaluations)});
  }
  if (ok({"/optimization/initial_high_points"}) && o.initial_high_points == 1) {
    out.push_back({"/optimization/initial_high_points",
                   "must be 0 (auto) or >= 2 (the co-kriging needs two high-tier points), got 1"});
  }
}

// batch_size > 1 only where the search proposes in batches (optimize/options.cpp refuses the
// same at run time). Refused rather than ignored: a user who asks for batches wants the ranks
// busy, and an NLopt search would leave them idle without a word. "auto" batches when it
// resolves to the surrogate (max_evaluations <= 300, docs/optimization.md).
template <class Ok>
void check_batch_size(const Optimization& o, const Ok& ok, std::vector<Issue>& out) {
  if (o.batch_size <= 1 || !ok({"/optimization/batch_size", "/optimization/algorithm"})) return;
  if (o.algorithm == "surrogate" || o.algorithm == "multi_fidelity") return;
  if (o.algorithm == "auto") {
    if (!ok({"/optimization/max_evaluations"}) || o.max_evaluations <= 300) return;
    out.push_back({"/optimization/batch_size",
                   "must be 1 with /optimization/algorithm \"auto\" and max_evaluations " +
                       std::to_string(o.max_evaluations) +
                       " (> 300 resolves to GN_DIRECT_L, which proposes one point at a time), "
                       "got " +
                       std::to_string(o.batch_size) + " (choose \"surrogate\")"});
    return;
  }
  out.push_back(
      {"/optimization/batch_size", "must be 1 with /optimization/algorithm \"" + o.algorithm +
                                       "\" (NLopt proposes one point at a time; \"surrogate\" and "
                                       "\"multi_fidelity\" batch), got " +
                                       std::to_string(o.batch_size)});
}

}  // namespace

void check_cross_rules(const Design& d, const json& root, const std::set<std::string>& invalid,
                       std::vector<Issue>& out) {
  auto ok = [&](std::initializer_list<const char*> pointers) {
    for (const char* p : pointers) {
      for (const auto& bad : invalid) {
        if (bad.rfind(p, 0) == 0) return false;
      }
    }
    return true;
  };

  if (ok({"/proppant/diameter_mm", "/slot/width_mm"}) && d.proppant.diameter_m >= d.slot.width_m) {
    out.push_back({"/proppant/diameter_mm", "must be < /slot/width_mm (" + mm(d.slot.width_m) +
                                                "), got " + mm(d.proppant.diameter_m)});
  }
  // A parcel of the largest grains must fit across the gap, as a grain must.
  const auto& cg = d.numerics.coarse_grain;
  if (cg && ok({"/numerics/coarse_grain", "/proppant/diameter_mm", "/proppant/size_spread",
                "/slot/width_mm"})) {
    const double largest = *cg * 2.0 * d.proppant.largest_radius_m();
    if (largest >= d.slot.width_m)
      out.push_back(
          {"/numerics/coarse_grain", "must make the largest parcel narrower than /slot/width_mm (" +
                                         mm(d.slot.width_m) + "): k x the largest grain is " +
                                         mm(largest) + " mm, got k = " + format_number(*cg)});
  }
  const auto& overlap = d.proppant.coating.reference_overlap_m;
  if (ok({"/proppant/coating/reference_overlap_um", "/proppant/diameter_mm"}) && !overlap.rule &&
      overlap.value >= d.proppant.diameter_m) {
    // K of eq (9) divides by pi (R* d - d^2/4), which is positive only for d < 4 R* = diameter.
    out.push_back(
        {"/proppant/coating/reference_overlap_um",
         "must be < /proppant/diameter_mm (" + format_number(d.proppant.diameter_m * 1e6) +
             " um) so that K of eq (9) is positive, got " + format_number(overlap.value * 1e6)});
  }
  const auto& sof = d.proppant.coating.softening;
  // The clock's rules that read the field stage need one (field::softening_clock derives them).
  if (!d.stage && sof.time_scale.rule == TimeScaleRule::kSimilarity) {
    out.push_back({"/proppant/coating/softening/time_scale",
                   "\"similarity\" derives the clock from /stage/fracture_half_length_m, but the "
                   "design has no /stage: add one, or give softening minutes per model second "
                   "(2 is the paper's calibration, docs/calibration.md)"});
  }
  if (!d.stage && sof.age_at_inlet_min.rule == InletAgeRule::kWellboreTransit) {
    out.push_back({"/proppant/coating/softening/age_at_inlet_min",
                   "\"wellbore_transit\" derives the age from the stage's depth, casing and pump "
                   "rate, but the design has no /stage: add one, or give the age in minutes"});
  }
  if (d.proppant.coating.enabled &&
      ok({"/proppant/coating/softening/a", "/proppant/coating/softening/b",
          "/proppant/coating/softening/saturation_min"})) {
    const double p_max = sof.a * std::log(sof.saturation_min) + sof.b;
    if (!(p_max > 0)) {
      out.push_back({"/proppant/coating/softening/saturation_min",
                     "P_max = a ln(saturation_min) + b must be > 0, got " + format_number(p_max)});
    }
  }

  const auto& in = d.injection.inlet;
  if (ok({"/injection/inlet/y_min_mm", "/injection/inlet/y_max_mm"}) && in.y_min_m >= in.y_max_m) {
    out.push_back({"/injection/inlet/y_max_mm", "must be > /injection/inlet/y_min_mm (" +
                                                    mm(in.y_min_m) + "), got " + mm(in.y_max_m)});
  }
  if (ok({"/injection/inlet/y_max_mm", "/slot/height_mm"}) && in.y_max_m > d.slot.height_m) {
    out.push_back(
        {"/injection/inlet/y_max_mm",
         "must be <= /slot/height_mm (" + mm(d.slot.height_m) + "), got " + mm(in.y_max_m)});
  }

  const auto& sch = d.injection.schedule;
  if (ok({"/injection/schedule/mode"})) {
    if (sch.mode == ScheduleMode::kContinuous) {
      for (const char* p : {"/injection/schedule/pulse_s", "/injection/schedule/gap_s"}) {
        if (present(root, p)) {
          out.push_back({p,
                         "applies only to /injection/schedule/mode \"pulsed\", got mode "
                         "\"continuous\" (remove it or make the schedule pulsed)"});
        }
      }
      const bool opt_gap = d.optimization && d.optimization->variables.gap_s;
      const bool sweep_gap = d.sweep && d.sweep->vary.gap_s;
      if (opt_gap) {
        out.push_back({"/optimization/variables/gap_s",
                       "needs /injection/schedule/mode \"pulsed\", got \"continuous\""});
      }
      if (sweep_gap) {
        out.push_back(
            {"/sweep/vary/gap_s", "needs /injection/schedule/mode \"pulsed\", got \"continuous\""});
      }
    } else if (ok({"/injection/schedule/pulse_s", "/injection/schedule/duration_s"}) &&
               sch.pulse_s >= sch.duration_s) {
      out.push_back({"/injection/schedule/pulse_s",
                     "must be < /injection/schedule/duration_s (" + format_number(sch.duration_s) +
                         ") for a pulsed schedule to have a gap, got " +
                         format_number(sch.pulse_s)});
    }
  }

  const auto& fill = d.initial.fill;
  if (ok({"/initial/fill/count"}) && fill.count > 0) {
    struct Axis {
      const char* pointer;
      const std::array<double, 2>& range;
      double extent;
      const char* slot_key;
    };
    for (const Axis& a :
         {Axis{"/initial/fill/x_mm", fill.x_m, d.slot.length_m, "/slot/length_mm"},
          Axis{"/initial/fill/y_mm", fill.y_m, d.slot.height_m, "/slot/height_mm"}}) {
      if (!ok({a.pointer, a.slot_key})) continue;
      const std::string got = std::string("[") + mm(a.range[0]) + ", " + mm(a.range[1]) + "]";
      if (a.range[0] >= a.range[1]) {
        out.push_back({a.pointer, "must be [lo, hi] with lo < hi, got " + got});
      } else if (a.range[1] > a.extent) {
        out.push_back({a.pointer, std::string("must lie inside [0, ") + a.slot_key + "] = [0, " +
                                      mm(a.extent) + "], got " + got});
      }
    }
  }

  if (ok({"/numerics/cell_mm", "/slot/length_mm", "/slot/height_mm", "/slot/width_mm"})) {
    const double extents[3] = {d.slot.length_m, d.slot.height_m, d.slot.width_m};
    const char* names[3] = {"/slot/length_mm", "/slot/height_mm", "/slot/width_mm"};
    for (int i = 0; i < 3; ++i) {
      if (d.numerics.cell_m[i] > extents[i]) {
        out.push_back({"/numerics/cell_mm/" + std::to_string(i),
                       std::string("must be <= ") + names[i] + " (" + mm(extents[i]) + "), got " +
                           mm(d.numerics.cell_m[i])});
      }
    }
  }

  if (d.optimization) {
    bool any = false;
    for (DesignVariable v : kAllVariables) {
      const auto& b = d.optimization->variables[v];
      if (!b) continue;
      any = true;
      const std::string p = "/optimization/variables/" + std::string(to_string(v));
      if (ok({p.c_str()}) && !((*b)[0] < (*b)[1])) {
        out.push_back({p, "must be [lo, hi] with lo < hi, got [" + format_number((*b)[0]) + ", " +
                              format_number((*b)[1]) + "]"});
      }
    }
    if (!any && ok({"/optimization/variables"})) {
      out.push_back({"/optimization/variables",
                     "must give [lo, hi] for at least one of velocity_m_s, viscosity_mPa_s, "
                     "concentration, gap_s"});
    }
    check_multi_fidelity(*d.optimization, root, ok, out);
    check_batch_size(*d.optimization, ok, out);
  }
  if (d.sweep) {
    bool any = false;
    for (DesignVariable v : kAllVariables) any = any || d.sweep->vary[v].has_value();
    if (!any && ok({"/sweep/vary"})) {
      out.push_back({"/sweep/vary",
                     "must list values for at least one of velocity_m_s, viscosity_mPa_s, "
                     "concentration, gap_s"});
    }
  }

  if (d.stage) {
    const auto& s = *d.stage;
    if (ok({"/stage/fracture_width_mm", "/slot/width_mm"}) &&
        std::abs(s.fracture_width_m - d.slot.width_m) > 1e-9) {
      out.push_back({"/stage/fracture_width_mm",
                     "must equal /slot/width_mm (" + mm(d.slot.width_m) +
                         "): the similarity keeps the field's fracture width in the model, got " +
                         mm(s.fracture_width_m)});
    }
    if (ok({"/stage/horizontal_length_m", "/stage/measured_depth_m"}) &&
        s.horizontal_length_m > s.measured_depth_m) {
      out.push_back({"/stage/horizontal_length_m",
                     "must be <= /stage/measured_depth_m (" + format_number(s.measured_depth_m) +
                         "), got " + format_number(s.horizontal_length_m)});
    }
    if (ok({"/stage/pump_rate_limits_m3_min"}) &&
        !(s.pump_rate_limits_m3_s[0] < s.pump_rate_limits_m3_s[1])) {
      out.push_back({"/stage/pump_rate_limits_m3_min",
                     "must be [lo, hi] with lo < hi, got [" +
                         format_number(s.pump_rate_limits_m3_s[0] * 60) + ", " +
                         format_number(s.pump_rate_limits_m3_s[1] * 60) + "]"});
    }
  }
}

}  // namespace fracopt::design::detail
