#include "fracopt/io/fidelity_csv.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fracopt/design/errors.hpp"

namespace fracopt::io {

namespace {

// The knob columns of a row as fidelity_csv_line writes them: a row of the file is the same
// measurement as a variant only if these cells are equal, whatever fracopt version wrote the row.
std::string knob_cells(const sim::Fidelity& f) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%s,%g,%g,%g,%.4g,%s",
                std::string(design::to_string(f.preset)).c_str(), f.stiffness_scale,
                f.rayleigh_fraction, f.steps_per_contact, f.cfd_dt_s,
                std::string(design::to_string(f.fluid_model)).c_str());
  return buf;
}

// A knob's cell as fidelity_csv_line writes it (%g), for comparing a row's cell with a variant.
std::string knob_cell(double value) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%g", value);
  return buf;
}

// The sleeping cell of a row from before the column: off, but for the one variant that had it
// then, whose name said so.
const char* sleeping_before_the_column(const std::string& variant) {
  return variant == "reference+sleeping" ? "1" : "0";
}

std::optional<std::size_t> optional_column(const FidelityCsv& t, const std::string& name) {
  const auto it = std::find(t.header.begin(), t.header.end(), name);
  if (it == t.header.end()) return std::nullopt;
  return static_cast<std::size_t>(it - t.header.begin());
}

std::vector<std::string> split_csv_line(const std::string& line) {
  std::vector<std::string> out;
  std::stringstream ss(line);
  for (std::string cell; std::getline(ss, cell, ',');) out.push_back(cell);
  if (!line.empty() && line.back() == ',') out.emplace_back();
  return out;
}

}  // namespace

const char* const kFidelityCsvHeader =
    "variant,status,preset,stiffness_scale,dem_dt_s,rayleigh_fraction,steps_per_contact,cfd_dt_s,"
    "fluid_model,pore_volume_ratio,placed_fraction,exited_fraction,injected,settled,clusters,"
    "largest_cluster,abs_dC,abs_dplaced,abs_dexited,wall_time_s,speedup_vs_reference,seed,scene,"
    "adhesive_steps_per_contact,cpu_s,bank_height_m,baseline,sleeping,coarse_grain,contact_damping";

std::string fidelity_csv_line(const sim::FidelityMeasurement& m,
                              const sim::FidelityMeasurement* ref, const std::string& scene) {
  const auto d = [&](double a, double b) {
    return ref && ref->ok && m.ok ? std::fabs(a - b) : NAN;
  };
  const double dc = d(m.c, ref ? ref->c : 0.0);
  const double dp = d(m.placed, ref ? ref->placed : 0.0);
  const double de = d(m.exited_fraction, ref ? ref->exited_fraction : 0.0);
  const double speedup = ref && m.wall_s > 0 ? ref->wall_s / m.wall_s : NAN;
  const auto& f = m.variant.fidelity;
  char buf[1024];
  std::snprintf(
      buf, sizeof buf,
      "%s,%s,%s,%g,%.4g,%g,%g,%.4g,%s,%.6f,%.6f,%.6f,%llu,%llu,%zu,%zu,%.6g,%.6g,%.6g,"
      "%.2f,%.3g,%llu,%s,%g,%.2f,%.6g,%s,%d,%s,%s",
      m.variant.name.c_str(), m.ok ? "ok" : "failed",
      std::string(design::to_string(f.preset)).c_str(), f.stiffness_scale, m.dem_dt_s,
      f.rayleigh_fraction, f.steps_per_contact, f.cfd_dt_s,
      std::string(design::to_string(f.fluid_model)).c_str(), m.c, m.placed, m.exited_fraction,
      static_cast<unsigned long long>(m.injected), static_cast<unsigned long long>(m.settled),
      m.clusters, m.largest, dc, dp, de, m.wall_s, speedup, static_cast<unsigned long long>(m.seed),
      scene.c_str(), f.adhesive_steps_per_contact, m.cpu_s, m.bank_height_m,
      ref ? ref->variant.name.c_str() : "", f.sleeping ? 1 : 0, knob_cell(f.coarse_grain).c_str(),
      std::string(design::to_string(f.contact_damping)).c_str());
  return buf;
}

std::string fidelity_csv_text(const std::vector<std::string>& lines) {
  std::ostringstream csv;
  csv << kFidelityCsvHeader << '\n';
  for (const auto& line : lines) csv << line << '\n';
  return csv.str();
}

