#pragma once
/// @file
/// @brief The `/evaluations` compound table and the `/optimum` attribute of an optimize results
/// file (DESIGN.md §6).
///
/// `/evaluations` has one row per evaluation, in completion order (a sweep file: plan order, and
/// index is the plan position), with the fields
///   index (uint64), phase (string: "screen" | "confirm" | "sweep"), one float64 field per design
///   variable named as the variable (e.g. `velocity_m_s`), fidelity (string), seed (uint64), status
///   (string: "ok" | "failed"), pore_volume_ratio, placed_fraction, objective, wall_time_s
///   (float64; NaN where a failed evaluation measured nothing), diagnostic (string), summary_json
///   (string).
/// Strings are variable-length UTF-8. The dataset's attribute `units` is a JSON object from
/// field name to unit ("1" for dimensionless, "" for labels), `variables` a JSON array of the
/// variable field names in order.
/// `/optimum` is a group whose attribute `json` holds the confirmed optimum in model units.

#include <functional>
#include <string>
#include <vector>

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include "fracopt/io/evaluation_record.hpp"

namespace fracopt::io {

/// @brief The rows of `/evaluations` and the names and units of their variable columns.
struct EvaluationTable {
  std::vector<std::string> variable_names;  ///< column names, e.g. "velocity_m_s"
  std::vector<std::string> variable_units;  ///< one per name, e.g. "m/s"
  std::vector<EvaluationRecord> records;    ///< x.size() == variable_names.size() in every row
};

/// @brief Write `table` as dataset `evaluations` under `parent`. Throws std::invalid_argument
/// when a record's x does not match the variable columns, H5::Exception on HDF5 errors.
void write_evaluation_table(H5::Group& parent, const EvaluationTable& table);

/// @brief Read dataset `evaluations` under `parent`, as written by write_evaluation_table().
EvaluationTable read_evaluation_table(const H5::Group& parent);

/// @brief Write group `optimum` under `parent` with attribute `json` = optimum.dump().
void write_optimum(H5::Group& parent, const nlohmann::json& optimum);

/// @brief Read the attribute `json` of group `optimum` under `parent`.
nlohmann::json read_optimum(const H5::Group& parent);

/// @brief Write a whole results file: `/evaluations`, `/optimum`, then whatever `also_write`
/// adds (e.g. `/design`, `/stage_design`), to `path + ".tmp"`, renamed onto `path` only after
/// the file is closed, so a crash never leaves a truncated file under the final name.
void write_optimization_results(const std::string& path, const EvaluationTable& table,
                                const nlohmann::json& optimum,
                                const std::function<void(H5::H5File&)>& also_write = {});

}  // namespace fracopt::io
