#pragma once
/// @file
/// @brief Reads the optimize-file objects of DESIGN.md §6 (`/evaluations`, `/optimum`,
/// `/stage_design`) and the layout of any results file, for the report.
///
/// `/evaluations` is read column by column by member name, so the reader follows the table's
/// layout (the optimizer owns it: `io/evaluation_table.hpp`) without depending on its field
/// order: the variable columns are those the dataset's `variables` attribute lists (a JSON array),
/// or, without it, the members named like a design variable.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/io/hdf5_file.hpp"

namespace fracopt::io {

/// @brief The `/evaluations` table, one entry per row in each vector.
struct EvaluationRows {
  std::vector<std::string> variable_names;  ///< e.g. "velocity_m_s"
  std::vector<std::string> variable_units;  ///< "" where the file gives none
  std::vector<std::vector<double>> x;       ///< x[row][variable], model (file) units
  std::vector<std::string> phase;           ///< "screen" / "confirm"; "" when absent
  std::vector<std::string> fidelity, status;
  std::vector<std::uint64_t> seed;
  std::vector<double> pore_volume_ratio;  ///< NaN where a failed row measured nothing
  /// What the optimizer saw: the objective measured, or a failed row's penalty. Tables written
  /// before the column existed: pore_volume_ratio where ok, NaN where failed.
  std::vector<double> objective;
  std::vector<double> wall_time_s;
  std::vector<std::string> summary_json;  ///< "" when absent
  /// @brief Number of rows.
  std::size_t size() const { return status.size(); }
};

/// @brief What a results file holds beyond the simulate contract.
struct OptimizeResults {
  std::optional<std::string> root_schema;  ///< root attribute "schema", if any
  std::optional<std::string> design_json;  ///< /design "json"
  std::optional<std::string> design_schema;
  std::optional<std::string> summary_json;  ///< /summary "json"
  bool has_series = false;
  bool has_snapshots = false;
  std::optional<EvaluationRows> evaluations;
  std::optional<nlohmann::json> optimum;       ///< /optimum "json"
  std::optional<nlohmann::json> stage_design;  ///< /stage_design "json"
};

/// @brief Open `path` read-only and read the objects above that exist.
/// @throws fracopt::InputError naming the file: missing, not HDF5, truncated or damaged, or an
/// object that exists but cannot be read (bad JSON, a malformed table).
OptimizeResults read_optimize_results(const std::filesystem::path& path,
                                      OldFormat old = OldFormat::refuse);

}  // namespace fracopt::io
