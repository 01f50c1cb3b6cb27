#include "fracopt/optimize/run_summary.hpp"

#include <cstdio>
#include <sstream>

namespace fracopt::optimize {
namespace {

nlohmann::json named(const std::vector<Variable>& vars, const std::vector<double>& x) {
  nlohmann::json j = nlohmann::json::object();
  for (std::size_t i = 0; i < vars.size() && i < x.size(); ++i) j[vars[i].name] = x[i];
  return j;
}

}  // namespace

const io::EvaluationRecord* RunSummary::optimum_record() const {
  for (const auto& r : records) {
    if (r.ok && r.fidelity == best_fidelity && r.x == best_x && !r.summary_json.empty()) return &r;
  }
  return nullptr;
}

std::string RunSummary::brief_report() const {
  std::ostringstream o;
  o << "algorithm " << algorithm << ": " << termination << " [" << nlopt_result << "]\n";
  o << "evaluations: " << evaluations_new << " new, " << evaluations_from_journal
    << " from the journal, " << evaluations_failed << " failed, " << cache_hits
    << " cache hits; wall time " << wall_time_s << " s\n";
  if (!completed) {
    o << "no confirmed optimum (run incomplete; --resume continues it)\n";
    return o.str();
  }
  o << "optimum (" << best_fidelity << ", " << best_replicas << " replicas"
    << (best_feasible ? "" : ", INFEASIBLE") << "): " << objective << ' ' << best_value << " +- "
    << best_std_dev << " (std-dev) at";
  for (std::size_t i = 0; i < variables.size() && i < best_x.size(); ++i)
    o << ' ' << variables[i].name << '=' << best_x[i];
  o << '\n';
  return o.str();
}

nlohmann::json RunSummary::to_json() const {
  nlohmann::json cands = nlohmann::json::array();
  for (const auto& c : confirmed) {
    cands.push_back({{"x", named(variables, c.x)},
                     {"fidelity", c.fidelity},
                     {"seeds", c.seeds},
                     {"values", c.values},
                     {"failed", c.failed},
                     {"mean", c.mean},
                     {"std_dev", c.std_dev},
                     {"placed_fraction_mean", c.placed_fraction_mean},
                     {"feasible", c.feasible},
                     {"screen_value", c.screen_value}});
  }
  nlohmann::json bounds = nlohmann::json::object();
  for (const auto& v : variables) bounds[v.name] = {v.lo, v.hi};
  nlohmann::json j = {
      {"schema", "fracopt.optimum/1"},
      {"completed", completed},
      {"algorithm", algorithm},
      {"termination", termination},
      {"nlopt_result", nlopt_result},
      {"failure_policy", failure_policy},
      {"bounds", bounds},
      {"x", named(variables, best_x)},
      {"pore_volume_ratio",
       {{"mean", best_value},
        {"std_dev", best_std_dev},
        {"replicas", best_replicas},
        {"fidelity", best_fidelity}}},
      {"feasible", best_feasible},
      {"candidates", cands},
      {"screen_best", {{"x", named(variables, screen_best_x)}, {"value", screen_best_value}}},
      {"evaluations",
       {{"new", evaluations_new},
        {"from_journal", evaluations_from_journal},
        {"failed", evaluations_failed},
        {"cache_hits", cache_hits},
        {"total", evaluations_new + evaluations_from_journal}}},
      {"wall_time_s", wall_time_s}};
  if (!tiers.empty()) {
    nlohmann::json t = nlohmann::json::array();
    for (const auto& u : tiers)
      t.push_back({{"fidelity", u.fidelity},
                   {"evaluations", u.evaluations},
                   {"relative_cost", u.relative_cost},
                   {"mean_wall_time_s", u.mean_wall_time_s}});
    j["tiers"] = t;
    j["screen_cost"] = screen_cost;
  }
  return j;
}

}  // namespace fracopt::optimize
