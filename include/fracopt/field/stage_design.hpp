#pragma once
/// @file
/// @brief The optimum mapped to one field stage (DESIGN.md §5, §6 `/stage_design`): pump rate,
/// concentrations in every field measure, pulse times in field seconds, the pump schedule, the
/// proppant saved against continuous injection, and the coating's softening on arrival at the
/// perforations. Decisions (pad and flush shares, the concentration basis of each figure, the
/// proppant-saved definitions, the transit assumptions): docs/report.md.

#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"

namespace fracopt::field {

/// Share of the stage's planned clean fluid pumped as pad (clean fluid ahead of the first pulse).
inline constexpr double kPadFraction = 0.10;
/// The flush is this many wellbore volumes (casing to the perforations) of clean fluid.
inline constexpr double kFlushWellboreVolumes = 1.0;

/// @brief A design point in model units: what an optimum (or a simulated design) is.
struct ModelPoint {
  double velocity_m_s = 0.0;     ///< slot inlet (slurry) velocity [m/s]
  double viscosity_mPa_s = 0.0;  ///< [mPa·s]
  double concentration = 0.0;    ///< particle volume / slurry volume [1]
  bool pulsed = false;           ///< pulsed schedule (else continuous)
  double pulse_s = 0.0;          ///< model sand-laden pulse length [s] (pulsed only)
  double gap_s = 0.0;            ///< model clean-fluid gap [s] (pulsed only)
};

/// @brief The design's own injection values as a ModelPoint.
ModelPoint model_point_of(const design::Design& design);

/// @brief The design's values with those named in `x` replaced (`velocity_m_s`,
/// `viscosity_mPa_s`, `concentration`, `gap_s`, file units: the `/optimum` "x" object).
/// @throws fracopt::InputError on an unknown name or a non-number.
ModelPoint model_point_with(const design::Design& design, const nlohmann::json& x);

/// @brief One row of the pump schedule. Volumes m³, rate m³/min, masses kg, times min.
struct ScheduleStep {
  int step = 0;                  ///< 1-based
  std::string fluid;             ///< "pad" | "slurry" (sand-laden) | "clean" (pulse gap) | "flush"
  std::optional<bool> pulse_on;  ///< true in a pulse, false in a gap; none for pad/flush/continuous
  double rate_m3_min = 0.0;
  double duration_min = 0.0;
  double clean_m3 = 0.0;        ///< clean fluid in the step
  double slurry_m3 = 0.0;       ///< slurry (clean fluid + proppant grain volume)
  double proppant_kg = 0.0;     ///< proppant mass
  double concentration = 0.0;   ///< particle volume fraction of the slurry in the step [1]
  double cumulative_min = 0.0;  ///< pumping time at the end of the step
};

/// @brief Softening of the coating when the slurry reaches the perforations.
struct ArrivalSoftening {
  double transit_min = 0.0;      ///< wetted time at the perforations (= wellbore transit) [min]
  double penetration = 0.0;      ///< P on arrival, clamped to [0, P_max]
  double penetration_max = 0.0;  ///< P_max = P(saturation_min)
  double fraction = 0.0;         ///< P / P_max
  double saturation_min = 0.0;   ///< softening minutes at which P reaches P_max
};

/// @brief One way of pumping the whole stage (pad, sand, flush), for the comparison of the
/// schedule against the stage's own plan. Volumes m³, mass kg, rate m³/min, time min.
struct StagePumping {
  double proppant_kg = 0.0;
  double clean_m3 = 0.0;
  double slurry_m3 = 0.0;             ///< clean fluid plus the proppant's grain volume
  std::optional<double> rate_m3_min;  ///< none: the stage gives no rate for this plan
  std::optional<double> time_min;     ///< slurry / rate; none without a rate
};

/// @brief The stage design, field units unless the name says otherwise.
struct StageDesign {
  std::string well, formation;
  int stage_number = 0;
  ModelPoint model;  ///< the point mapped

  double pump_rate_m3_min = 0.0, pump_rate_bbl_min = 0.0;
  double pump_rate_limit_min_m3_min = 0.0, pump_rate_limit_max_m3_min = 0.0;
  std::string pump_rate_status;  ///< "within_limits" | "below_minimum" | "above_maximum"
  double viscosity_mPa_s = 0.0;
  double concentration_volume_fraction = 0.0;
  double concentration_kg_m3_slurry = 0.0;
  double concentration_kg_m3_clean = 0.0;
  double concentration_ppa = 0.0;  ///< lbm per US gallon of clean fluid
  double sand_ratio = 0.0;         ///< bulk proppant volume / clean fluid volume
  double bulk_density_kg_m3 = 0.0;
  std::optional<double> pulse_on_s, pulse_gap_s;  ///< field seconds; none when continuous
  double time_scale_factor = 0.0;
  design::TimeScaling time_scaling = design::TimeScaling::kLength;

  std::vector<ScheduleStep> schedule;
  int pulse_cycles = 0;  ///< sand-laden pulses in the schedule (the last may be partial)
  double pad_m3 = 0.0, flush_m3 = 0.0;
  double total_clean_m3 = 0.0, total_slurry_m3 = 0.0, total_proppant_kg = 0.0;
  double total_time_min = 0.0;

  double continuous_proppant_kg = 0.0;   ///< the same slurry part injected without gaps
  double proppant_saved_fraction = 0.0;  ///< 1 − total / continuous_proppant_kg
  double reference_proppant_kg = 0.0;    ///< the stage's stage_proppant_t (0: not given)
  std::optional<double> proppant_saved_vs_reference_fraction;
  /// The three plans the report sets side by side (docs/report.md, "Against the stage's plan"):
  /// this schedule; the same stage pumped continuously at the same rate and concentration (the
  /// gaps carrying sand too); the stage's own plan (`stage_fluid_m3`, `stage_proppant_t`,
  /// `reference_pump_rate_m3_min`).
  StagePumping as_scheduled, continuous, reference;

  std::optional<double> casing_id_m;  ///< none: casing size not in the table
  std::optional<double> wellbore_volume_m3;
  std::optional<double> transit_min;
  std::optional<ArrivalSoftening> softening;  ///< none: uncoated, or transit unknown
  double model_softening_min_per_s = 0.0;     ///< the clock the model ran (softening_clock)
  double field_min_per_model_s = 0.0;         ///< time_scale_factor / 60
  double model_age_at_inlet_min = 0.0;        ///< at this point's pump rate
  std::string model_clock;                    ///< SofteningClock::describe()

  std::vector<std::string> diagnostics;  ///< what was out of range or unknown
};

/// @brief Map a model point onto the design's stage.
/// @throws fracopt::InputError when the design has no stage block, or the stage cannot hold the
/// schedule (pad and flush use up the planned fluid).
StageDesign build_stage_design(const design::Design& design, const ModelPoint& point);

/// @brief Penetration degree P(t) = a ln(t) + b of the design's softening law at `minutes`,
/// clamped to [0, P_max] with P_max = P(saturation_min); 0 for t ≤ 0.
double penetration_degree(const design::Softening& law, double minutes);

/// @brief The `/stage_design` JSON: the DESIGN.md §6 keys plus the documented extras
/// (docs/report.md). Optional values are null.
nlohmann::json to_json(const StageDesign& stage);

/// @brief What `/stage_design` holds for a design without a stage block:
/// {"schema", "available": false, "reason"}.
nlohmann::json unavailable_stage_design_json(const std::string& reason);

/// @brief The schema string of `/stage_design`.
inline constexpr const char* kStageDesignSchema = "fracopt.stage_design/1";

}  // namespace fracopt::field
