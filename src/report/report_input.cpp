#include <regex>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/field/stage_design.hpp"
#include "fracopt/io/results_reader.hpp"
#include "fracopt/io/results_writer.hpp"
#include "fracopt/report/report.hpp"

namespace fracopt::report {

ReportInput read_report_input(const std::filesystem::path& path) {
  const std::string fname = path.string();
  ReportInput in;
  in.file_name = path.filename().string();
  in.extra = io::read_optimize_results(path);  // missing, not HDF5, damaged: InputError
  const auto& x = in.extra;
  in.optimize = x.optimum.has_value() || x.evaluations.has_value();
  if (x.root_schema) {
    if (*x.root_schema != io::kResultsSchema)
      throw InputError(fname + ": this fracopt reads " + std::string(io::kResultsSchema) +
                       ", the file is " + *x.root_schema);
  } else if (!in.optimize) {
    throw InputError(fname + ": not a fracopt results file (no root attribute \"schema\")");
  }
  if (!x.design_json) throw InputError(fname + ": /design attribute \"json\": missing");
  try {
    in.design_raw = nlohmann::json::parse(*x.design_json);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fname + ": /design attribute \"json\": not valid JSON (" + e.what() + ")");
  }
  if (!in.design_raw.is_object())
    throw InputError(fname + ": /design attribute \"json\": not a JSON object");
  // The name is shown, never used: a file whose name breaks the pattern (edited, or hostile) is
  // reported with the name escaped, its physics validated under a stand-in name.
  nlohmann::json for_parse = in.design_raw;
  static const std::regex kName("[A-Za-z0-9._-]+");
  if (!for_parse.contains("name") || !for_parse["name"].is_string() ||
      !std::regex_match(for_parse["name"].get<std::string>(), kName)) {
    in.design_name_invalid = true;
    for_parse["name"] = "stored-design";
  }
  in.design = design::parse_design(for_parse.dump(), fname + ":/design");

  if (x.summary_json) {
    try {
      in.summary = io::summary_from_json(nlohmann::ordered_json::parse(*x.summary_json),
                                         fname + ":/summary");
    } catch (const nlohmann::json::exception& e) {
      throw InputError(fname + ": /summary attribute \"json\": not valid JSON (" + e.what() + ")");
    }
  } else if (!in.optimize) {
    throw InputError(fname + ": /summary: missing (a simulate results file always has one)");
  }
  if (x.root_schema && (x.has_series || x.has_snapshots)) {
    const io::ResultsReader reader(path);
    if (x.has_series) in.series = reader.read_series();
    if (x.has_snapshots) {
      const std::size_t n = reader.snapshot_count();
      if (n > 0) in.last_snapshot = reader.read_snapshot(n - 1);
    }
  }
  return in;
}

nlohmann::json stage_design_of(const ReportInput& in, bool* from_file) {
  *from_file = false;
  if (in.extra.stage_design) {
    if (!in.extra.stage_design->is_object())
      throw InputError(in.file_name + ": /stage_design attribute \"json\": not a JSON object");
    *from_file = true;
    return *in.extra.stage_design;
  }
  if (!in.design.stage)
    return field::unavailable_stage_design_json(
        "the design has no stage block, so the model cannot be mapped to a field stage");
  field::ModelPoint p = field::model_point_of(in.design);
  if (in.extra.optimum && in.extra.optimum->contains("x"))
    p = field::model_point_with(in.design, (*in.extra.optimum)["x"]);
  return field::to_json(field::build_stage_design(in.design, p));
}

}  // namespace fracopt::report
