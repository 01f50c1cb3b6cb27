#pragma once
/// @file
/// @brief The softening clock of a scene: how many softening minutes one model second stands for
/// and the softening age a grain brings into the slot (DESIGN.md §2 "Adhesion of the coating",
/// docs/field-mapping.md "The softening clock").
///
/// P(t) = a ln t + b reads t in softening minutes, t = age_s · time_scale + age_at_inlet_min. The
/// design gives each as a number or names a rule:
/// - time_scale "similarity": at matched velocity one model second is L_half / L_slot field
///   seconds (Similarity::time_scale_factor, the stage's length or height ratio), so
///   time_scale = factor / 60 (150 m / 0.3 m: 500 s = 8.33 min per model second);
/// - time_scale "auto" (the default): "similarity" when the design has a /stage, else the paper's
///   calibration of 2 min per model second (its 10-minute laboratory softening over its 5 s run);
/// - age_at_inlet_min "wellbore_transit": the plug-flow transit down the stage's casing at the
///   pump rate the model's inlet velocity maps to (wellbore_transit_s).

#include <string>

#include "fracopt/design/design.hpp"

namespace fracopt::field {

/// The paper's calibration (design-schema.md note 1): softening minutes per model second.
inline constexpr double kPaperCalibrationMinPerS = 2.0;

/// @brief The clock a scene runs, and where each number came from.
struct SofteningClock {
  double time_scale_min_per_s = kPaperCalibrationMinPerS;  ///< softening min per model s
  double age_at_inlet_min = 0.0;                           ///< softening min before the slot
  /// "given", "similarity" or "auto: no /stage, the paper's calibration".
  std::string time_scale_source;
  std::string age_source;  ///< "given" or "wellbore_transit"
  /// @brief One line for the summary's diagnostics and the report, e.g. "softening clock 8.33
  /// min per model s (similarity: field/model time 500, by length); age at the slot inlet 0 min
  /// (given)".
  std::string describe() const;
};

/// @brief The design's clock at its current inlet velocity.
/// @throws fracopt::InputError naming the key when a rule cannot be applied: "similarity" or
/// "wellbore_transit" without a /stage, a casing not in the casing table, or a zero pump rate.
SofteningClock softening_clock(const design::Design& design);

}  // namespace fracopt::field
