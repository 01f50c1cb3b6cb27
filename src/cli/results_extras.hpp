#pragma once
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

void write_report_if_available(const std::string& results_path, const std::string& report_dir);

}  // namespace fracopt::cli
