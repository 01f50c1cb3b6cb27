#pragma once
/// @file
/// @brief What the report says about an optimize run's surrogate (issue 17): the surrogate
/// refitted from the results file's `/evaluations` (optimize::fit_run_surrogate), each
/// variable's partial dependence with its band (optimize::partial_dependence), the warnings for
/// an optimum on a bound of the search box (optimize::bound_warnings), and the chart of one
/// variable's partial dependence. Decisions: docs/report.md, "Surrogate".

#include <optional>
#include <string>
#include <vector>

#include "fracopt/io/evaluation_record.hpp"
#include "fracopt/optimize/surrogate_analysis.hpp"
#include "fracopt/optimize/variable.hpp"
#include "fracopt/report/gnuplot.hpp"
#include "fracopt/report/report.hpp"

namespace fracopt::report {

/// @brief The surrogate analysis of an optimize results file.
struct RunAnalysis {
  bool available = false;  ///< false: nothing fitted; `reason` says why
  std::string reason;
  std::vector<optimize::Variable> variables;  ///< search box: /optimum "bounds", else the design's
  std::vector<std::string> ladder;            ///< the design's ladder (else the file's fidelities)
  std::vector<io::EvaluationRecord> records;  ///< the rows the surrogate was fitted to
  std::string model;                          ///< RunSurrogate::description
  bool co_kriging = false;                    ///< two tiers modelled (else one GP)
  std::vector<optimize::PartialDependence> partial_dependence;  ///< one per variable, in order
  std::optional<std::vector<double>> optimum_x;  ///< /optimum "x" in the variables' order
  std::vector<optimize::BoundWarning> bound_warnings;
  optimize::PartialDependenceOptions pd_options;  ///< what the curves were computed with
  optimize::BoundWarningOptions bound_options;    ///< what the warnings were computed with
};

/// @brief The rows of `/evaluations` as records for the surrogate: x, phase, fidelity, seed,
/// ok and the objective the search saw (rows without a finite objective are left out: failed
/// rows of tables written before the objective column).
std::vector<io::EvaluationRecord> records_of(const io::EvaluationRows& rows);

/// @brief Fit and analyse; never throws for a file the surrogate cannot use (too few rows, a
/// box without width, a failed fit): `available` is false and `reason` says so.
RunAnalysis analyse_run(const ReportInput& input,
                        const optimize::PartialDependenceOptions& pd_options = {},
                        const optimize::BoundWarningOptions& bound_options = {});

namespace charts {

/// @brief One variable's partial dependence: the band (mean ± band) as a filled curve, the mean
/// as a line, the evaluated points (objective against the variable, by tier; failed ones at
/// their penalty), the optimum and the search bounds as vertical lines. Data file `pd.dat` holds
/// x, mean, mean − band, mean + band per grid value. nullopt for a variable name the report
/// does not know (no design text reaches a script) or an empty curve.
std::optional<ChartSpec> partial_dependence(const RunAnalysis& analysis, std::size_t variable,
                                            const std::string& objective_label);

}  // namespace charts

}  // namespace fracopt::report
