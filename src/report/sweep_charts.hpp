#pragma once
// The sweep's chart: mean C against one varied variable, ± one sample standard deviation, and the
// mean placed fraction on the right axis.

#include <optional>
#include <string>

#include <nlohmann/json.hpp>

#include "fracopt/report/gnuplot.hpp"

namespace fracopt::report::charts {

/// Mean pore volume ratio (or pore score) against `variable` (a name of the `/sweep` JSON's axes)
/// with error bars (± sample std; none where n_ok < 2) and "n=k" above each point; one line per
/// combination of the other axes' values; the mean placed fraction of each point on the right
/// axis, dashed (where C is 0 or a plateau, it is what shows the transport trend). nullopt when no
/// point of `variable` has a mean, or the name is not a design variable the report knows.
/// Which per-point statistic a sweep chart draws: eq (15)'s C or the time-averaged pore score.
enum class SweepQuantity { kPoreVolumeRatio, kPoreScore };

std::optional<ChartSpec> sweep_chart(const nlohmann::json& sweep, const std::string& variable,
                                     SweepQuantity quantity = SweepQuantity::kPoreVolumeRatio);

}  // namespace fracopt::report::charts
