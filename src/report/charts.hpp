#pragma once
// Chart specifications of the report: data files and gnuplot scripts built from numbers only.

#include <optional>
#include <vector>

#include "fracopt/report/gnuplot.hpp"
#include "fracopt/report/report.hpp"

namespace fracopt::report::charts {

/// Bank height H(x) of the summary, mm against mm; nullopt without bank columns.
std::optional<ChartSpec> bank_profile(const io::Summary& summary, const design::Design& design);
/// The particles of a snapshot in the x–y plane, coloured by cluster (grey: none).
std::optional<ChartSpec> sandbank(const io::Snapshot& snapshot, const design::Design& design);
/// C(t) and the bank height against model time.
std::optional<ChartSpec> pore_ratio_and_height(const io::Series& series);
/// Injected, settled, exited and in-flight particles against model time.
std::optional<ChartSpec> particle_counts(const io::Series& series);
/// The maximised objective (`objective_label`, e.g. "pore score S") per evaluation (screen /
/// confirm / failed) and the best so far.
std::optional<ChartSpec> history(const io::EvaluationRows& rows,
                                 const std::string& objective_label);
/// The maximised objective against each known variable, evaluations near the optimum
/// highlighted; the star is /optimum's mean, which is of the same objective.
std::optional<ChartSpec> variables(const io::EvaluationRows& rows, const nlohmann::json& optimum,
                                   const std::string& objective_label);

/// The axis label of a design variable name, nullopt for a name the report does not know
/// (unknown names never reach a gnuplot script).
std::optional<std::string> variable_label(const std::string& name);

}  // namespace fracopt::report::charts
