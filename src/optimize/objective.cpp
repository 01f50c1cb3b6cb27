#include "fracopt/optimize/objective.hpp"

namespace fracopt::optimize {

std::string_view to_string(Metric metric) {
  switch (metric) {
    case Metric::kPlacedFraction:
      return "placed_fraction";
    case Metric::kPoreScore:
      return "pore_score";
    case Metric::kPoreVolumeRatio:
      break;
  }
  return "pore_volume_ratio";
}

Objective objective_of(const design::Design& design) {
  const design::Objective chosen =
      design.optimization ? design.optimization->objective : design::Optimization{}.objective;
  for (const auto& entry : kObjectives) {
    if (entry.objective == chosen) return {entry.maximised};
  }
  return {};
}

}  // namespace fracopt::optimize
