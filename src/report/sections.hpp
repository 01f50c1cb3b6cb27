#pragma once
// The report's sections, each built from the results file's content alone.

#include <optional>
#include <string>

#include "fracopt/report/report.hpp"
#include "fracopt/report/surrogate_report.hpp"

namespace fracopt::report::sections {

/// A string member of the stored design JSON ("" when absent; a non-string is shown as JSON).
std::string design_string(const nlohmann::json& object, const char* key);
/// True when a stage-design JSON is an object with "available": true (untrusted input).
bool stage_available(const nlohmann::json& stage);
/// A number member of an untrusted JSON object; NaN when absent or not a number.
double num_at(const nlohmann::json& object, const char* key);
/// A member of an untrusted JSON object; null when absent or `object` is not an object.
const nlohmann::json& sub(const nlohmann::json& object, const char* key);
/// Fixed-point text with `digits` decimals ("–" for a non-finite value).
std::string fixed(double v, int digits);
/// What the run maximised, as the report names it: "pore score S" or "pore volume ratio C"
/// (/optimum's mean and the objective column hold it).
std::string objective_label(const ReportInput& in);
/// `text` with its first letter upper-case (ASCII).
std::string capitalised(std::string text);

Section overview(const ReportInput& in);
Section stage_and_well(const ReportInput& in);
Section optimum(const ReportInput& in);
Table fidelity_use_table(const io::EvaluationRows& rows);
/// Screening against confirmation at the same points (none when no point has both).
std::optional<Table> screen_vs_confirm_table(const io::EvaluationRows& rows);
Section stage_design(const ReportInput& in, const nlohmann::json& stage, bool from_file);
Section pump_schedule(const nlohmann::json& stage);
/// stage_comparison.cpp: the schedule against the same stage pumped continuously and against the
/// stage's own plan (a table and what each difference is); empty for a file without
/// /stage_design/comparison.
std::vector<Block> stage_comparison(const nlohmann::json& stage);
Section simulation(const ReportInput& in);
Section design_inputs(const ReportInput& in);
Section fidelity(const ReportInput& in);
Section assumptions(const ReportInput& in, const nlohmann::json& stage);
Section limitations(const ReportInput& in);

// surrogate_report.cpp (issue 17):
/// The termination reason and, for multi_fidelity, each tier's evaluations and cost.
Section search(const ReportInput& in);
/// The surrogate's model, the bound warnings (highlighted) or that there are none.
std::vector<Block> surrogate_text(const ReportInput& in, const RunAnalysis& analysis);
/// Caption of variable v's partial-dependence chart: which model, what the band is.
std::string partial_dependence_caption(const RunAnalysis& analysis, std::size_t v);

}  // namespace fracopt::report::sections
