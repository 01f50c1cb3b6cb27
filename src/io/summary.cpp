#include "fracopt/io/summary.hpp"

#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/json_text.hpp"
#include "fracopt/io/atomic_file.hpp"

namespace fracopt::io {
namespace {

using ojson = nlohmann::ordered_json;
using json = nlohmann::ordered_json;

constexpr std::array<std::string_view, 4> kStageNames = {"softening", "height_growth",
                                                         "length_placement", "equilibrium"};

// The "timing" object's keys in order, each with its field.
constexpr std::array<std::pair<std::string_view, double TimingSummary::*>, 7> kTimingKeys = {{
    {"dem_neighbour_s", &TimingSummary::dem_neighbour_s},
    {"dem_forces_s", &TimingSummary::dem_forces_s},
    {"dem_other_s", &TimingSummary::dem_other_s},
    {"fluid_s", &TimingSummary::fluid_s},
    {"coupling_s", &TimingSummary::coupling_s},
    {"observers_s", &TimingSummary::observers_s},
    {"other_s", &TimingSummary::other_s},
}};

// The "objective" object's number keys in order, each with its field (samples and formulation
// are written after them).
constexpr std::array<std::pair<std::string_view, double ObjectiveSummary::*>, 10> kObjectiveKeys = {
    {
        {"pore_score", &ObjectiveSummary::pore_score},
        {"pore_volume_m3", &ObjectiveSummary::pore_volume_m3},
        {"reference_volume_m3", &ObjectiveSummary::reference_volume_m3},
        {"end_time_s", &ObjectiveSummary::end_time_s},
        {"window_start_s", &ObjectiveSummary::window_start_s},
        {"window_end_s", &ObjectiveSummary::window_end_s},
        {"pore_volume_ratio_mean", &ObjectiveSummary::pore_volume_ratio_mean},
        {"pore_volume_ratio_std", &ObjectiveSummary::pore_volume_ratio_std},
        {"pore_score_mean", &ObjectiveSummary::pore_score_mean},
        {"pore_score_std", &ObjectiveSummary::pore_score_std},
    }};

bool is_stage_name(std::string_view name) {
  for (const auto s : kStageNames)
    if (s == name) return true;
  return false;
}

double finite(double v, const char* what) {
  if (!std::isfinite(v))
    throw std::invalid_argument(std::string("summary: ") + what + " is not finite");
  return v;
}

ojson optional_number(const std::optional<double>& v, const char* what) {
  return v ? ojson(finite(*v, what)) : ojson(nullptr);
}

// Collects every problem of a summary being read, each with its JSON pointer.
class Checker {
 public:
  explicit Checker(std::string source) : source_(std::move(source)) {}
  void error(const std::string& pointer, const std::string& what) {
    errors_.push_back(source_ + ": " + (pointer.empty() ? "/" : pointer) + ": " + what);
  }
  bool ok() const { return errors_.empty(); }
  [[noreturn]] void raise() { throw InputError(errors_); }

  // An object with exactly these keys; reports missing and unknown ones, and says whether every
  // key is there to be read.
  bool object(const json& j, const std::string& ptr, std::initializer_list<std::string_view> keys) {
    if (!j.is_object()) {
      error(ptr, std::string("expected an object, found ") + j.type_name());
      return false;
    }
    bool complete = true;
    for (const auto k : keys)
      if (!j.contains(std::string(k))) {
        error(ptr + "/" + std::string(k), "missing");
        complete = false;
      }
    for (const auto& [k, v] : j.items()) {
      bool known = false;
      for (const auto want : keys) known = known || want == k;
      if (!known) error(ptr + "/" + k, "unknown key");
    }
    return complete;
  }
  double number(const json& j, const std::string& ptr) {
    if (!j.is_number()) {
      error(ptr, std::string("expected a number, found ") + j.type_name());
      return 0.0;
    }
    return j.get<double>();
  }
  std::optional<double> number_or_null(const json& j, const std::string& ptr) {
    if (j.is_null()) return std::nullopt;
    return number(j, ptr);
  }
  std::uint64_t count(const json& j, const std::string& ptr) {
    if (!j.is_number_unsigned() && !(j.is_number_integer() && j.get<std::int64_t>() >= 0)) {
      error(ptr, std::string("expected a non-negative integer, found ") + j.dump());
      return 0;
    }
    return j.get<std::uint64_t>();
  }
  std::string string(const json& j, const std::string& ptr) {
    if (!j.is_string()) {
      error(ptr, std::string("expected a string, found ") + j.type_name());
      return {};
    }
    return j.get<std::string>();
  }
  std::vector<double> numbers(const json& j, const std::string& ptr) {
    std::vector<double> out;
    if (!j.is_array()) {
      error(ptr, std::string("expected an array, found ") + j.type_name());
      return out;
    }
    for (std::size_t i = 0; i < j.size(); ++i)
      out.push_back(number(j[i], ptr + "/" + std::to_string(i)));
    return out;
  }

