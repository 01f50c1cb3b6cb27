#include "fracopt/io/evaluation_record.hpp"

#include <cmath>
#include <limits>

namespace fracopt::io {
namespace {

// JSON has no NaN: a failed evaluation's measurements are stored as null and read back as NaN.
nlohmann::json number_or_null(double v) {
  return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr);
}

double number_or_nan(const nlohmann::json& j) {
  return j.is_null() ? std::numeric_limits<double>::quiet_NaN() : j.get<double>();
}

}  // namespace

nlohmann::json to_json(const EvaluationRecord& r) {
  nlohmann::json x = nlohmann::json::array();
  for (double v : r.x) x.push_back(v);
  return {{"index", r.index},
          {"phase", r.phase},
          {"x", x},
          {"fidelity", r.fidelity},
          {"seed", r.seed},
          {"status", r.ok ? "ok" : "failed"},
          {"pore_volume_ratio", number_or_null(r.pore_volume_ratio)},
          {"placed_fraction", number_or_null(r.placed_fraction)},
          {"pore_score", number_or_null(r.pore_score)},
          {"objective", number_or_null(r.objective)},
          {"wall_time_s", number_or_null(r.wall_time_s)},
          {"diagnostic", r.diagnostic},
          {"summary_json", r.summary_json}};
}

EvaluationRecord evaluation_record_from_json(const nlohmann::json& j) {
  EvaluationRecord r;
  r.index = j.at("index").get<std::uint64_t>();
  r.phase = j.at("phase").get<std::string>();
  r.x = j.at("x").get<std::vector<double>>();
  r.fidelity = j.at("fidelity").get<std::string>();
  r.seed = j.at("seed").get<std::uint64_t>();
  r.ok = j.at("status").get<std::string>() == "ok";
  r.pore_volume_ratio = number_or_nan(j.at("pore_volume_ratio"));
  r.placed_fraction = number_or_nan(j.at("placed_fraction"));
  // Journals written before the pore score existed have none.
  r.pore_score = j.contains("pore_score") ? number_or_nan(j.at("pore_score"))
                                          : std::numeric_limits<double>::quiet_NaN();
  r.objective = number_or_nan(j.at("objective"));
  r.wall_time_s = number_or_nan(j.at("wall_time_s"));
  r.diagnostic = j.at("diagnostic").get<std::string>();
  r.summary_json = j.at("summary_json").get<std::string>();
  return r;
}

}  // namespace fracopt::io
