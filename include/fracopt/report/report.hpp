#pragma once
/// @file
/// @brief The stage-design report (`fracopt report RESULTS.h5 --out DIR`, and
/// `fracopt optimize --report DIR`): `report.md` and a self-contained `report.html`, built from
/// a results file alone (DESIGN.md §6). Decisions: docs/report.md.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "fracopt/design/design.hpp"
#include "fracopt/io/optimize_results_reader.hpp"
#include "fracopt/io/results_types.hpp"
#include "fracopt/io/summary.hpp"
#include "fracopt/report/document.hpp"

namespace fracopt::report {

/// @brief Everything the report reads from one results file.
struct ReportInput {
  std::string file_name;             ///< the results file's name (no folder)
  bool optimize = false;             ///< holds /optimum or /evaluations
  nlohmann::json design_raw;         ///< /design "json" as stored (display strings come from here)
  design::Design design;             ///< the same, validated (name replaced if not a valid name)
  bool design_name_invalid = false;  ///< the stored name breaks [A-Za-z0-9._-]+
  std::optional<io::Summary> summary;
  std::optional<io::Series> series;
  std::optional<io::Snapshot> last_snapshot;
  io::OptimizeResults extra;  ///< /evaluations, /optimum, /stage_design
};

/// @brief Read and check a results file.
/// @throws fracopt::InputError (exit 2) naming the file when it is missing, not HDF5, truncated,
/// of another results schema, not a fracopt results file, or its design or summary is invalid.
ReportInput read_report_input(const std::filesystem::path& results_path);

/// @brief Options of the report writer.
struct ReportOptions {
  std::string gnuplot = "gnuplot";  ///< executable; charts are left out (with a note) if it fails
};

/// @brief What write_report produced.
struct ReportOutput {
  std::filesystem::path markdown, html;
  std::vector<std::filesystem::path> charts;
  std::vector<std::string> warnings;  ///< charts not drawn and why
};

/// @brief The document of the report (also what write_report renders).
Document build_report(const ReportInput& input, const ReportOptions& options,
                      std::vector<Figure>* figures, std::vector<std::string>* warnings);

/// @brief The stage design the report shows: the file's /stage_design when it holds one, else
/// computed from /optimum "x" (optimize files) or the design's own point (simulate files); a
/// JSON with "available": false and the reason when the design has no stage block.
nlohmann::json stage_design_of(const ReportInput& input, bool* from_file);

/// @brief Read `results_path`, write `out_dir`/report.md, report.html and charts/ (each via a
/// temporary name and a rename). Nothing is written when the results file is bad.
/// @throws fracopt::InputError for a bad results file; std::runtime_error if `out_dir` cannot be
/// written.
ReportOutput write_report(const std::filesystem::path& results_path,
                          const std::filesystem::path& out_dir, const ReportOptions& options = {});

}  // namespace fracopt::report
