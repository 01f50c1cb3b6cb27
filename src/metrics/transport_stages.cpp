#include "fracopt/metrics/transport_stages.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <Eigen/Dense>

namespace fracopt::metrics {
namespace {

constexpr std::array<std::string_view, 4> kNames = {"softening", "height_growth",
                                                    "length_placement", "equilibrium"};

struct HingeFit {
  double sse = std::numeric_limits<double>::infinity();
  double tau1 = 0.0, tau2 = 0.0;
  Eigen::Vector4d coef = Eigen::Vector4d::Zero();  // H ≈ a + b t + c (t−τ1)+ + d (t−τ2)+
};

// Least squares with the knots fixed is linear; the rank-revealing solve copes with a knot on
// the first or last sample, where a hinge column is collinear or zero.
HingeFit fit_hinges(const Eigen::VectorXd& t, const Eigen::VectorXd& h, double tau1, double tau2) {
  const Eigen::Index n = t.size();
  Eigen::MatrixXd a(n, 4);
  a.col(0).setOnes();
  a.col(1) = t;
  a.col(2) = (t.array() - tau1).max(0.0).matrix();
  a.col(3) = (t.array() - tau2).max(0.0).matrix();
  HingeFit f;
  f.tau1 = tau1;
  f.tau2 = tau2;
  f.coef = a.completeOrthogonalDecomposition().solve(h);
  f.sse = (a * f.coef - h).squaredNorm();
  return f;
}

double fitted(const HingeFit& f, double t) {
  return f.coef[0] + f.coef[1] * t + f.coef[2] * std::max(t - f.tau1, 0.0) +
         f.coef[3] * std::max(t - f.tau2, 0.0);
}

}  // namespace

std::string_view to_string(TransportStage stage) {
  return kNames[static_cast<std::size_t>(stage)];
}

std::optional<TransportStage> transport_stage_from_string(std::string_view name) {
  for (std::size_t k = 0; k < kNames.size(); ++k)
    if (kNames[k] == name) return static_cast<TransportStage>(k);
  return std::nullopt;
}

StageDetection detect_transport_stages(std::span<const double> time_s,
                                       std::span<const double> bank_height_m,
                                       std::span<const double> bank_length_m,
                                       const StageOptions& o) {
  const std::size_t n = time_s.size();
  if (bank_height_m.size() != n || bank_length_m.size() != n)
    throw std::invalid_argument("detect_transport_stages: series differ in length");
  for (std::size_t k = 1; k < n; ++k)
    if (!(time_s[k] > time_s[k - 1]))
      throw std::invalid_argument("detect_transport_stages: times must increase");
  StageDetection out;
  if (n == 0) {
    out.diagnostics.push_back("no observations: no transport stage");
    return out;
  }
  out.stages.push_back({TransportStage::kSoftening, time_s[0]});
  if (n < 4) {
    out.diagnostics.push_back("fewer than 4 observations: only the softening stage is reported");
    return out;
  }

  const Eigen::Map<const Eigen::VectorXd> t(time_s.data(), static_cast<Eigen::Index>(n));
  const Eigen::Map<const Eigen::VectorXd> h(bank_height_m.data(), static_cast<Eigen::Index>(n));
  const std::size_t stride =
      std::max<std::size_t>(1, (n + o.max_knots - 1) / std::max<std::size_t>(o.max_knots, 2));
  std::vector<double> knots;
  for (std::size_t k = 0; k < n; k += stride) knots.push_back(time_s[k]);
  if (knots.back() != time_s[n - 1]) knots.push_back(time_s[n - 1]);
  // τ1 stays off the first sample (a zero-length first piece would make the fit ambiguous: a
  // rise from the start is the first piece climbing); τ2 may sit on the last (no third piece).
  HingeFit best;
  for (std::size_t i = 1; i + 1 < knots.size(); ++i)
    for (std::size_t j = i + 1; j < knots.size(); ++j) {
      HingeFit f = fit_hinges(t, h, knots[i], knots[j]);
      // A later pair must be better beyond round-off, so exact ties keep the earliest knots.
      if (!std::isfinite(best.sse) || f.sse < best.sse - 1e-12 * (1.0 + best.sse)) best = f;
    }
  const double t0 = time_s[0], t_end = time_s[n - 1];
  out.knot1_s = best.tau1;
  out.knot2_s = best.tau2;
  out.slope1 = best.coef[1];
  out.slope2 = best.coef[1] + best.coef[2];
  out.slope3 = out.slope2 + best.coef[3];

  // The pieces [t0, τ1], [τ1, τ2], [τ2, t_end] (the last may be empty). Growth begins with the
  // first piece climbing at half the steepest rate or more, runs while the pieces climb faster
  // than a plateau, and a plateau piece after it starts the length placement.
  const std::array<double, 3> slope = {out.slope1, out.slope2, out.slope3};
  const std::array<double, 3> begin = {t0, best.tau1, best.tau2};
  const std::array<double, 3> end = {best.tau1, best.tau2, t_end};
  const std::size_t pieces = best.tau2 < t_end ? 3 : 2;
  const double growth_slope = *std::max_element(slope.begin(), slope.begin() + pieces);
  std::size_t first = 0;
  while (first + 1 < pieces && slope[first] < 0.5 * growth_slope) ++first;
  std::size_t last = first;
  while (last + 1 < pieces && slope[last + 1] > o.plateau_slope_ratio * growth_slope) ++last;
  const double growth_start = begin[first];
  const double growth_end = end[last];
  const bool plateau = last + 1 < pieces;
  const double gain = fitted(best, growth_end) - fitted(best, growth_start);
  const double total_gain =
      *std::max_element(bank_height_m.begin(), bank_height_m.end()) - fitted(best, t0);
  if (!(growth_slope > 0.0 && gain >= o.min_rise_m && gain >= o.rise_share * total_gain)) {
    out.diagnostics.push_back("the bank height never grows by min_rise_m: no height_growth stage");
    return out;
  }
  out.stages.push_back({TransportStage::kHeightGrowth, growth_start});

  if (!plateau) {
    out.diagnostics.push_back(
        "the bank height is still rising at the end: no length_placement stage");
    return out;
  }
  out.stages.push_back({TransportStage::kLengthPlacement, growth_end});

  const double h_final = bank_height_m[n - 1], l_final = bank_length_m[n - 1];
  auto steady = [&](std::size_t k) {
    return std::abs(bank_height_m[k] - h_final) <= o.steady_tolerance * std::abs(h_final) &&
           std::abs(bank_length_m[k] - l_final) <= o.steady_tolerance * std::abs(l_final);
  };
  std::size_t first_steady = n;
  for (std::size_t k = n; k-- > 0 && steady(k);) first_steady = k;
  while (first_steady < n && time_s[first_steady] < growth_end) ++first_steady;
  if (first_steady < n && t_end - time_s[first_steady] >= o.min_steady_s) {
    out.stages.push_back({TransportStage::kEquilibrium, time_s[first_steady]});
  } else {
    out.diagnostics.push_back(
        "height and length not steady for min_steady_s at the end: no equilibrium stage");
  }
  return out;
}

}  // namespace fracopt::metrics
