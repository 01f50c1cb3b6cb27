#include "fracopt/optimize/optimizer.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/evaluation_table.hpp"

#include "searches.hpp"

namespace fracopt::optimize {
namespace {

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double d2 = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d2 += (a[i] - b[i]) * (a[i] - b[i]);
  return std::sqrt(d2);
}

std::vector<detail::Candidate> distinct_best(const std::vector<detail::Candidate>& ranking, int k,
                                             double separation) {
  std::vector<detail::Candidate> out;
  for (const auto& c : ranking) {
    if (static_cast<int>(out.size()) >= k) break;
    bool far = true;
    for (const auto& o : out) far = far && distance(o.u, c.u) >= separation;
    if (far) out.push_back(c);
  }
  return out;
}

ConfirmedPoint confirm_one(detail::EvaluationSession& s, const OptimizerOptions& o,
                           const std::vector<double>& x, const std::string& fidelity,
                           double screen_value) {
  ConfirmedPoint c;
  c.x = x;
  c.fidelity = fidelity;
  c.seeds = s.seeds(x, o.confirm_replicas, 0);
  c.screen_value = screen_value;
  const detail::PointValue v = s.confirm(x, fidelity, c.seeds);
  c.mean = v.objective;
  c.placed_fraction_mean = v.placed_fraction;
  c.feasible = v.feasible;
  double ss = 0;
  for (const auto* r : v.replicas) {
    c.values.push_back(r->objective);
    if (!r->ok) ++c.failed;
    ss += (r->objective - c.mean) * (r->objective - c.mean);
  }
  const auto n = static_cast<double>(c.values.size());
  c.std_dev = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  return c;
}

void rank(std::vector<ConfirmedPoint>* pts) {
  std::stable_sort(pts->begin(), pts->end(), [](const ConfirmedPoint& a, const ConfirmedPoint& b) {
    if (a.feasible != b.feasible) return a.feasible;
    return a.mean > b.mean;
  });
}

std::string failure_policy(const OptimizerOptions& o) {
  return "a failed evaluation (status failed, non-finite result, or an exception from the "
         "evaluator) is recorded with its diagnostic and scored min(" +
         std::to_string(o.failure_value) + ", worst_ok - " + std::to_string(o.failure_margin) +
         " * (best_ok - worst_ok)); the run goes on. StopRun from the evaluator ends the run, "
         "InputError propagates.";
}

}  // namespace

std::string journal_path_for(const std::string& results_path) {
  return results_path + ".journal";
}

Optimizer::Optimizer(std::vector<Variable> variables, OptimizerOptions options)
    : variables_(std::move(variables)), options_(std::move(options)) {
  std::vector<std::string> problems;
  std::string e;
  if (!variables_are_valid(variables_, &e)) problems.push_back(e);
  if (!options_.is_valid(&e)) problems.push_back(e);
  if (!options_.initial_point.empty()) {
    if (options_.initial_point.size() != variables_.size()) {
      problems.push_back("initial_point: one value per variable expected, got " +
                         std::to_string(options_.initial_point.size()));
    } else {
      for (std::size_t i = 0; i < variables_.size(); ++i) {
        const double v = options_.initial_point[i];
        if (v < variables_[i].lo || v > variables_[i].hi)
          problems.push_back("initial_point[" + std::to_string(i) + "] (" + variables_[i].name +
                             "): must lie in [" + std::to_string(variables_[i].lo) + ", " +
                             std::to_string(variables_[i].hi) + "], got " + std::to_string(v));
      }
    }
  }
  if (!problems.empty()) throw InputError(problems);
}

RunSummary Optimizer::run(const Evaluator& evaluate, const RunFiles& files,
                          const std::function<void(const Progress&)>& progress) const {
  return run_with(evaluate, nullptr, files, progress);
}

RunSummary Optimizer::run(EvaluationPool& pool, const RunFiles& files,
                          const std::function<void(const Progress&)>& progress) const {
  const Evaluator one = [&pool](const EvaluationRequest& req) {
    return pool.evaluate({req}, {}).front();
  };
  return run_with(one, &pool, files, progress);
}

