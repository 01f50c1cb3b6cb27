#pragma once
/// @file
/// @brief Does a one-variable study show a trend beyond its seed scatter? The shape tests of the
/// paper's three studies (issue 16; docs/sweep.md "Trend shapes"): a rise or a fall from the
/// first point to the last, and an interior maximum above both ends, each by more than twice
/// the standard error of the difference of two point means, with the scatter pooled over every
/// point (the seeds are the same at each point, so one scatter is the better estimate of all).

#include <optional>
#include <string>
#include <vector>

namespace fracopt::optimize {

/// @brief One point of a study: the variable's value and its replicas' mean and sample standard
/// deviation (NaN with fewer than two), over `n` successful replicas.
struct TrendPoint {
  double x = 0.0;
  int n = 0;
  double mean = 0.0;
  double std_dev = 0.0;
};

/// @brief A difference of two point means against twice its standard error.
struct MeanDifference {
  double difference = 0.0;  ///< the later (or interior) mean minus the other [-]
  double two_se = 0.0;      ///< 2 s_p √(1/n_a + 1/n_b) [-]
};

/// @brief The shape tests of one quantity along one variable.
struct TrendShape {
  std::string quantity;  ///< e.g. "pore_volume_ratio", "pore_score"
  std::string variable;  ///< the varied design variable
  /// Why the shape could not be tested (fewer than two points, no replicated point); empty
  /// when it was.
  std::string not_tested;
  double pooled_std_dev = 0.0;  ///< s_p = √(Σ (n_i − 1) s_i² / Σ (n_i − 1)) [-]
  int dof = 0;                  ///< Σ (n_i − 1), its degrees of freedom
  double first_x = 0.0, last_x = 0.0;
  MeanDifference end_change;  ///< last − first
  /// The interior point of the highest mean (three points or more), and its mean above the first
  /// and above the last.
  std::optional<double> peak_x;
  MeanDifference peak_above_first, peak_above_last;

  bool rises() const { return not_tested.empty() && end_change.difference > end_change.two_se; }
  bool falls() const { return not_tested.empty() && -end_change.difference > end_change.two_se; }
  /// @brief The interior peak stands above both ends by more than twice their standard errors.
  bool interior_maximum() const {
    return not_tested.empty() && peak_x && peak_above_first.difference > peak_above_first.two_se &&
           peak_above_last.difference > peak_above_last.two_se;
  }
  /// @brief "interior maximum", "rise", "fall", "interior maximum and rise", ...; "flat within
  /// the scatter" when none; "not tested (...)".
  std::string verdict() const;
  /// @brief One line with the verdict and its numbers.
  std::string describe() const;
};

/// @brief The shape tests of `points`, in the order of the variable's values. Points without a
/// successful replica (n = 0 or a non-finite mean) are left out; the scatter is pooled over the
/// points with n ≥ 2 and a finite standard deviation.
TrendShape trend_shape(const std::string& quantity, const std::string& variable,
                       std::vector<TrendPoint> points);

}  // namespace fracopt::optimize
