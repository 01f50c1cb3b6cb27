#pragma once
#include <filesystem>
// What an optimize results file holds beside /evaluations and /optimum: the design as given and
// the optimum in field units (DESIGN.md §6).

#include <string>

#include <H5Cpp.h>

#include "fracopt/design/design.hpp"
#include "fracopt/optimize/run_summary.hpp"

namespace fracopt::cli {

/// Root attribute "schema" of an optimize or sweep results file.
inline constexpr const char* kOptimizeResultsSchema = "fracopt.optimize/1";

void write_design_and_stage(H5::H5File& file, const design::Design& design,
                            const optimize::RunSummary& summary);

/// The confirmed optimum's replica (first successful record at the best point and confirming
/// fidelity), or null when the run confirmed nothing.
const io::EvaluationRecord* optimum_record(const optimize::RunSummary& summary);

/// Copy /series, /snapshots and /grid of a simulate results file into `file`, so the optimize
/// file alone draws the optimum's sandbank and C(t) (DESIGN.md §6).
void copy_simulation_groups(const std::filesystem::path& simulate_file, H5::H5File& file);

void write_report_if_available(const std::string& results_path, const std::string& report_dir);

}  // namespace fracopt::cli
