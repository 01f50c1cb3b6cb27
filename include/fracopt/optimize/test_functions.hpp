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

/// @brief A two-tier (multi-fidelity) function on the first `dimension` design variables:
///   high(u) = 1 - sum_i [z_i^2 + A (1 - cos(2 pi nu z_i))],  z = u - c  (the multimodal one)
///   low(u)  = high(u) / rho + b0 + b1 (u_0 - 0.5)              (rho = 1.25, b0 = 0.1, b1 = 0.15)
/// each plus its own seeded normal noise (sigma_high, sigma_low): in co-kriging's terms
/// high = rho low + delta with delta(u) = -rho (b0 + b1 (u_0 - 0.5)), linear. The low tier's
/// maximum sits off the high tier's (the shift tilts axis 0), so the low tier alone misleads.
/// Maximum of the high tier 1 at u = c = (0.62, 0.35, 0.71, 0.44)[:dimension].
struct TwoTierFunction {
  std::vector<Variable> variables;
  std::vector<double> optimum_x;  ///< model units
  double optimum_value = 1.0;
  double rho = 1.25, shift = 0.1, tilt = 0.15;
  double sigma_high = 0.0, sigma_low = 0.0;
  std::string low_label = "low";  ///< the fidelity label of the low tier; any other is high
  double cost_low = 0.1, cost_high = 1.0;  ///< relative costs (the benchmark's)

  /// @brief Noise-free high tier at model-unit x.
  double true_high(const std::vector<double>& x) const;
  /// @brief Noise-free low tier at x.
  double true_low(const std::vector<double>& x) const;
  /// @brief The tier named by `fidelity` at x, with its noise for `seed`.
  double value(const std::vector<double>& x, const std::string& fidelity, std::uint64_t seed) const;
};

/// @brief The two-tier function on `dimension` (1..4) variables.
TwoTierFunction make_two_tier_function(int dimension, double sigma_high = 0.005,
                                       double sigma_low = 0.01);

/// @brief An Evaluator returning the tier its request's fidelity names (placed_fraction 1).
Evaluator make_evaluator(const TwoTierFunction& f);

}  // namespace fracopt::optimize::testing
