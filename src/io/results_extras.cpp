#include "fracopt/io/results_extras.hpp"

#include <stdexcept>

#include "fracopt/field/stage_design.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/results_writer.hpp"

namespace fracopt::io {

namespace {

void write_json_group(H5::H5File& file, const std::string& name, const std::string& json) {
  H5::Group g = file.createGroup(name);
  h5::write_string_attribute(g, "json", json);
}

}  // namespace

void write_design_echo(H5::H5File& file, const design::Design& d) {
  h5::write_string_attribute(file, "schema", std::string(kResultsSchema));
  H5::Group g = file.createGroup("/design");
  h5::write_string_attribute(g, "json", d.source_json);
  h5::write_string_attribute(g, "schema", std::string(design::kSchema));
}

void write_optimum_groups(H5::H5File& file, const design::Design& d,
                          const nlohmann::json& optimum_x, const std::string* summary_json) {
  if (summary_json) write_json_group(file, "/summary", *summary_json);
  const nlohmann::json stage =
      d.stage ? field::to_json(field::build_stage_design(d, field::model_point_with(d, optimum_x)))
              : field::unavailable_stage_design_json("the design has no stage block");
  write_json_group(file, "/stage_design", stage.dump());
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

}  // namespace fracopt::io
