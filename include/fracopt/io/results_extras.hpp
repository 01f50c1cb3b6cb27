#pragma once
/// @file
/// @brief What an optimize or sweep results file holds beside /evaluations (DESIGN.md §6): the
/// design as given, the optimum's summary and its field-unit stage design, and the optimum
/// replica's series and snapshots copied from its simulate file.

#include <filesystem>
#include <string>

#include <H5Cpp.h>
#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"

namespace fracopt::io {

/// @brief Root attribute "schema" (`fracopt.results/1`) and `/design` (attributes "json", the
/// design file as given, and "schema").
void write_design_echo(H5::H5File& file, const design::Design& design);

/// @brief `/summary` (attribute "json": the optimum replica's summary JSON; skipped when null)
/// and `/stage_design` (the optimum `x`, file units by variable name, mapped to the field; or why
/// there is none, for a design without a stage block).
void write_optimum_groups(H5::H5File& file, const design::Design& design,
                          const nlohmann::json& optimum_x, const std::string* summary_json);

/// @brief Copy /series, /snapshots and /grid of a simulate results file into `file`, so that the
/// optimize file alone draws the optimum's sandbank and C(t).
/// @throws std::runtime_error naming the simulate file when it cannot be read or copied.
void copy_simulation_groups(const std::filesystem::path& simulate_file, H5::H5File& file);

}  // namespace fracopt::io
