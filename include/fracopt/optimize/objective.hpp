#pragma once
/// @file
/// @brief What a search maximises: the named metrics of one evaluation, and the design's
/// `optimization.objective` choosing one of them. The optimizer's score and a sweep's are both
/// read through here, so a second objective is one more entry in kObjectives (and its name in
/// design::Objective), not an edit of every place that scores an evaluation.

#include <array>
#include <string_view>

#include "fracopt/design/design.hpp"

namespace fracopt::optimize {

/// @brief A measured quantity of one evaluation, dimensionless.
enum class Metric {
  kPoreVolumeRatio,  ///< C of the sandbank, eq (15)
  kPlacedFraction,   ///< settled / injected particle volume
  /// pore score S = V_h / (V_t + V_ref) averaged over the final window: continuous in the bank,
  /// 0 without one (docs/metrics.md, "Pore score")
  kPoreScore,
};

/// @brief The metric's name in summaries and results files ("pore_volume_ratio", ...).
std::string_view to_string(Metric metric);

/// @brief The metric's value in an EvaluationResult or an io::EvaluationRecord: both carry every
/// metric as a member of the metric's name.
template <class Measured>
double metric_value(Metric metric, const Measured& measured) {
  switch (metric) {
    case Metric::kPlacedFraction:
      return measured.placed_fraction;
    case Metric::kPoreScore:
      return measured.pore_score;
    case Metric::kPoreVolumeRatio:
      break;
  }
  return measured.pore_volume_ratio;
}

/// @brief One objective a design may name, and the metric it maximises.
struct ObjectiveEntry {
  design::Objective objective;
  Metric maximised;
};

/// Every objective of `optimization.objective`.
inline constexpr std::array<ObjectiveEntry, 2> kObjectives{{
    {design::Objective::kMaxPoreVolumeRatio, Metric::kPoreVolumeRatio},
    {design::Objective::kMaxPoreScore, Metric::kPoreScore},
}};

/// @brief The score of an evaluation: greater is better.
struct Objective {
  Metric metric = Metric::kPoreVolumeRatio;

  /// @brief The score of a successful evaluation (a result or a record).
  template <class Measured>
  double value(const Measured& measured) const {
    return metric_value(metric, measured);
  }
};

/// @brief The objective `optimization.objective` names; the schema's default where the design
/// has no optimization block (a sweep).
Objective objective_of(const design::Design& design);

}  // namespace fracopt::optimize
