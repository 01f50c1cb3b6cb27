#pragma once
/// @file
/// @brief Analytic 4-variable objectives with known maxima, on the design variables' usual
/// bounds, for verifying and benchmarking the driver before it meets the simulator.
///
/// With u the variables mapped to [0, 1] and z = u - c (c the known optimum):
///   smooth:     f = 1 - sum_i a_i z_i^2 - b z_0 z_1,   a = (0.8, 0.5, 0.6, 0.4), b = 0.3
///   multimodal: f = 1 - sum_i [z_i^2 + A (1 - cos(2 pi nu z_i))],  A = 0.05, nu = 3
///               (Rastrigin-like: ~3 local maxima per axis, 81 in the box, the others <= 0.91)
///   noisy:      smooth + sigma * N(0, 1), the normal deviate seeded by (seed, x): deterministic
/// Each has max f = 1 at u = c = (0.62, 0.35, 0.71, 0.44). placed_fraction = 1 - u_0 gives a
/// constraint that binds for min_placed_fraction > 0.38.

#include <cstdint>
#include <string>
#include <vector>

#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/variable.hpp"

namespace fracopt::optimize::testing {

enum class TestFunctionKind { kSmooth, kMultimodal, kNoisy };

struct TestFunction {
  TestFunctionKind kind = TestFunctionKind::kSmooth;
  std::string name;
  std::vector<Variable> variables;
  std::vector<double> optimum_x;  ///< model units
  double optimum_value = 1.0;
  double noise_sigma = 0.0;

  /// @brief Value at model-unit x for `seed` (the seed matters only for the noisy one).
  double value(const std::vector<double>& x, std::uint64_t seed) const;
  /// @brief Noise-free value at x.
  double true_value(const std::vector<double>& x) const;
  /// @brief 1 - u_0: the analytic stand-in for the placed fraction.
  double placed_fraction(const std::vector<double>& x) const;
  /// @brief Maximum of the noise-free value subject to placed_fraction >= min_placed.
  double constrained_optimum_value(double min_placed) const;
};

/// @brief The function of the given kind (noise_sigma = 0.02 for the noisy one).
TestFunction make_test_function(TestFunctionKind kind, double noise_sigma = 0.02);

/// @brief An Evaluator returning value() as the pore volume ratio and placed_fraction().
Evaluator make_evaluator(const TestFunction& f);

}  // namespace fracopt::optimize::testing