std::size_t FidelityCsv::column(const std::string& name) const {
  const auto it = std::find(header.begin(), header.end(), name);
  if (it == header.end())
    throw InputError(file.string() + ": line 1: expected a column named " + name);
  return static_cast<std::size_t>(it - header.begin());
}

double FidelityCsv::number(std::size_t row, std::size_t col) const {
  try {
    std::size_t used = 0;
    const double v = std::stod(rows[row][col], &used);
    if (used == rows[row][col].size()) return v;
  } catch (const std::logic_error&) {
  }
  throw InputError(file.string() + ": line " + std::to_string(row + 2) + ": column " + header[col] +
                   ": expected a number, found \"" + rows[row][col] + "\"");
}

FidelityCsv read_fidelity_csv(const std::filesystem::path& file) {
  std::ifstream in(file);
  if (!in) throw InputError(file.string() + ": cannot be read (run fracopt bench fidelity first)");
  FidelityCsv t;
  t.file = file;
  std::string line;
  std::getline(in, line);
  t.header = split_csv_line(line);
  for (int row = 2; std::getline(in, line); ++row) {
    if (line.empty()) continue;
    std::vector<std::string> cell = split_csv_line(line);
    if (cell.size() != t.header.size())
      throw InputError(file.string() + ": line " + std::to_string(row) + ": expected " +
                       std::to_string(t.header.size()) + " columns, found " +
                       std::to_string(cell.size()));
    t.rows.push_back(std::move(cell));
  }
  return t;
}

std::string scene_fingerprint(const std::string& design_path) {
  std::ifstream in(design_path, std::ios::binary);
  std::uint64_t h = 14695981039346656037ull;
  for (char ch; in.get(ch);) {
    h ^= static_cast<unsigned char>(ch);
    h *= 1099511628211ull;
  }
  char buf[32];
  std::snprintf(buf, sizeof buf, "fnv1a64:%016llx", static_cast<unsigned long long>(h));
  return buf;
}

std::optional<std::size_t> KeptRows::find(const sim::FidelityVariant& v, std::uint64_t seed) const {
  if (!present) return std::nullopt;
  const std::size_t c_name = csv.column("variant"), c_status = csv.column("status"),
                    c_seed = csv.column("seed"), c_preset = csv.column("preset");
  const std::string knobs = knob_cells(v.fidelity);
  const std::optional<std::size_t> c_adhesive = optional_column(csv, "adhesive_steps_per_contact");
  const std::optional<std::size_t> c_sleeping = optional_column(csv, "sleeping");
  const std::optional<std::size_t> c_coarse = optional_column(csv, "coarse_grain");
  const std::optional<std::size_t> c_damping = optional_column(csv, "contact_damping");
  for (std::size_t r = 0; r < csv.rows.size(); ++r) {
    const auto& cell = csv.rows[r];
    if (cell[c_name] != v.name || cell[c_status] != "ok") continue;
    if (csv.number(r, c_seed) != static_cast<double>(seed)) continue;
    // preset, stiffness_scale, dem_dt_s, rayleigh_fraction, steps_per_contact, cfd_dt_s,
    // fluid_model: everything but the measured step must be what this variant asks for.
    const std::string row_knobs = cell[c_preset] + "," + cell[c_preset + 1] + "," +
                                  cell[c_preset + 3] + "," + cell[c_preset + 4] + "," +
                                  cell[c_preset + 5] + "," + cell[c_preset + 6];
    if (row_knobs != knobs) continue;
    // Rows from before the adhesive step knob have no such column: they resolved the adhesive
    // contact with steps_per_contact, which is what 0 asks for.
    const std::string adhesive = c_adhesive ? cell[*c_adhesive] : "0";
    if (adhesive != knob_cell(v.fidelity.adhesive_steps_per_contact)) continue;
    // Rows from before coarse graining ran grains: k = 1.
    if ((c_coarse ? cell[*c_coarse] : "1") != knob_cell(v.fidelity.coarse_grain)) continue;
    // Rows from before the damping knob took the dashpot explicitly.
    if ((c_damping ? cell[*c_damping] : "explicit") !=
        design::to_string(v.fidelity.contact_damping))
      continue;
    const std::string sleeping =
        c_sleeping ? cell[*c_sleeping] : sleeping_before_the_column(cell[c_name]);
    if (sleeping == (v.fidelity.sleeping ? "1" : "0")) return r;
  }
  return std::nullopt;
}

