#pragma once
// The surrogate searches' inner problem: where an acquisition function peaks over the unit box.

#include <cstdint>
#include <functional>
#include <vector>

#include "fracopt/optimize/options.hpp"

namespace fracopt::optimize::detail {

/// A proposal this close (normalised) to a point already evaluated would be a cache hit.
inline constexpr double kDuplicateDistance = 1e-3;

struct AcquisitionPeak {
  std::vector<double> u;  // normalised
  double value = 0.0;
};

/// Maximise `acquisition` over [0, 1]^d: NLopt's DIRECT-L for options.acquisition_evaluations,
/// then a BOBYQA polish. When the peak sits within kDuplicateDistance of an evaluated point
/// (`distance_to_evaluated`) the acquisition is ~0 everywhere near it; the best of a Latin
/// hypercube of 256 points (seeded by options.seed and `iteration`) away from the evaluated
/// points is taken instead.
AcquisitionPeak maximise_acquisition(
    int d, const std::function<double(const std::vector<double>&)>& acquisition,
    const std::function<double(const std::vector<double>&)>& distance_to_evaluated,
    const OptimizerOptions& options, int iteration);

/// The size of the initial Latin hypercube: options.initial_points, or 2d + 2 (at least 8, at
/// most half the budget's points) when that is 0.
int initial_design_size(const OptimizerOptions& options, int d);

}  // namespace fracopt::optimize::detail
