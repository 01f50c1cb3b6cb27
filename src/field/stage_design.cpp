#include "fracopt/field/stage_design.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "fracopt/design/errors.hpp"
#include "fracopt/field/similarity.hpp"
#include "fracopt/field/softening_clock.hpp"
#include "fracopt/field/units.hpp"

namespace fracopt::field {

namespace {

std::string fixed(double v, int digits) {
  std::ostringstream o;
  o.setf(std::ios::fixed);
  o.precision(digits);
  o << v;
  return o.str();
}

// Steps stop when this little clean fluid is left (m³): rounding, not a step anyone pumps.
constexpr double kVolumeEps_m3 = 1e-9;
// A stage needing more rows than this has a pulse far shorter than anyone can switch a valve.
constexpr int kMaxSteps = 100000;

ScheduleStep clean_step(const std::string& fluid, double volume_m3, double rate_m3_min) {
  ScheduleStep s;
  s.fluid = fluid;
  s.rate_m3_min = rate_m3_min;
  s.clean_m3 = volume_m3;
  s.slurry_m3 = volume_m3;
  s.duration_min = volume_m3 / rate_m3_min;
  return s;
}

// A sand-laden step carrying `clean_m3` of clean fluid at volume fraction c.
ScheduleStep slurry_step(double clean_m3, double c, double rho_p, double rate_m3_min) {
  ScheduleStep s;
  s.fluid = "slurry";
  s.rate_m3_min = rate_m3_min;
  s.clean_m3 = clean_m3;
  s.slurry_m3 = clean_m3 / (1.0 - c);
  s.proppant_kg = s.slurry_m3 * c * rho_p;
  s.concentration = c;
  s.duration_min = s.slurry_m3 / rate_m3_min;
  return s;
}

}  // namespace

ModelPoint model_point_of(const design::Design& d) {
  ModelPoint p;
  p.velocity_m_s = d.injection.velocity_m_s;
  p.viscosity_mPa_s = d.fluid.viscosity_Pa_s * 1e3;
  p.concentration = d.injection.concentration;
  p.pulsed = d.injection.schedule.mode == design::ScheduleMode::kPulsed;
  p.pulse_s = d.injection.schedule.pulse_s;
  p.gap_s = d.injection.schedule.gap_s;
  return p;
}

ModelPoint model_point_with(const design::Design& d, const nlohmann::json& x) {
  ModelPoint p = model_point_of(d);
  if (!x.is_object()) throw InputError("optimum: \"x\" must be an object of design variables");
  for (const auto& [name, value] : x.items()) {
    if (!value.is_number())
      throw InputError("optimum: /x/" + name + ": must be a number, got " + value.dump());
    const double v = value.get<double>();
    if (name == "velocity_m_s")
      p.velocity_m_s = v;
    else if (name == "viscosity_mPa_s")
      p.viscosity_mPa_s = v;
    else if (name == "concentration")
      p.concentration = v;
    else if (name == "gap_s")
      p.gap_s = v;
    else
      throw InputError("optimum: /x/" + name +
                       ": not a design variable (velocity_m_s, viscosity_mPa_s, concentration, "
                       "gap_s)");
  }
  return p;
}

double penetration_degree(const design::Softening& law, double minutes) {
  const double p_max = law.a * std::log(law.saturation_min) + law.b;
  if (minutes <= 0.0) return 0.0;
  return std::clamp(law.a * std::log(minutes) + law.b, 0.0, p_max);
}

StageDesign build_stage_design(const design::Design& d, const ModelPoint& p) {
  const Similarity sim = Similarity::from_design(d);  // throws without a stage block
  const design::Stage& st = *d.stage;
  const double rho_p = d.proppant.density_kg_m3;
  const double c = p.concentration;

  StageDesign out;
  out.well = st.well;
  out.formation = st.formation;
  out.stage_number = st.stage_number;
  out.model = p;

  const double q_m3_s = sim.pump_rate_m3_s(p.velocity_m_s);
  const double q = m3_s_to_m3_min(q_m3_s);
  out.pump_rate_m3_min = q;
  out.pump_rate_bbl_min = bbl_per_min(q);
  out.pump_rate_limit_min_m3_min = m3_s_to_m3_min(st.pump_rate_limits_m3_s[0]);
  out.pump_rate_limit_max_m3_min = m3_s_to_m3_min(st.pump_rate_limits_m3_s[1]);
  // The model was evaluated at this velocity; clipping the rate would report a design nobody
  // simulated, so an out-of-range rate is flagged, never moved.
  const double tol = 1e-9 * out.pump_rate_limit_max_m3_min;
  if (q < out.pump_rate_limit_min_m3_min - tol) {
    out.pump_rate_status = "below_minimum";
    out.diagnostics.push_back("Pump rate " + fixed(q, 2) + " m3/min is below the stage's minimum " +
                              fixed(out.pump_rate_limit_min_m3_min, 2) +
                              " m3/min (not clipped: the model ran at this rate)");
  } else if (q > out.pump_rate_limit_max_m3_min + tol) {
    out.pump_rate_status = "above_maximum";
    out.diagnostics.push_back("Pump rate " + fixed(q, 2) + " m3/min is above the stage's maximum " +
                              fixed(out.pump_rate_limit_max_m3_min, 2) +
                              " m3/min (not clipped: the model ran at this rate)");
  } else {
    out.pump_rate_status = "within_limits";
  }

  out.viscosity_mPa_s = p.viscosity_mPa_s;
  out.concentration_volume_fraction = c;
  out.concentration_kg_m3_slurry = kg_per_m3_slurry(c, rho_p);
  out.concentration_kg_m3_clean = kg_per_m3_clean(c, rho_p);
  out.concentration_ppa = ppa(c, rho_p);
  out.bulk_density_kg_m3 = st.proppant_bulk_density_kg_m3;
  out.sand_ratio = sand_ratio(c, rho_p, st.proppant_bulk_density_kg_m3);
  out.time_scale_factor = sim.time_scale_factor();
  out.time_scaling = sim.time_scaling();
  if (p.pulsed) {
    out.pulse_on_s = sim.field_time_s(p.pulse_s);
    out.pulse_gap_s = sim.field_time_s(p.gap_s);
  }

  // Wellbore: plug flow down the casing; its volume is also the flush.
  out.casing_id_m = standard_casing_id_m(st.casing_od_m);
  if (out.casing_id_m) {
    out.wellbore_volume_m3 = wellbore_volume_m3(st.measured_depth_m, *out.casing_id_m);
    out.transit_min = wellbore_transit_s(st.measured_depth_m, *out.casing_id_m, q_m3_s) / 60.0;
  } else {
    out.diagnostics.push_back("Casing OD " + fixed(st.casing_od_m * 1e3, 1) +
                              " mm is not in the casing table: wellbore volume, flush and transit "
                              "time unknown (flush left out of the schedule)");
  }
  const auto& law = d.proppant.coating.softening;
  // The clock the model ran at this point: a "wellbore_transit" age follows its pump rate.
  design::Design at_point = d;
  at_point.injection.velocity_m_s = p.velocity_m_s;
  const SofteningClock clock =
      d.proppant.coating.enabled ? softening_clock(at_point) : SofteningClock{};
  out.model_softening_min_per_s = clock.time_scale_min_per_s;
  out.field_min_per_model_s = out.time_scale_factor / 60.0;
  out.model_age_at_inlet_min = clock.age_at_inlet_min;
  out.model_clock = clock.describe();
  if (d.proppant.coating.enabled && out.transit_min) {
    ArrivalSoftening a;
    a.transit_min = *out.transit_min;
    a.saturation_min = law.saturation_min;
    a.penetration_max = penetration_degree(law, law.saturation_min);
    a.penetration = penetration_degree(law, a.transit_min);
    a.fraction = a.penetration_max > 0.0 ? a.penetration / a.penetration_max : 0.0;
    out.softening = a;
    if (std::abs(clock.age_at_inlet_min - a.transit_min) > 0.5) {
      out.diagnostics.push_back(
          "The model lets proppant enter the slot at a softening age of " +
          fixed(clock.age_at_inlet_min, 1) + " min, but in the field it reaches the perforations " +
          fixed(a.transit_min, 1) + " min after wetting (P/P_max = " + fixed(a.fraction, 2) + ")");
    }
  }

  // Schedule: pad, then the pulsed (or continuous) slurry part, then the flush.
  if (q <= 0.0) {
    out.diagnostics.push_back("Zero pump rate: no schedule");
    return out;
  }
  const double stage_fluid = st.stage_fluid_m3;
  out.pad_m3 = kPadFraction * stage_fluid;
  out.flush_m3 = out.wellbore_volume_m3 ? kFlushWellboreVolumes * *out.wellbore_volume_m3 : 0.0;
  const double slurry_clean = stage_fluid - out.pad_m3 - out.flush_m3;
  out.reference_proppant_kg = st.stage_proppant_kg;
  if (slurry_clean <= kVolumeEps_m3) {
    out.diagnostics.push_back("The stage's planned clean fluid (" + fixed(stage_fluid, 1) +
                              " m3) does not cover pad and flush: no schedule");
    return out;
  }

  std::vector<ScheduleStep> steps;
  steps.push_back(clean_step("pad", out.pad_m3, q));
  if (p.pulsed && c > 0.0) {
    double left = slurry_clean;
    bool on = true;
    while (left > kVolumeEps_m3 && static_cast<int>(steps.size()) < kMaxSteps) {
      const double t_min = (on ? *out.pulse_on_s : *out.pulse_gap_s) / 60.0;
      const double full_clean = on ? q * t_min * (1.0 - c) : q * t_min;
      const double take = std::min(full_clean, left);
      ScheduleStep s = on ? slurry_step(take, c, rho_p, q) : clean_step("clean", take, q);
      s.pulse_on = on;
      if (on) ++out.pulse_cycles;
      steps.push_back(s);
      left -= take;
      on = !on;
    }
    if (left > kVolumeEps_m3)
      out.diagnostics.push_back("Schedule cut at " + std::to_string(kMaxSteps) + " steps");
  } else {
    steps.push_back(slurry_step(slurry_clean, c, rho_p, q));
  }
  if (out.flush_m3 > 0.0) steps.push_back(clean_step("flush", out.flush_m3, q));

  double t = 0.0;
  for (std::size_t i = 0; i < steps.size(); ++i) {
    steps[i].step = static_cast<int>(i) + 1;
    t += steps[i].duration_min;
    steps[i].cumulative_min = t;
    out.total_clean_m3 += steps[i].clean_m3;
    out.total_slurry_m3 += steps[i].slurry_m3;
    out.total_proppant_kg += steps[i].proppant_kg;
  }
  out.total_time_min = t;
  out.schedule = std::move(steps);

  // Continuous reference: the same slurry part's clean fluid all carrying proppant at c.
  out.continuous_proppant_kg = slurry_clean * kg_per_m3_clean(c, rho_p);
  if (out.continuous_proppant_kg > 0.0) {
    out.proppant_saved_fraction = 1.0 - out.total_proppant_kg / out.continuous_proppant_kg;
  } else {
    out.diagnostics.push_back("Zero concentration: no proppant, nothing saved");
  }
  if (out.reference_proppant_kg > 0.0)
    out.proppant_saved_vs_reference_fraction =
        1.0 - out.total_proppant_kg / out.reference_proppant_kg;

  out.as_scheduled = {out.total_proppant_kg, out.total_clean_m3, out.total_slurry_m3, q,
                      out.total_time_min};
  // Continuous: every step at the schedule's rate, the slurry part without gaps; its clean fluid
  // is the same, only the grains' volume is added.
  const double continuous_slurry = out.total_clean_m3 + out.continuous_proppant_kg / rho_p;
  out.continuous = {out.continuous_proppant_kg, out.total_clean_m3, continuous_slurry, q,
                    continuous_slurry / q};
  // The stage's own plan: its fluid and proppant; its pumping time only where it names a rate.
  out.reference.proppant_kg = st.stage_proppant_kg;
  out.reference.clean_m3 = stage_fluid;
  out.reference.slurry_m3 = stage_fluid + st.stage_proppant_kg / rho_p;
  if (st.reference_pump_rate_m3_s) {
    out.reference.rate_m3_min = *st.reference_pump_rate_m3_s * 60.0;
    out.reference.time_min = out.reference.slurry_m3 / *out.reference.rate_m3_min;
  }
  return out;
}

namespace {

nlohmann::json opt(const std::optional<double>& v) {
  return v ? nlohmann::json(*v) : nlohmann::json(nullptr);
}

nlohmann::json pumping_json(const StagePumping& p) {
  return {{"proppant_kg", p.proppant_kg},
          {"clean_m3", p.clean_m3},
          {"slurry_m3", p.slurry_m3},
          {"rate_m3_min", opt(p.rate_m3_min)},
          {"time_min", opt(p.time_min)}};
}

}  // namespace

nlohmann::json to_json(const StageDesign& s) {
  using nlohmann::json;
  json schedule = json::array();
  for (const auto& r : s.schedule) {
    schedule.push_back(
        {{"step", r.step},
         {"fluid", r.fluid},
         {"pulse", r.pulse_on ? json(*r.pulse_on ? "on" : "off") : json(nullptr)},
         {"rate_m3_min", r.rate_m3_min},
         {"rate_bbl_min", bbl_per_min(r.rate_m3_min)},
         {"duration_min", r.duration_min},
         {"clean_m3", r.clean_m3},
         {"clean_bbl", r.clean_m3 / kBarrel_m3},
         {"slurry_m3", r.slurry_m3},
         {"slurry_bbl", r.slurry_m3 / kBarrel_m3},
         {"proppant_kg", r.proppant_kg},
         {"proppant_lbm", r.proppant_kg / kPound_kg},
         {"concentration", r.concentration},
         {"concentration_kg_m3_clean", r.concentration > 0.0 ? r.proppant_kg / r.clean_m3 : 0.0},
         {"concentration_ppa",
          r.concentration > 0.0 ? ppa_from_kg_per_m3_clean(r.proppant_kg / r.clean_m3) : 0.0},
         {"cumulative_min", r.cumulative_min}});
  }
  json softening = nullptr;
  if (s.softening) {
    softening = {{"transit_min", s.softening->transit_min},
                 {"penetration_on_arrival", s.softening->penetration},
                 {"penetration_max", s.softening->penetration_max},
                 {"fraction_on_arrival", s.softening->fraction},
                 {"saturation_min", s.softening->saturation_min}};
  }
  return {{"schema", kStageDesignSchema},
          {"available", true},
          {"well", s.well},
          {"stage_number", s.stage_number},
          {"formation", s.formation},
          {"model",
           {{"velocity_m_s", s.model.velocity_m_s},
            {"viscosity_mPa_s", s.model.viscosity_mPa_s},
            {"concentration", s.model.concentration},
            {"schedule_mode", s.model.pulsed ? "pulsed" : "continuous"},
            {"pulse_s", s.model.pulsed ? json(s.model.pulse_s) : json(nullptr)},
            {"gap_s", s.model.pulsed ? json(s.model.gap_s) : json(nullptr)}}},
          {"pump_rate_m3_min", s.pump_rate_m3_min},
          {"pump_rate_bbl_min", s.pump_rate_bbl_min},
          {"pump_rate_limits_m3_min", {s.pump_rate_limit_min_m3_min, s.pump_rate_limit_max_m3_min}},
          {"pump_rate_status", s.pump_rate_status},
          {"viscosity_mPa_s", s.viscosity_mPa_s},
          {"concentration_volume_fraction", s.concentration_volume_fraction},
          {"concentration_kg_m3_slurry", s.concentration_kg_m3_slurry},
          {"concentration_kg_m3_clean", s.concentration_kg_m3_clean},
          {"concentration_ppa", s.concentration_ppa},
          {"sand_ratio", s.sand_ratio},
          {"proppant_bulk_density_kg_m3", s.bulk_density_kg_m3},
          {"pulse_on_s", opt(s.pulse_on_s)},
          {"pulse_gap_s", opt(s.pulse_gap_s)},
          {"time_scale_factor", s.time_scale_factor},
          {"time_scaling", design::to_string(s.time_scaling)},
          {"schedule", schedule},
          {"schedule_rules",
           {{"pad_fraction_of_stage_fluid", kPadFraction},
            {"flush_wellbore_volumes", kFlushWellboreVolumes},
            {"pad_m3", s.pad_m3},
            {"flush_m3", s.flush_m3},
            {"pulse_cycles", s.pulse_cycles}}},
          {"totals",
           {{"clean_m3", s.total_clean_m3},
            {"slurry_m3", s.total_slurry_m3},
            {"proppant_kg", s.total_proppant_kg},
            {"time_min", s.total_time_min}}},
          {"continuous_proppant_kg", s.continuous_proppant_kg},
          {"proppant_saved_fraction", s.proppant_saved_fraction},
          {"reference_proppant_kg", s.reference_proppant_kg},
          {"proppant_saved_vs_reference_fraction", opt(s.proppant_saved_vs_reference_fraction)},
          {"comparison",
           {{"as_scheduled", pumping_json(s.as_scheduled)},
            {"continuous", pumping_json(s.continuous)},
            {"reference", pumping_json(s.reference)}}},
          {"wellbore",
           {{"casing_id_m", opt(s.casing_id_m)},
            {"volume_m3", opt(s.wellbore_volume_m3)},
            {"transit_min", opt(s.transit_min)}}},
          {"softening", softening},
          {"softening_clock",
           {{"model_softening_min_per_model_s", s.model_softening_min_per_s},
            {"field_min_per_model_s", s.field_min_per_model_s},
            {"model_age_at_inlet_min", s.model_age_at_inlet_min},
            {"model_clock", s.model_clock}}},
          {"diagnostics", s.diagnostics}};
}

nlohmann::json unavailable_stage_design_json(const std::string& reason) {
  return {{"schema", kStageDesignSchema}, {"available", false}, {"reason", reason}};
}

}  // namespace fracopt::field