 private:
  std::string source_;
  std::vector<std::string> errors_;
};

}  // namespace

std::string_view to_string(RunStatus status) {
  switch (status) {
    case RunStatus::kOk:
      return "ok";
    case RunStatus::kFailed:
      return "failed";
    case RunStatus::kInterrupted:
      return "interrupted";
  }
  return "failed";
}

nlohmann::ordered_json to_json(const Summary& s) {
  if (s.bank.columns_x_m.size() != s.bank.height_m.size())
    throw std::invalid_argument("summary: bank columns_x_m and height_m differ in length");
  if (!s.fidelity.is_object() || !s.fidelity.contains("preset") ||
      !s.fidelity["preset"].is_string())
    throw std::invalid_argument("summary: fidelity must be an object with a string \"preset\"");
  ojson bank;
  bank["left_m"] = optional_number(s.bank.left_m, "bank.left_m");
  bank["right_m"] = optional_number(s.bank.right_m, "bank.right_m");
  bank["equilibrium_height_m"] =
      optional_number(s.bank.equilibrium_height_m, "bank.equilibrium_height_m");
  bank["volume_m3"] = finite(s.bank.volume_m3, "bank.volume_m3");
  bank["particle_volume_m3"] = finite(s.bank.particle_volume_m3, "bank.particle_volume_m3");
  bank["columns_x_m"] = ojson::array();
  for (double x : s.bank.columns_x_m) bank["columns_x_m"].push_back(finite(x, "bank.columns_x_m"));
  bank["height_m"] = ojson::array();
  for (double h : s.bank.height_m) bank["height_m"].push_back(finite(h, "bank.height_m"));

  ojson stages = ojson::array();
  for (const auto& st : s.stages) {
    if (!is_stage_name(st.name))
      throw std::invalid_argument("summary: unknown stage name " + st.name);
    stages.push_back({{"name", st.name}, {"start_s", finite(st.start_s, "stages.start_s")}});
  }
  ojson j;
  j["schema"] = kSummarySchema;
  j["design"] = s.design;
  j["status"] = to_string(s.status);
  j["pore_volume_ratio"] = finite(s.pore_volume_ratio, "pore_volume_ratio");
  j["bank"] = std::move(bank);
  j["particles"] = {{"injected", s.particles.injected},
                    {"settled", s.particles.settled},
                    {"exited", s.particles.exited},
                    {"in_flight", s.particles.in_flight},
                    {"clusters", s.particles.clusters}};
  j["stages"] = std::move(stages);
  j["fidelity"] = s.fidelity;
  j["wall_time_s"] = finite(s.wall_time_s, "wall_time_s");
  j["steps"] = {{"dem", s.steps.dem}, {"cfd", s.steps.cfd}};
  j["diagnostics"] = s.diagnostics;
  if (s.objective) {
    const ObjectiveSummary& o = *s.objective;
    if (!o.formulation.is_object() || !o.formulation.contains("outline") ||
        !o.formulation["outline"].is_string())
      throw std::invalid_argument(
          "summary: objective.formulation must be an object with a string \"outline\"");
    ojson obj;
    for (const auto& [key, field] : kObjectiveKeys)
      obj[std::string(key)] = finite(o.*field, "objective");
    obj["samples"] = o.samples;
    obj["formulation"] = o.formulation;
    j["objective"] = std::move(obj);
  }
  if (s.timing) {
    ojson t;
    for (const auto& [key, field] : kTimingKeys) {
      const double v = finite((*s.timing).*field, "timing");
      if (v < 0.0) throw std::invalid_argument("summary: timing." + std::string(key) + " < 0");
      t[std::string(key)] = v;
    }
    j["timing"] = std::move(t);
  }
  return j;
}

Summary summary_from_json(const nlohmann::ordered_json& j, const std::string& source) {
  Checker c(source);
  Summary s;
  if (!j.is_object()) {
    c.error("", std::string("expected a summary object, found ") + j.type_name());
    c.raise();
  }
  if (!j.contains("schema") || !j["schema"].is_string()) {
    c.error("/schema", "missing: not a fracopt summary");
    c.raise();
  }
  if (j["schema"] != kSummarySchema) {
    c.error("/schema", "this fracopt reads " + std::string(kSummarySchema) + ", the file is " +
                           j["schema"].get<std::string>());
    c.raise();
  }
  // "timing" is optional: checked on its own below, and skipped here by a copy without it.
  // Copied key by key, not erased: ordered_json::erase of a key before others shifts them
  // without fixing their parent pointers (nlohmann 3.11 with JSON_DIAGNOSTICS), which trips its
  // assertions in a debug build when a file puts "timing" anywhere but last.
  json required = json::object();
  for (const auto& [key, value] : j.items())
    if (key != "timing" && key != "objective") required[key] = value;
  c.object(required, "",
           {"schema", "design", "status", "pore_volume_ratio", "bank", "particles", "stages",
            "fidelity", "wall_time_s", "steps", "diagnostics"});
  if (!c.ok()) c.raise();
  s.design = c.string(j["design"], "/design");
  const auto status = c.string(j["status"], "/status");
  if (status == "ok")
    s.status = RunStatus::kOk;
  else if (status == "failed")
    s.status = RunStatus::kFailed;
  else if (status == "interrupted")
    s.status = RunStatus::kInterrupted;
  else
    c.error("/status", "must be \"ok\", \"failed\" or \"interrupted\", got \"" + status + "\"");
  s.pore_volume_ratio = c.number(j["pore_volume_ratio"], "/pore_volume_ratio");

  const json& b = j["bank"];
  if (c.object(b, "/bank",
               {"left_m", "right_m", "equilibrium_height_m", "volume_m3", "particle_volume_m3",
                "columns_x_m", "height_m"})) {
    s.bank.left_m = c.number_or_null(b["left_m"], "/bank/left_m");
    s.bank.right_m = c.number_or_null(b["right_m"], "/bank/right_m");
    s.bank.equilibrium_height_m =
        c.number_or_null(b["equilibrium_height_m"], "/bank/equilibrium_height_m");
    s.bank.volume_m3 = c.number(b["volume_m3"], "/bank/volume_m3");
    s.bank.particle_volume_m3 = c.number(b["particle_volume_m3"], "/bank/particle_volume_m3");
    s.bank.columns_x_m = c.numbers(b["columns_x_m"], "/bank/columns_x_m");
    s.bank.height_m = c.numbers(b["height_m"], "/bank/height_m");
    if (s.bank.columns_x_m.size() != s.bank.height_m.size())
      c.error("/bank/height_m", "must have as many entries as columns_x_m");
  }
  const json& p = j["particles"];
  if (c.object(p, "/particles", {"injected", "settled", "exited", "in_flight", "clusters"})) {
    s.particles.injected = c.count(p["injected"], "/particles/injected");
    s.particles.settled = c.count(p["settled"], "/particles/settled");
    s.particles.exited = c.count(p["exited"], "/particles/exited");
    s.particles.in_flight = c.count(p["in_flight"], "/particles/in_flight");
    s.particles.clusters = c.count(p["clusters"], "/particles/clusters");
  }
  const json& st = j["stages"];
  if (!st.is_array()) {
    c.error("/stages", std::string("expected an array, found ") + st.type_name());
  } else {
    for (std::size_t i = 0; i < st.size(); ++i) {
      const std::string ptr = "/stages/" + std::to_string(i);
      if (!c.object(st[i], ptr, {"name", "start_s"})) continue;
      StageEntry e{c.string(st[i]["name"], ptr + "/name"),
                   c.number(st[i]["start_s"], ptr + "/start_s")};
      if (!e.name.empty() && !is_stage_name(e.name))
        c.error(ptr + "/name",
                "must be softening, height_growth, length_placement or equilibrium, got \"" +
                    e.name + "\"");
      s.stages.push_back(std::move(e));
    }
  }
  const json& f = j["fidelity"];
  if (!f.is_object() || !f.contains("preset") || !f["preset"].is_string())
    c.error("/fidelity", "expected an object with a string \"preset\"");
  else
    s.fidelity = f;
  s.wall_time_s = c.number(j["wall_time_s"], "/wall_time_s");
  const json& steps = j["steps"];
  if (c.object(steps, "/steps", {"dem", "cfd"})) {
    s.steps.dem = c.count(steps["dem"], "/steps/dem");
    s.steps.cfd = c.count(steps["cfd"], "/steps/cfd");
  }
  const json& d = j["diagnostics"];
  if (!d.is_array()) {
    c.error("/diagnostics", std::string("expected an array, found ") + d.type_name());
  } else {
    for (std::size_t i = 0; i < d.size(); ++i)
      s.diagnostics.push_back(c.string(d[i], "/diagnostics/" + std::to_string(i)));
  }
  if (j.contains("objective")) {
    const json& o = j["objective"];
    bool complete = o.is_object();
    if (!complete) c.error("/objective", std::string("expected an object, found ") + o.type_name());
    if (complete) {
      for (const auto& [key, field] : kObjectiveKeys)
        if (!o.contains(std::string(key))) {
          c.error("/objective/" + std::string(key), "missing");
          complete = false;
        }
      for (const char* key : {"samples", "formulation"})
        if (!o.contains(key)) {
          c.error(std::string("/objective/") + key, "missing");
          complete = false;
        }
      for (const auto& [key, value] : o.items()) {
        bool known = key == "samples" || key == "formulation";
        for (const auto& [want, field] : kObjectiveKeys) known = known || want == key;
        if (!known) c.error("/objective/" + key, "unknown key");
      }
    }
    if (complete) {
      ObjectiveSummary os;
      for (const auto& [key, field] : kObjectiveKeys)
        os.*field = c.number(o[std::string(key)], "/objective/" + std::string(key));
      os.samples = c.count(o["samples"], "/objective/samples");
      const json& f = o["formulation"];
      if (!f.is_object() || !f.contains("outline") || !f["outline"].is_string())
        c.error("/objective/formulation", "expected an object with a string \"outline\"");
      else
        os.formulation = f;
      s.objective = os;
    }
  }
  if (j.contains("timing")) {
    const json& t = j["timing"];
    static_assert(kTimingKeys.size() == 7);
    if (c.object(
            t, "/timing",
            {kTimingKeys[0].first, kTimingKeys[1].first, kTimingKeys[2].first, kTimingKeys[3].first,
             kTimingKeys[4].first, kTimingKeys[5].first, kTimingKeys[6].first})) {
      TimingSummary ts;
      for (const auto& [key, field] : kTimingKeys) {
        const std::string ptr = "/timing/" + std::string(key);
        ts.*field = c.number(t[std::string(key)], ptr);
        if (ts.*field < 0.0) c.error(ptr, "must be non-negative");
      }
      s.timing = ts;
    }
  }
  if (!c.ok()) c.raise();
  return s;
}

void write_summary_file(const std::filesystem::path& path, const Summary& summary) {
  write_text_atomically(path, to_json(summary).dump(2) + "\n");
}

Summary read_summary_file(const std::filesystem::path& path) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw InputError(path.string() + ": is a directory, expected a summary JSON file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path.string() + ": cannot open the summary file");
  std::stringstream text;
  text << in.rdbuf();
  if (in.bad()) throw InputError(path.string() + ": cannot read the summary file (I/O error)");
  return summary_from_json(design::parse_ordered_json_text(text.str(), path.string()),
                           path.string());
}

}  // namespace fracopt::io
