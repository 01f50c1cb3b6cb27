#include "results_extras.hpp"

#include <iostream>

#include "fracopt/field/stage_design.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/results_writer.hpp"
#include "fracopt/report/report.hpp"

namespace fracopt::cli {

namespace {

void write_json_group(H5::H5File& file, const std::string& name, const std::string& json) {
  H5::Group g = file.createGroup(name);
  io::h5::write_string_attribute(g, "json", json);
}

}  // namespace

const io::EvaluationRecord* optimum_record(const optimize::RunSummary& s) {
  for (const auto& r : s.records) {
    if (r.ok && r.fidelity == s.best_fidelity && r.x == s.best_x && !r.summary_json.empty()) {
      return &r;
    }
  }
  return nullptr;
}

void copy_simulation_groups(const std::filesystem::path& simulate_file, H5::H5File& file) {
  // H5::Exception is not a std::exception: turn it into one that names the file.
  try {
    const H5::H5File src(simulate_file.string(), H5F_ACC_RDONLY);
    for (const char* name : {"series", "snapshots", "grid"}) {
      if (!src.nameExists(name)) continue;
      if (H5Ocopy(src.getId(), name, file.getId(), name, H5P_DEFAULT, H5P_DEFAULT) < 0) {
        throw std::runtime_error(simulate_file.string() + ": could not copy /" + name);
      }
    }
  } catch (const H5::Exception& e) {
    throw std::runtime_error(simulate_file.string() + ": " + e.getDetailMsg());
  }
}

void write_design_and_stage(H5::H5File& file, const design::Design& d,
                            const optimize::RunSummary& summary) {
  io::h5::write_string_attribute(file, "schema", std::string(io::kResultsSchema));
  H5::Group g = file.createGroup("/design");
  io::h5::write_string_attribute(g, "json", d.source_json);
  io::h5::write_string_attribute(g, "schema", std::string(design::kSchema));
  if (const auto* r = optimum_record(summary)) write_json_group(file, "/summary", r->summary_json);
  const nlohmann::json optimum = summary.to_json();
  const nlohmann::json stage =
      d.stage ? field::to_json(
                    field::build_stage_design(d, field::model_point_with(d, optimum.at("x"))))
              : field::unavailable_stage_design_json("the design has no stage block");
  write_json_group(file, "/stage_design", stage.dump());
}

void write_report_if_available(const std::string& results_path, const std::string& report_dir) {
  const auto out = report::write_report(results_path, report_dir);
  for (const auto& w : out.warnings) std::cerr << "fracopt report: " << w << '\n';
  std::cout << "report: " << out.html.string() << '\n';
}

}  // namespace fracopt::cli