sim::FidelityMeasurement KeptRows::measurement(std::size_t r, const sim::FidelityVariant& v,
                                               std::uint64_t seed) const {
  sim::FidelityMeasurement m;
  m.variant = v;
  m.seed = seed;
  m.ok = true;
  m.c = csv.number(r, csv.column("pore_volume_ratio"));
  m.placed = csv.number(r, csv.column("placed_fraction"));
  m.exited_fraction = csv.number(r, csv.column("exited_fraction"));
  m.wall_s = csv.number(r, csv.column("wall_time_s"));
  m.dem_dt_s = csv.number(r, csv.column("dem_dt_s"));
  m.cpu_s = NAN;
  m.bank_height_m = NAN;
  if (const auto c = optional_column(csv, "cpu_s")) m.cpu_s = csv.number(r, *c);
  if (const auto c = optional_column(csv, "bank_height_m")) m.bank_height_m = csv.number(r, *c);
  return m;
}

std::vector<std::string> KeptRows::lines() const {
  std::vector<std::string> out;
  if (!present) return out;
  const std::vector<std::string> header = split_csv_line(kFidelityCsvHeader);
  for (const auto& cell : csv.rows) {
    std::string line;
    for (std::size_t k = 0; k < header.size(); ++k) {
      const std::optional<std::size_t> c = optional_column(csv, header[k]);
      // A column the older file lacks: the adhesive step was steps_per_contact's (0), the
      // baseline was reference, sleeping was off but in the variant named for it, every
      // element was a grain (coarse_grain 1), the dashpot was explicit, the CPU time and bank
      // height were not recorded.
      const std::string value = c                                           ? cell[*c]
                                : header[k] == "adhesive_steps_per_contact" ? "0"
                                : header[k] == "baseline"                   ? "reference"
                                : header[k] == "coarse_grain"               ? "1"
                                : header[k] == "contact_damping"            ? "explicit"
                                : header[k] == "sleeping"
                                    ? sleeping_before_the_column(cell[csv.column("variant")])
                                    : "nan";
      line += (k ? "," : "") + value;
    }
    out.push_back(line);
  }
  return out;
}

KeptRows keep_rows(const std::filesystem::path& file, const std::string& scene) {
  KeptRows k;
  if (!std::filesystem::exists(file)) return k;
  k.csv = read_fidelity_csv(file);
  k.present = true;
  const std::size_t c_scene = k.csv.column("scene");
  for (std::size_t r = 0; r < k.csv.rows.size(); ++r)
    if (k.csv.rows[r][c_scene] != scene)
      throw InputError(file.string() + ": line " + std::to_string(r + 2) +
                       ": --append: the row was measured on another scene (" +
                       k.csv.rows[r][c_scene] + ", this design is " + scene +
                       "); use another --out");
  const char* knobs[] = {
      "preset",   "stiffness_scale", "dem_dt_s", "rayleigh_fraction", "steps_per_contact",
      "cfd_dt_s", "fluid_model"};
  const std::size_t c_preset = k.csv.column("preset");
  for (std::size_t i = 0; i < std::size(knobs); ++i)
    if (c_preset + i >= k.csv.header.size() || k.csv.header[c_preset + i] != knobs[i])
      throw InputError(file.string() +
                       ": line 1: expected the knob columns preset .. fluid_model "
                       "in the order fracopt bench fidelity writes them");
  return k;
}

std::vector<FidelityCsvPoint> ok_points(const FidelityCsv& t) {
  const std::size_t c_name = t.column("variant"), c_status = t.column("status"),
                    c_c = t.column("pore_volume_ratio"), c_dc = t.column("abs_dC"),
                    c_dx = t.column("abs_dexited"), c_dp = t.column("abs_dplaced"),
                    c_wall = t.column("wall_time_s"), c_seed = t.column("seed");
  std::vector<FidelityCsvPoint> out;
  for (std::size_t r = 0; r < t.rows.size(); ++r) {
    const auto& cell = t.rows[r];
    if (cell[c_status] != "ok") continue;
    FidelityCsvPoint p;
    p.variant = cell[c_name];
    p.seed = static_cast<std::uint64_t>(t.number(r, c_seed));
    p.wall_s = t.number(r, c_wall);
    p.abs_dc = t.number(r, c_dc);
    p.abs_dexited = t.number(r, c_dx);
    p.abs_dplaced = t.number(r, c_dp);
    // Only the reference's own C is read: it is the noise floor's.
    p.c = p.variant == "reference" ? t.number(r, c_c) : NAN;
    out.push_back(std::move(p));
  }
  return out;
}

}  // namespace fracopt::io
