#include "fracopt/io/results_reader.hpp"

#include <array>
#include <system_error>

#include <H5Cpp.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/json_text.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/io/results_writer.hpp"

namespace fracopt::io {

struct ResultsReader::State {
  H5::H5File file;
};

namespace {

// Runs one read; any HDF5 or JSON failure becomes an InputError naming the file and object.
template <class F>
auto guarded(const std::string& file, const std::string& what, F&& f) {
  try {
    return f();
  } catch (const InputError&) {
    throw;
  } catch (const H5::Exception& e) {
    throw InputError(file + ": " + what + ": missing or unreadable (" + e.getDetailMsg() + ")");
  } catch (const nlohmann::ordered_json::exception& e) {
    throw InputError(file + ": " + what + ": not valid JSON (" + e.what() + ")");
  }
}

}  // namespace

ResultsReader::ResultsReader(const std::filesystem::path& path, OldFormat old)
    : name_(path.string()), state_(std::make_unique<State>()) {
  state_->file = open_results_file(path, old);
  const std::string schema = guarded(name_, "root attribute \"schema\"", [&] {
    if (!state_->file.attrExists("schema"))
      throw InputError(name_ + ": not a fracopt results file (no root attribute \"schema\")");
    return h5::read_string_attribute(state_->file, "schema");
  });
  if (schema != kResultsSchema)
    throw InputError(name_ + ": this fracopt reads " + std::string(kResultsSchema) +
                     ", the file is " + schema);
}

ResultsReader::~ResultsReader() = default;

std::string ResultsReader::read_design_json() const {
  return guarded(name_, "/design attribute \"json\"", [&] {
    return h5::read_string_attribute(state_->file.openGroup("/design"), "json");
  });
}

std::string ResultsReader::read_design_schema() const {
  return guarded(name_, "/design attribute \"schema\"", [&] {
    return h5::read_string_attribute(state_->file.openGroup("/design"), "schema");
  });
}

Summary ResultsReader::read_summary() const {
  return guarded(name_, "/summary attribute \"json\"", [&] {
    const auto text = h5::read_string_attribute(state_->file.openGroup("/summary"), "json");
    return summary_from_json(design::parse_ordered_json_text(text, name_ + ":/summary"),
                             name_ + ":/summary");
  });
}

Series ResultsReader::read_series() const {
  return guarded(name_, "/series", [&] {
    const H5::Group g = state_->file.openGroup("/series");
    Series s;
    s.time_s = h5::read_doubles(g, "time_s");
    s.injected = h5::read_uint64s(g, "injected");
    s.settled = h5::read_uint64s(g, "settled");
    s.exited = h5::read_uint64s(g, "exited");
    s.bank_height_m = h5::read_doubles(g, "bank_height_m");
    s.pore_volume_ratio = h5::read_doubles(g, "pore_volume_ratio");
    const std::size_t n = s.time_s.size();
    if (s.injected.size() != n || s.settled.size() != n || s.exited.size() != n ||
        s.bank_height_m.size() != n || s.pore_volume_ratio.size() != n)
      throw InputError(name_ + ": /series: datasets differ in length");
    return s;
  });
}

GridInfo ResultsReader::read_grid() const {
  return guarded(name_, "/grid", [&] {
    const H5::Group g = state_->file.openGroup("/grid");
    const auto shape = h5::read_uint64_attribute(g, "shape");
    const auto origin = h5::read_double_attribute(g, "origin_m");
    const auto spacing = h5::read_double_attribute(g, "spacing_m");
    if (shape.size() != 3 || origin.size() != 3 || spacing.size() != 3)
      throw InputError(name_ + ": /grid: shape, origin_m and spacing_m must have 3 entries");
    GridInfo grid;
    for (std::size_t a = 0; a < 3; ++a) {
      grid.shape[a] = shape[a];
      grid.origin_m[a] = origin[a];
      grid.spacing_m[a] = spacing[a];
    }
    return grid;
  });
}

std::size_t ResultsReader::snapshot_count() const {
  return guarded(name_, "/snapshots", [&] {
    return static_cast<std::size_t>(state_->file.openGroup("/snapshots").getNumObjs());
  });
}

Snapshot ResultsReader::read_snapshot(std::size_t k) const {
  const std::string where = "/snapshots/" + std::to_string(k);
  if (k >= snapshot_count())
    throw InputError(name_ + ": " + where + ": no such snapshot (the file has " +
                     std::to_string(snapshot_count()) + ")");
  return guarded(name_, where, [&] {
    const H5::Group g = state_->file.openGroup(where);
    Snapshot s;
    const auto t = h5::read_double_attribute(g, "time_s");
    if (t.size() != 1) throw InputError(name_ + ": " + where + ": time_s must be one number");
    s.time_s = t[0];
    const H5::Group p = g.openGroup("particles");
    std::vector<hsize_t> dims;
    s.position = h5::read_doubles(p, "position", &dims);
    s.velocity = h5::read_doubles(p, "velocity");
    s.radius = h5::read_doubles(p, "radius");
    s.age_s = h5::read_doubles(p, "age_s");
    s.cluster = h5::read_int32s(p, "cluster");
    const std::size_t n = s.radius.size();
    if (s.position.size() != 3 * n || s.velocity.size() != 3 * n || s.age_s.size() != n ||
        s.cluster.size() != n)
      throw InputError(name_ + ": " + where + "/particles: datasets disagree on the count");
    s.has_fluid = g.nameExists("fluid");
    if (s.has_fluid) {
      const H5::Group f = g.openGroup("fluid");
      s.fluid_velocity = h5::read_doubles(f, "velocity");
      s.pressure = h5::read_doubles(f, "pressure");
      s.void_fraction = h5::read_doubles(f, "void_fraction");
    }
    return s;
  });
}

}  // namespace fracopt::io
