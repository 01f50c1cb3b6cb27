#include "fracopt/io/evaluation_table.hpp"

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <limits>
#include <map>
#include <stdexcept>

#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/hdf5_util.hpp"

namespace fracopt::io {
namespace {

// Fields in row order. Variable columns sit after "phase"; names are checked for clashes.
enum class Kind { kU64, kF64, kStr };
struct Field {
  std::string name;
  Kind kind;
  std::size_t offset = 0;
};

const char* const kFixedNames[] = {
    "index",           "phase",      "fidelity",  "seed",        "status",     "pore_volume_ratio",
    "placed_fraction", "pore_score", "objective", "wall_time_s", "diagnostic", "summary_json"};

std::vector<Field> layout(const std::vector<std::string>& variables, std::size_t* row_size) {
  std::vector<Field> f = {{"index", Kind::kU64}, {"phase", Kind::kStr}};
  for (const auto& v : variables) {
    for (const char* fixed : kFixedNames)
      if (v == fixed) throw std::invalid_argument("variable name clashes with a column: " + v);
    f.push_back({v, Kind::kF64});
  }
  for (const auto& extra : std::vector<Field>{{"fidelity", Kind::kStr},
                                              {"seed", Kind::kU64},
                                              {"status", Kind::kStr},
                                              {"pore_volume_ratio", Kind::kF64},
                                              {"placed_fraction", Kind::kF64},
                                              {"pore_score", Kind::kF64},
                                              {"objective", Kind::kF64},
                                              {"wall_time_s", Kind::kF64},
                                              {"diagnostic", Kind::kStr},
                                              {"summary_json", Kind::kStr}})
    f.push_back(extra);
  std::size_t off = 0;
  for (auto& field : f) {
    field.offset = off;
    off += 8;  // uint64, double and char* are all 8 bytes on the platforms we build for
  }
  static_assert(sizeof(char*) == 8 && sizeof(double) == 8);
  *row_size = off;
  return f;
}

H5::CompType compound_type(const std::vector<Field>& fields, std::size_t row_size) {
  H5::CompType t(row_size);
  const H5::StrType vstr(H5::PredType::C_S1, H5T_VARIABLE);
  for (const auto& f : fields) {
    switch (f.kind) {
      case Kind::kU64:
        t.insertMember(f.name, f.offset, H5::PredType::NATIVE_UINT64);
        break;
      case Kind::kF64:
        t.insertMember(f.name, f.offset, H5::PredType::NATIVE_DOUBLE);
        break;
      case Kind::kStr:
        t.insertMember(f.name, f.offset, vstr);
        break;
    }
  }
  return t;
}

void write_string_attribute(H5::H5Object& obj, const std::string& name, const std::string& value) {
  const H5::StrType vstr(H5::PredType::C_S1, H5T_VARIABLE);
  H5::Attribute a = obj.createAttribute(name, vstr, H5::DataSpace(H5S_SCALAR));
  a.write(vstr, value);
}

// The checked read (heap references, null strings): these files come from users too.
std::string read_string_attribute(const H5::H5Object& obj, const std::string& name) {
  return h5::read_string_attribute(obj, name);
}

}  // namespace

void write_evaluation_table(H5::Group& parent, const EvaluationTable& table) {
  if (table.variable_units.size() != table.variable_names.size())
    throw std::invalid_argument("evaluation table: one unit per variable expected");
  std::size_t row_size = 0;
  const auto fields = layout(table.variable_names, &row_size);
  const H5::CompType type = compound_type(fields, row_size);
  const std::size_t n = table.records.size();
  std::vector<unsigned char> buf(std::max<std::size_t>(n, 1) * row_size, 0);
  std::vector<std::string> status(n);
  for (std::size_t r = 0; r < n; ++r) {
    const EvaluationRecord& rec = table.records[r];
    if (rec.x.size() != table.variable_names.size())
      throw std::invalid_argument("evaluation table: row " + std::to_string(r) + " has " +
                                  std::to_string(rec.x.size()) + " variables, expected " +
                                  std::to_string(table.variable_names.size()));
    status[r] = rec.ok ? "ok" : "failed";
    unsigned char* row = buf.data() + r * row_size;
    std::size_t var = 0;
    for (const auto& f : fields) {
      unsigned char* p = row + f.offset;
      auto put_u64 = [p](std::uint64_t v) { std::memcpy(p, &v, 8); };
      auto put_f64 = [p](double v) { std::memcpy(p, &v, 8); };
      auto put_str = [p](const std::string& s) {
        const char* c = s.c_str();
        std::memcpy(p, &c, 8);
      };
      if (f.name == "index")
        put_u64(rec.index);
      else if (f.name == "phase")
        put_str(rec.phase);
      else if (f.name == "fidelity")
        put_str(rec.fidelity);
      else if (f.name == "seed")
        put_u64(rec.seed);
      else if (f.name == "status")
        put_str(status[r]);
      else if (f.name == "pore_volume_ratio")
        put_f64(rec.pore_volume_ratio);
      else if (f.name == "placed_fraction")
        put_f64(rec.placed_fraction);
      else if (f.name == "pore_score")
        put_f64(rec.pore_score);
      else if (f.name == "objective")
        put_f64(rec.objective);
      else if (f.name == "wall_time_s")
        put_f64(rec.wall_time_s);
      else if (f.name == "diagnostic")
        put_str(rec.diagnostic);
      else if (f.name == "summary_json")
        put_str(rec.summary_json);
      else
        put_f64(rec.x[var++]);
    }
  }
  const hsize_t dims[1] = {n};
  H5::DataSet ds = parent.createDataSet("evaluations", type, H5::DataSpace(1, dims));
  if (n > 0) ds.write(buf.data(), type);

  std::map<std::string, std::string> units = {{"index", ""},
                                              {"phase", ""},
                                              {"fidelity", ""},
                                              {"seed", ""},
                                              {"status", ""},
                                              {"pore_volume_ratio", "1"},
                                              {"placed_fraction", "1"},
                                              {"pore_score", "1"},
                                              {"objective", "1"},
                                              {"wall_time_s", "s"},
                                              {"diagnostic", ""},
                                              {"summary_json", ""}};
  for (std::size_t i = 0; i < table.variable_names.size(); ++i)
    units[table.variable_names[i]] = table.variable_units[i];
  write_string_attribute(ds, "units", nlohmann::json(units).dump());
  write_string_attribute(ds, "variables", nlohmann::json(table.variable_names).dump());
}

EvaluationTable read_evaluation_table(const H5::Group& parent) {
  H5::DataSet ds = parent.openDataSet("evaluations");
  EvaluationTable table;
  table.variable_names =
      nlohmann::json::parse(read_string_attribute(ds, "variables")).get<std::vector<std::string>>();
  const auto units = nlohmann::json::parse(read_string_attribute(ds, "units"));
  for (const auto& v : table.variable_names) table.variable_units.push_back(units.at(v));

  std::size_t row_size = 0;
  const auto fields = layout(table.variable_names, &row_size);
  // Tables written before the pore score existed have no such column: read the others.
  const H5::CompType file_type = ds.getCompType();
  bool has_score = false;
  for (int m = 0; m < file_type.getNmembers(); ++m)
    has_score = has_score || file_type.getMemberName(static_cast<unsigned>(m)) == "pore_score";
  std::vector<Field> present;
  for (const auto& f : fields)
    if (has_score || f.name != "pore_score") present.push_back(f);
  // Numbers through HDF5's conversion; strings read by fracopt from their checked heap
  // references (h5::read_string_member), never by HDF5's vlen conversion.
  std::vector<Field> numbers;
  std::map<std::string, std::vector<std::string>> strings;
  for (const auto& f : present)
    if (f.kind != Kind::kStr) numbers.push_back(f);
  const H5::CompType type = compound_type(numbers, row_size);
  H5::DataSpace space = ds.getSpace();
  hsize_t dims[1] = {0};
  space.getSimpleExtentDims(dims);
  const std::size_t n = dims[0];
  if (n == 0) return table;
  for (const auto& f : present)
    if (f.kind == Kind::kStr) {
      strings[f.name] = h5::read_string_member(ds, f.name, "evaluations/" + f.name);
      if (strings[f.name].size() != n)
        throw H5::DataSetIException("evaluations/" + f.name, "not one string per row");
    }
  std::vector<unsigned char> buf(n * row_size, 0);
  ds.read(buf.data(), type);
  for (std::size_t r = 0; r < n; ++r) {
    const unsigned char* row = buf.data() + r * row_size;
    EvaluationRecord rec;
    for (const auto& f : fields) {
      const unsigned char* p = row + f.offset;
      std::uint64_t u = 0;
      double d = 0;
      std::memcpy(&u, p, 8);
      std::memcpy(&d, p, 8);
      const auto column = strings.find(f.name);
      const std::string s = column != strings.end() ? column->second[r] : "";
      if (f.name == "index")
        rec.index = u;
      else if (f.name == "phase")
        rec.phase = s;
      else if (f.name == "fidelity")
        rec.fidelity = s;
      else if (f.name == "seed")
        rec.seed = u;
      else if (f.name == "status")
        rec.ok = s == "ok";
      else if (f.name == "pore_volume_ratio")
        rec.pore_volume_ratio = d;
      else if (f.name == "placed_fraction")
        rec.placed_fraction = d;
      else if (f.name == "pore_score")
        rec.pore_score = has_score ? d : std::numeric_limits<double>::quiet_NaN();
      else if (f.name == "objective")
        rec.objective = d;
      else if (f.name == "wall_time_s")
        rec.wall_time_s = d;
      else if (f.name == "diagnostic")
        rec.diagnostic = s;
      else if (f.name == "summary_json")
        rec.summary_json = s;
      else
        rec.x.push_back(d);
    }
    table.records.push_back(std::move(rec));
  }
  return table;
}

void write_optimum(H5::Group& parent, const nlohmann::json& optimum) {
  H5::Group g = parent.createGroup("optimum");
  write_string_attribute(g, "json", optimum.dump());
}

nlohmann::json read_optimum(const H5::Group& parent) {
  return nlohmann::json::parse(read_string_attribute(parent.openGroup("optimum"), "json"));
}

void write_optimization_results(const std::string& path, const EvaluationTable& table,
                                const nlohmann::json& optimum,
                                const std::function<void(H5::H5File&)>& also_write) {
  const std::string tmp = path + ".tmp";
  {
    H5::H5File file = create_hdf5_file(tmp);
    write_evaluation_table(file, table);
    write_optimum(file, optimum);
    if (also_write) also_write(file);
  }
  std::filesystem::rename(tmp, path);
}

}  // namespace fracopt::io