RunSummary Optimizer::run_with(const Evaluator& evaluate, EvaluationPool* pool,
                               const RunFiles& files,
                               const std::function<void(const Progress&)>& progress) const {
  const auto t0 = std::chrono::steady_clock::now();
  const Algorithm algorithm = resolve_algorithm(options_);
  RunSummary sum;
  sum.algorithm = to_string(algorithm);
  sum.objective = std::string(to_string(options_.objective.metric));
  sum.variables = variables_;
  sum.failure_policy = failure_policy(options_);
  detail::EvaluationSession s(variables_, options_, evaluate, files, progress);
  s.use_pool(pool);
  try {
    const detail::SearchOutcome out =
        algorithm == Algorithm::kSurrogate       ? detail::run_surrogate_search(s, options_)
        : algorithm == Algorithm::kMultiFidelity ? detail::run_multi_fidelity_search(s, options_)
                                                 : detail::run_nlopt_search(s, algorithm, options_);
    sum.termination = out.termination;
    sum.nlopt_result = out.nlopt_result;
    if (!out.ranking.empty()) {
      sum.screen_best_x = s.to_model(out.ranking.front().u);
      sum.screen_best_value = out.ranking.front().value;
    }
    // The ladder: each level re-evaluates the best distinct candidates of the one before with
    // replicas; one level means confirmation at the screening fidelity with more seeds.
    std::vector<std::pair<std::vector<double>, double>> cands;
    for (const auto& c :
         distinct_best(out.ranking, options_.confirm_candidates, options_.candidate_separation))
      cands.emplace_back(s.to_model(c.u), c.value);
    const auto& ladder = options_.ladder;
    const std::size_t first = ladder.size() > 1 ? 1 : 0;
    for (std::size_t level = first; level < ladder.size() && !cands.empty(); ++level) {
      // The level's replicas are independent: one batch where evaluations run in parallel.
      std::vector<EvaluationRequest> batch;
      for (const auto& [x, v] : cands)
        for (auto seed : s.seeds(x, options_.confirm_replicas, 0))
          batch.push_back({x, ladder[level], seed});
      s.prefetch(batch, "confirm");
      std::vector<ConfirmedPoint> pts;
      for (const auto& [x, v] : cands) pts.push_back(confirm_one(s, options_, x, ladder[level], v));
      rank(&pts);
      cands.clear();
      for (const auto& p : pts) cands.emplace_back(p.x, p.mean);
      sum.confirmed = std::move(pts);
    }
    if (!sum.confirmed.empty()) {
      const ConfirmedPoint& b = sum.confirmed.front();
      sum.best_x = b.x;
      sum.best_value = b.mean;
      sum.best_std_dev = b.std_dev;
      sum.best_replicas = static_cast<int>(b.values.size());
      sum.best_fidelity = b.fidelity;
      sum.best_feasible = b.feasible;
    }
    sum.completed = true;
  } catch (const StopRun& e) {
    sum.completed = false;
    sum.termination = std::string("stopped by the evaluator: ") + e.what();
    sum.nlopt_result = algorithm == Algorithm::kSurrogate || algorithm == Algorithm::kMultiFidelity
                           ? "n/a"
                           : "FORCED_STOP";
  }
  s.fill_counts(&sum);
  sum.records = s.records();
  sum.trace = s.take_trace();
  sum.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return sum;
}

void write_results(const std::string& results_path, const RunSummary& summary,
                   const std::function<void(H5::H5File&)>& also_write) {
  io::EvaluationTable table;
  for (const auto& v : summary.variables) {
    table.variable_names.push_back(v.name);
    table.variable_units.push_back(variable_unit(v.name));
  }
  table.records = summary.records;
  io::write_optimization_results(results_path, table, summary.to_json(), also_write);
}

}  // namespace fracopt::optimize
