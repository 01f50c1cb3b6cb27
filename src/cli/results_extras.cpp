#include "results_extras.hpp"

#include <iostream>

#include "fracopt/io/hdf5_util.hpp"

namespace fracopt::cli {

void write_design_and_stage(H5::H5File& file, const design::Design& d,
                            const optimize::RunSummary&) {
  io::h5::write_string_attribute(file, "schema", kOptimizeResultsSchema);
  H5::Group g = file.createGroup("/design");
  io::h5::write_string_attribute(g, "json", d.source_json);
  io::h5::write_string_attribute(g, "schema", std::string(design::kSchema));
}

void write_report_if_available(const std::string&, const std::string& report_dir) {
  std::cerr << "fracopt optimize: the report writer is not built yet; nothing written to "
            << report_dir << '\n';
}

}  // namespace fracopt::cli
