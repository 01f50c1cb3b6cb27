#include "fracopt/io/optimize_results_reader.hpp"

#include <array>
#include <cmath>
#include <limits>
#include <system_error>

#include <H5Cpp.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"

namespace fracopt::io {

namespace {

bool link_exists(const H5::H5File& file, const char* name) {
  return H5Lexists(file.getId(), name, H5P_DEFAULT) > 0;
}

std::optional<std::string> optional_string_attribute(const H5::H5Object& obj, const char* name) {
  if (!obj.attrExists(name)) return std::nullopt;
  return h5::read_string_attribute(obj, name);
}

bool has_member(const H5::CompType& type, const std::string& name) {
  for (int i = 0; i < type.getNmembers(); ++i)
    if (type.getMemberName(static_cast<unsigned>(i)) == name) return true;
  return false;
}

// One numeric column by member name, converted by HDF5 to double (or uint64).
template <class T>
std::vector<T> read_number_column(const H5::DataSet& ds, std::size_t rows, const std::string& name,
                                  const H5::PredType& mem_type) {
  H5::CompType sub(sizeof(T));
  sub.insertMember(name, 0, mem_type);
  std::vector<T> out(rows);
  if (rows > 0) ds.read(out.data(), sub);
  return out;
}

// Read by fracopt from the checked heap references (h5::read_string_member), not by HDF5.
std::vector<std::string> read_string_column(const H5::DataSet& ds, std::size_t rows,
                                            const std::string& name) {
  if (rows == 0) return {};
  return h5::read_string_member(ds, name, "/evaluations/" + name);
}

EvaluationRows read_evaluations(const H5::H5File& file, const std::string& fname) {
  const H5::DataSet ds = file.openDataSet("/evaluations");
  if (ds.getTypeClass() != H5T_COMPOUND)
    throw InputError(fname + ": /evaluations: not a compound table");
  const H5::CompType type = ds.getCompType();
  const H5::DataSpace space = ds.getSpace();
  if (space.getSimpleExtentNdims() != 1)
    throw InputError(fname + ": /evaluations: must be one-dimensional");
  hsize_t dims[1] = {0};
  space.getSimpleExtentDims(dims);
  const std::size_t rows = dims[0];

  EvaluationRows t;
  if (const auto vars = optional_string_attribute(ds, "variables")) {
    t.variable_names = nlohmann::json::parse(*vars).get<std::vector<std::string>>();
  } else {
    for (const char* v : {"velocity_m_s", "viscosity_mPa_s", "concentration", "gap_s"})
      if (has_member(type, v)) t.variable_names.push_back(v);
  }
  nlohmann::json units = nlohmann::json::object();
  if (const auto u = optional_string_attribute(ds, "units")) units = nlohmann::json::parse(*u);
  for (const auto& v : t.variable_names) {
    if (!has_member(type, v))
      throw InputError(fname + ": /evaluations: no column for variable \"" + v + "\"");
    t.variable_units.push_back(units.is_object() && units.contains(v) && units[v].is_string()
                                   ? units[v].get<std::string>()
                                   : "");
  }
  for (const char* required : {"status", "pore_volume_ratio"})
    if (!has_member(type, required))
      throw InputError(fname + ": /evaluations: no column \"" + std::string(required) + "\"");

  std::vector<std::vector<double>> columns;
  for (const auto& v : t.variable_names)
    columns.push_back(read_number_column<double>(ds, rows, v, H5::PredType::NATIVE_DOUBLE));
  t.x.assign(rows, std::vector<double>(columns.size()));
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < columns.size(); ++c) t.x[r][c] = columns[c][r];
  t.status = read_string_column(ds, rows, "status");
  t.pore_volume_ratio =
      read_number_column<double>(ds, rows, "pore_volume_ratio", H5::PredType::NATIVE_DOUBLE);
  if (has_member(type, "objective")) {
    t.objective = read_number_column<double>(ds, rows, "objective", H5::PredType::NATIVE_DOUBLE);
  } else {
    t.objective = t.pore_volume_ratio;
    for (std::size_t r = 0; r < rows; ++r)
      if (t.status[r] != "ok") t.objective[r] = std::numeric_limits<double>::quiet_NaN();
  }
  const auto strings_or_empty = [&](const char* name) {
    return has_member(type, name) ? read_string_column(ds, rows, name)
                                  : std::vector<std::string>(rows);
  };
  t.phase = strings_or_empty("phase");
  t.fidelity = strings_or_empty("fidelity");
  t.summary_json = strings_or_empty("summary_json");
  t.seed = has_member(type, "seed")
               ? read_number_column<std::uint64_t>(ds, rows, "seed", H5::PredType::NATIVE_UINT64)
               : std::vector<std::uint64_t>(rows, 0);
  t.wall_time_s =
      has_member(type, "wall_time_s")
          ? read_number_column<double>(ds, rows, "wall_time_s", H5::PredType::NATIVE_DOUBLE)
          : std::vector<double>(rows, std::numeric_limits<double>::quiet_NaN());
  return t;
}

std::optional<nlohmann::json> json_attribute_of(const H5::H5File& file, const char* path) {
  if (!link_exists(file, path)) return std::nullopt;
  const H5::Group g = file.openGroup(path);
  return nlohmann::json::parse(h5::read_string_attribute(g, "json"));
}

}  // namespace

OptimizeResults read_optimize_results(const std::filesystem::path& path, OldFormat old) {
  const std::string fname = path.string();
  const H5::H5File file = open_results_file(path, old);
  OptimizeResults out;
  std::string where = "root attribute \"schema\"";
  try {
    out.root_schema = optional_string_attribute(file, "schema");
    where = "/design";
    if (link_exists(file, "/design")) {
      const H5::Group g = file.openGroup("/design");
      out.design_json = optional_string_attribute(g, "json");
      out.design_schema = optional_string_attribute(g, "schema");
    }
    where = "/summary";
    if (link_exists(file, "/summary"))
      out.summary_json = optional_string_attribute(file.openGroup("/summary"), "json");
    out.has_series = link_exists(file, "/series");
    out.has_snapshots = link_exists(file, "/snapshots");
    where = "/evaluations";
    if (link_exists(file, "/evaluations")) out.evaluations = read_evaluations(file, fname);
    where = "/optimum attribute \"json\"";
    out.optimum = json_attribute_of(file, "/optimum");
    where = "/stage_design attribute \"json\"";
    out.stage_design = json_attribute_of(file, "/stage_design");
  } catch (const InputError&) {
    throw;
  } catch (const H5::Exception& e) {
    throw InputError(fname + ": " + where + ": missing or unreadable (" + e.getDetailMsg() + ")");
  } catch (const nlohmann::json::exception& e) {
    throw InputError(fname + ": " + where + ": not valid JSON (" + e.what() + ")");
  }
  return out;
}

}  // namespace fracopt::io
