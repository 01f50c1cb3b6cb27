#pragma once
/// @file
/// @brief The run's end time and the time average of C and the pore score over its final window
/// (issue 16; docs/simulation.md "When a run stops", docs/metrics.md "Pore score").
///
/// The run ends `settle_after_s` after the end of the last sand-laden pulse within duration_s
/// (design /injection/schedule/stop = settle_after), or at duration_s (stop = duration, the rule
/// before issue 16). Over the final window [end − W, end] C and the pore score are sampled at n
/// evenly spaced instants (n ≥ 10) and their mean and standard deviation reported.

#include <cstddef>
#include <string>

#include "fracopt/design/design.hpp"

namespace fracopt::sim {

/// @brief The planned end of a run and its averaging window, fixed before the run starts.
struct RunPlan {
  double end_s = 0.0;  ///< model time the run ends [s]
  /// End of the last sand-laden pulse within duration_s [s]; duration_s when nothing is injected
  /// (no pulse to settle after: the run ends at duration_s whatever the stop rule).
  double last_pulse_end_s = 0.0;
  double window_s = 0.0;     ///< W, the averaging window [s]; ≤ end_s
  std::size_t samples = 10;  ///< n instants end − W + k W/n, k = 1..n; ≥ 10
  std::string window_rule;   ///< "final pulse period", "settle_after_s" or "design"
  std::string stop_rule;     ///< "settle_after" or "duration"
};

/// @brief The plan of `design`'s schedule; /output/series_interval_s sets n = max(10, round(W /
/// series_interval_s)).
/// `injects`: sand enters the slot (velocity and concentration > 0).
RunPlan plan_run(const design::Design& design, bool injects);

/// @brief Running sums of the time average: the whole observer state of the averaging, one
/// plain value so that a checkpoint of the simulation can store and restore it as it is.
struct ObjectiveAverageState {
  std::size_t next_sample = 1;              ///< index k of the next instant end − W + k W/n
  std::size_t taken = 0;                    ///< samples added
  double first_s = 0.0, last_s = 0.0;       ///< times of the first and last sample [s]
  double mean_c = 0.0, m2_c = 0.0;          ///< Welford mean and sum of squared deviations of C
  double mean_score = 0.0, m2_score = 0.0;  ///< the same for the pore score
};

/// @brief The time of sample k of `plan` [s].
double sample_time(const RunPlan& plan, std::size_t k);

/// @brief Add one sample of C and the pore score at `time_s`.
void add_sample(ObjectiveAverageState& state, double time_s, double c, double score);

/// @brief The time average as reported.
struct TimeAverage {
  std::size_t samples = 0;
  double window_start_s = 0.0, window_end_s = 0.0;  ///< planned window [s]
  double first_s = 0.0, last_s = 0.0;               ///< sampled span [s]
  double pore_volume_ratio_mean = 0.0, pore_volume_ratio_std = 0.0;
  double pore_score_mean = 0.0, pore_score_std = 0.0;  ///< std: sample standard deviation (n − 1)
};

/// @brief The average of `state` over `plan`'s window.
TimeAverage time_average(const RunPlan& plan, const ObjectiveAverageState& state);

}  // namespace fracopt::sim
