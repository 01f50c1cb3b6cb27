#include "fracopt/optimize/test_functions.hpp"

#include <cmath>
#include <cstring>
#include <numbers>

namespace fracopt::optimize::testing {
namespace {

constexpr double kA[4] = {0.8, 0.5, 0.6, 0.4};
constexpr double kB = 0.3;
constexpr double kC[4] = {0.62, 0.35, 0.71, 0.44};
constexpr double kRastriginA = 0.05, kRastriginNu = 3.0;

std::uint64_t splitmix64(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

double normal_deviate(std::uint64_t seed, const std::vector<double>& x) {
  std::uint64_t h = splitmix64(seed);
  for (double v : x) {
    std::uint64_t bits = 0;
    std::memcpy(&bits, &v, sizeof bits);
    h = splitmix64(h ^ bits);
  }
  // Box-Muller from two 53-bit uniforms: the same deviate on every platform.
  const double u1 = (static_cast<double>(h >> 11) + 0.5) * 0x1.0p-53;
  const double u2 = static_cast<double>(splitmix64(h) >> 11) * 0x1.0p-53;
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
}

}  // namespace

double TestFunction::true_value(const std::vector<double>& x) const {
  double z[4];
  for (int i = 0; i < 4; ++i)
    z[i] = (x[i] - variables[i].lo) / (variables[i].hi - variables[i].lo) - kC[i];
  double g = 0;
  if (kind == TestFunctionKind::kMultimodal) {
    for (double zi : z)
      g += zi * zi + kRastriginA * (1.0 - std::cos(2.0 * std::numbers::pi * kRastriginNu * zi));
  } else {
    for (int i = 0; i < 4; ++i) g += kA[i] * z[i] * z[i];
    g += kB * z[0] * z[1];
  }
  return 1.0 - g;
}

double TestFunction::value(const std::vector<double>& x, std::uint64_t seed) const {
  const double f = true_value(x);
  if (noise_sigma <= 0) return f;
  return f + noise_sigma * normal_deviate(seed, x);
}

double TestFunction::placed_fraction(const std::vector<double>& x) const {
  return 1.0 - (x[0] - variables[0].lo) / (variables[0].hi - variables[0].lo);
}

double TestFunction::constrained_optimum_value(double min_placed) const {
  const double u0_max = 1.0 - min_placed;
  if (u0_max >= kC[0]) return optimum_value;
  const double z0 = u0_max - kC[0];
  if (kind == TestFunctionKind::kMultimodal) {
    // Separable: the other axes stay at c; axis 0 at its bound (the nearest maximum of the
    // 1-D term lies at the bound when the bound is within the central basin).
    return 1.0 -
           (z0 * z0 + kRastriginA * (1.0 - std::cos(2.0 * std::numbers::pi * kRastriginNu * z0)));
  }
  // Best z_1 for fixed z_0 is -b z_0 / (2 a_1): f = 1 - z_0^2 (a_0 - b^2 / (4 a_1)).
  return 1.0 - z0 * z0 * (kA[0] - kB * kB / (4.0 * kA[1]));
}

TestFunction make_test_function(TestFunctionKind kind, double noise_sigma) {
  TestFunction f;
  f.kind = kind;
  f.name = kind == TestFunctionKind::kSmooth       ? "smooth"
           : kind == TestFunctionKind::kMultimodal ? "multimodal"
                                                   : "noisy";
  f.variables = {{"velocity_m_s", 0.20, 0.35},
                 {"viscosity_mPa_s", 10.0, 60.0},
                 {"concentration", 0.04, 0.08},
                 {"gap_s", 0.1, 1.0}};
  for (int i = 0; i < 4; ++i)
    f.optimum_x.push_back(f.variables[i].lo + kC[i] * (f.variables[i].hi - f.variables[i].lo));
  f.noise_sigma = kind == TestFunctionKind::kNoisy ? noise_sigma : 0.0;
  return f;
}

Evaluator make_evaluator(const TestFunction& f) {
  return [f](const EvaluationRequest& r) {
    EvaluationResult res;
    res.pore_volume_ratio = f.value(r.x, r.seed);
    res.placed_fraction = f.placed_fraction(r.x);
    res.pore_score = res.pore_volume_ratio;  // one surface for either objective
    return res;
  };
}

double TwoTierFunction::true_high(const std::vector<double>& x) const {
  double g = 0;
  for (std::size_t i = 0; i < variables.size(); ++i) {
    const double z = (x[i] - variables[i].lo) / (variables[i].hi - variables[i].lo) - kC[i];
    g += z * z + kRastriginA * (1.0 - std::cos(2.0 * std::numbers::pi * kRastriginNu * z));
  }
  return 1.0 - g;
}

double TwoTierFunction::true_low(const std::vector<double>& x) const {
  const double u0 = (x[0] - variables[0].lo) / (variables[0].hi - variables[0].lo);
  return true_high(x) / rho + shift + tilt * (u0 - 0.5);
}

double TwoTierFunction::value(const std::vector<double>& x, const std::string& fidelity,
                              std::uint64_t seed) const {
  const bool low = fidelity == low_label;
  const double sigma = low ? sigma_low : sigma_high;
  const double f = low ? true_low(x) : true_high(x);
  // The tiers' deviates are independent: the low tier's seed stream is offset.
  return sigma > 0 ? f + sigma * normal_deviate(low ? ~seed : seed, x) : f;
}

TwoTierFunction make_two_tier_function(int dimension, double sigma_high, double sigma_low) {
  const auto base = make_test_function(TestFunctionKind::kMultimodal);
  TwoTierFunction f;
  for (int i = 0; i < dimension && i < 4; ++i) {
    f.variables.push_back(base.variables[i]);
    f.optimum_x.push_back(base.optimum_x[i]);
  }
  f.sigma_high = sigma_high;
  f.sigma_low = sigma_low;
  return f;
}

Evaluator make_evaluator(const TwoTierFunction& f) {
  return [f](const EvaluationRequest& r) {
    EvaluationResult res;
    res.pore_volume_ratio = f.value(r.x, r.fidelity, r.seed);
    res.placed_fraction = 1.0;
    return res;
  };
}

}  // namespace fracopt::optimize::testing
