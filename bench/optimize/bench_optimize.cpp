// Evaluations to 1 % of the optimum, per algorithm and analytic test function, median over
// seeds: the table of docs/optimization.md. An algorithm "reaches" 1 % at the first screening
// evaluation from which the point it would report keeps a true (noise-free) value >= 0.99 of
// the maximum until the end of its budget. Usage: bench_optimize [seeds] [nlopt_budget]
// [surrogate_budget] [initial_points, 0 = auto] [one algorithm] [ei_xi]. Prints a Markdown
// table.
//
// `bench_optimize multi_fidelity [seeds] [budget] [dimension] [verbose|-] [stop_ei_noise]`:
// the two-tier function
// (test_functions.hpp), high-tier evaluations and total cost (units of one high-tier
// evaluation) until 1 % of the optimum, multi_fidelity (low tier at cost 0.1) against the
// single-tier surrogate on the high tier alone, median over seeds.
//
// `bench_optimize batch [seeds] [budget] [dimension]`: batch proposals (batch_size q = 1, 2, 4)
// of the surrogate (on the two-tier function's high tier alone) and of multi_fidelity, through
// a pool that counts its evaluate() calls: rounds (calls) and evaluations until 1 % of the
// optimum, median over seeds. The rounds are what wall time is on q ranks; the evaluations are
// what a batch wastes against one proposal at a time.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/test_functions.hpp"

namespace fo = fracopt::optimize;
namespace ft = fracopt::optimize::testing;

namespace {

// -1: not reached within the budget.
int evaluations_to_one_percent(const ft::TestFunction& f, const fo::RunSummary& s) {
  int reached = -1;
  for (const auto& t : s.trace) {
    if (f.true_value(t.x) >= 0.99 * f.optimum_value) {
      if (reached < 0) reached = t.evaluations;
    } else {
      reached = -1;
    }
  }
  return reached;
}

std::string median_cell(std::vector<int> v, int budget) {
  // Unreached runs sort last, as "more than the budget".
  for (int& x : v)
    if (x < 0) x = budget + 1;
  std::sort(v.begin(), v.end());
  const int m = v[v.size() / 2];
  const auto reached = std::count_if(v.begin(), v.end(), [budget](int x) { return x <= budget; });
  char buf[64];
  if (m > budget)
    std::snprintf(buf, sizeof buf, "> %d (%ld/%zu)", budget, static_cast<long>(reached), v.size());
  else
    std::snprintf(buf, sizeof buf, "%d (%ld/%zu)", m, static_cast<long>(reached), v.size());
  return buf;
}

// The trace point from which the reported point stays within 1 %: (high evaluations, cost);
// (-1, -1) when not reached.
std::pair<int, double> two_tier_reached(const ft::TwoTierFunction& f, const fo::RunSummary& s) {
  std::pair<int, double> reached{-1, -1.0};
  for (const auto& t : s.trace) {
    if (f.true_high(t.x) >= 0.99 * f.optimum_value) {
      if (reached.first < 0) reached = {t.high_evaluations, t.cost};
    } else {
      reached = {-1, -1.0};
    }
  }
  return reached;
}

std::string median_cost_cell(std::vector<double> v, int budget) {
  for (double& x : v)
    if (x < 0) x = budget + 1;
  std::sort(v.begin(), v.end());
  char buf[64];
  const double m = v[v.size() / 2];
  if (m > budget)
    std::snprintf(buf, sizeof buf, "> %d", budget);
  else
    std::snprintf(buf, sizeof buf, "%.1f", m);
  return buf;
}

// The searches the two-tier tables compare: the surrogate on the high tier alone, or the
// multi-fidelity search over both tiers at their costs; one confirmation of the best candidate.
fo::OptimizerOptions two_tier_options(const ft::TwoTierFunction& f, bool mf, int budget, int seed) {
  fo::OptimizerOptions o;
  o.algorithm = mf ? fo::Algorithm::kMultiFidelity : fo::Algorithm::kSurrogate;
  o.max_evaluations = budget;
  o.ladder = mf ? std::vector<std::string>{f.low_label, "high"} : std::vector<std::string>{"high"};
  if (mf) o.fidelity_costs = {f.cost_low, f.cost_high};
  o.confirm_candidates = 1;
  o.confirm_replicas = 1;
  o.seed = static_cast<std::uint64_t>(seed);
  return o;
}

int multi_fidelity_table(int seeds, int budget, int dimension, bool verbose, double stop) {
  const auto f = ft::make_two_tier_function(dimension);
  std::printf(
      "| method | high-tier evaluations to 1 %% | cost to 1 %% (high-tier units) | final cost | "
      "stopped by own rule | wall s / run |\n|---|---|---|---|---|---|\n");
  for (const bool mf : {false, true}) {
    std::vector<int> highs;
    std::vector<double> costs, finals;
    int own_stop = 0;
    double wall = 0;
    for (int seed = 1; seed <= seeds; ++seed) {
      fo::OptimizerOptions o = two_tier_options(f, mf, budget, seed);
      if (stop >= 0) o.stop_ei_noise = stop;
      const auto t0 = std::chrono::steady_clock::now();
      const auto s = fo::Optimizer(f.variables, o).run(ft::make_evaluator(f));
      wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
      const auto [h, c] = two_tier_reached(f, s);
      highs.push_back(h);
      costs.push_back(c);
      finals.push_back(s.trace.empty() ? 0.0 : s.trace.back().cost);
      own_stop += s.termination.find("expected improvement") != std::string::npos;
      if (verbose) {
        std::fprintf(stderr, "%s seed %d: %s; reached at %d high / cost %.1f; optimum true %.4f\n",
                     mf ? "multi_fidelity" : "surrogate", seed, s.termination.c_str(), h, c,
                     f.true_high(s.best_x));
        for (const auto& t : s.trace)
          std::fprintf(stderr, "  %d evaluations, %d high, cost %.1f: true %.4f\n", t.evaluations,
                       t.high_evaluations, t.cost, f.true_high(t.x));
      }
    }
    std::printf("| %s | %s | %s | %s | %d/%d | %.2f |\n",
                mf ? "multi_fidelity (low cost 0.1)" : "surrogate (high tier only)",
                median_cell(highs, budget).c_str(), median_cost_cell(costs, budget).c_str(),
                median_cost_cell(finals, budget).c_str(), own_stop, seeds, wall / seeds);
    std::fflush(stdout);
  }
  std::printf(
      "\ntwo-tier function, %d variables, sigma_high %.3g, sigma_low %.3g, rho %.2g; median over "
      "%d seeds (runs reaching / runs); budget %d high-tier evaluations' cost\n",
      dimension, f.sigma_high, f.sigma_low, f.rho, seeds, budget);
  return 0;
}

// Evaluates each batch in request order and remembers which call (1-based) evaluated what.
class CountingPool final : public fo::EvaluationPool {
 public:
  explicit CountingPool(fo::Evaluator e) : evaluate_(std::move(e)) {}
  std::vector<fo::EvaluationResult> evaluate(const std::vector<fo::EvaluationRequest>& requests,
                                             const OnDone& on_done) override {
    ++calls;
    std::vector<fo::EvaluationResult> out(requests.size());
    for (std::size_t k = 0; k < requests.size(); ++k) {
      round_of.push_back({requests[k], calls});
      out[k] = fo::evaluate_guarded(evaluate_, requests[k]);
      if (on_done) on_done(k, out[k]);
    }
    return out;
  }
  // Four slots: enough to batch; the batches come from batch_size, not from here.
  int slots() const override { return 4; }
  int round(const fracopt::io::EvaluationRecord& r) const {
    for (const auto& [q, c] : round_of)
      if (q.x == r.x && q.fidelity == r.fidelity && q.seed == r.seed) return c;
    return 0;
  }
  int calls = 0;

 private:
  fo::Evaluator evaluate_;
  std::vector<std::pair<fo::EvaluationRequest, int>> round_of;
};

struct Reached {
  int rounds = -1, evaluations = -1;
};

// The trace point from which the reported point stays within 1 %: the pool calls that had run
// by then and the screening evaluations.
Reached batch_reached(const ft::TwoTierFunction& f, const fo::RunSummary& s,
                      const CountingPool& pool) {
  std::vector<int> rounds;
  for (const auto& r : s.records)
    if (r.phase == "screen") rounds.push_back(pool.round(r));
  Reached reached;
  for (const auto& t : s.trace) {
    if (f.true_high(t.x) >= 0.99 * f.optimum_value) {
      if (reached.rounds < 0 && t.evaluations > 0)
        reached = {*std::max_element(rounds.begin(), rounds.begin() + t.evaluations),
                   t.evaluations};
    } else {
      reached = {};
    }
  }
  return reached;
}

// Median with unreached runs (-1) counted as more than any: "n (reaching/runs)" or
// "not reached (reaching/runs)".
std::string reach_cell(std::vector<int> v) {
  const auto reached = std::count_if(v.begin(), v.end(), [](int x) { return x >= 0; });
  for (int& x : v)
    if (x < 0) x = std::numeric_limits<int>::max();
  std::sort(v.begin(), v.end());
  const int m = v[v.size() / 2];
  char buf[64];
  if (m == std::numeric_limits<int>::max())
    std::snprintf(buf, sizeof buf, "not reached (%ld/%zu)", static_cast<long>(reached), v.size());
  else
    std::snprintf(buf, sizeof buf, "%d (%ld/%zu)", m, static_cast<long>(reached), v.size());
  return buf;
}

int median(std::vector<int> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

int batch_table(int seeds, int budget, int dimension) {
  const auto f = ft::make_two_tier_function(dimension);
  std::printf(
      "| method | q | rounds to 1 %% | evaluations to 1 %% | rounds in all | screening "
      "evaluations | own stop | wall s / run |\n|---|---|---|---|---|---|---|---|\n");
  for (const bool mf : {false, true}) {
    for (const int q : {1, 2, 4}) {
      std::vector<int> rounds, evals, all_rounds, all_evals;
      int own_stop = 0;
      double wall = 0;
      for (int seed = 1; seed <= seeds; ++seed) {
        fo::OptimizerOptions o = two_tier_options(f, mf, budget, seed);
        o.batch_size = q;
        CountingPool pool(ft::make_evaluator(f));
        const auto t0 = std::chrono::steady_clock::now();
        const auto s = fo::Optimizer(f.variables, o).run(pool);
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        const Reached r = batch_reached(f, s, pool);
        rounds.push_back(r.rounds);
        evals.push_back(r.evaluations);
        int last = 0, n = 0;
        for (const auto& rec : s.records)
          if (rec.phase == "screen") last = std::max(last, pool.round(rec)), ++n;
        all_rounds.push_back(last);
        all_evals.push_back(n);
        own_stop += s.termination.find("expected improvement") != std::string::npos;
      }
      std::printf("| %s | %d | %s | %s | %d | %d | %d/%d | %.2f |\n",
                  mf ? "multi_fidelity (low cost 0.1)" : "surrogate (high tier only)", q,
                  reach_cell(rounds).c_str(), reach_cell(evals).c_str(), median(all_rounds),
                  median(all_evals), own_stop, seeds, wall / seeds);
      std::fflush(stdout);
    }
  }
  std::printf(
      "\ntwo-tier function, %d variables; median over %d seeds (runs reaching / runs); budget %d "
      "(multi_fidelity: high-tier evaluations' cost); rounds = pool evaluate() calls of the "
      "screening phase, the initial design included\n",
      dimension, seeds, budget);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc > 1 && std::string(argv[1]) == "batch")
    return batch_table(argc > 2 ? std::atoi(argv[2]) : 5, argc > 3 ? std::atoi(argv[3]) : 30,
                       argc > 4 ? std::atoi(argv[4]) : 2);
  if (argc > 1 && std::string(argv[1]) == "multi_fidelity")
    return multi_fidelity_table(
        argc > 2 ? std::atoi(argv[2]) : 5, argc > 3 ? std::atoi(argv[3]) : 60,
        argc > 4 ? std::atoi(argv[4]) : 4, argc > 5 && std::string(argv[5]) == "verbose",
        argc > 6 ? std::atof(argv[6]) : -1.0);
  const int seeds = argc > 1 ? std::atoi(argv[1]) : 5;
  const int nlopt_budget = argc > 2 ? std::atoi(argv[2]) : 3000;
  const int surrogate_budget = argc > 3 ? std::atoi(argv[3]) : 100;
  const int initial_points = argc > 4 ? std::atoi(argv[4]) : 0;
  const std::string only = argc > 5 ? argv[5] : "";  // run one algorithm
  const double ei_xi = argc > 6 ? std::atof(argv[6]) : fo::OptimizerOptions{}.ei_xi;
  const std::vector<fo::Algorithm> algorithms = {
      fo::Algorithm::kGnDirectL, fo::Algorithm::kGnCrs2Lm, fo::Algorithm::kGnIsres,
      fo::Algorithm::kGMlslLds,  fo::Algorithm::kLnBobyqa, fo::Algorithm::kLnCobyla,
      fo::Algorithm::kLnSbplx,   fo::Algorithm::kSurrogate};
  const std::vector<ft::TestFunctionKind> kinds = {ft::TestFunctionKind::kSmooth,
                                                   ft::TestFunctionKind::kMultimodal,
                                                   ft::TestFunctionKind::kNoisy};

  std::printf("| algorithm | smooth | multimodal | noisy (sigma 0.02) | wall s / run |\n");
  std::printf("|---|---|---|---|---|\n");
  for (auto a : algorithms) {
    if (!only.empty() && fo::to_string(a) != only) continue;
    const int budget = a == fo::Algorithm::kSurrogate ? surrogate_budget : nlopt_budget;
    std::string row = "| ";
    row.append(fo::to_string(a)).append(" |");
    double wall = 0;
    int runs = 0;
    for (auto k : kinds) {
      const auto f = ft::make_test_function(k);
      std::vector<int> n;
      for (int seed = 1; seed <= seeds; ++seed) {
        fo::OptimizerOptions o;
        o.algorithm = a;
        o.max_evaluations = budget;
        o.ladder = {"bench"};
        o.confirm_candidates = 1;
        o.confirm_replicas = 1;
        o.xtol_rel = 1e-8;
        o.seed = static_cast<std::uint64_t>(seed);
        o.initial_points = initial_points;
        o.ei_xi = ei_xi;
        // Local algorithms start from a seeded point, so seeds differ for them too.
        if (fo::is_local(a)) {
          o.initial_point.clear();
          for (std::size_t i = 0; i < f.variables.size(); ++i) {
            const double u = 0.2 + 0.6 * ((seed * (i + 3) * 7919) % 101) / 100.0;
            o.initial_point.push_back(f.variables[i].lo +
                                      u * (f.variables[i].hi - f.variables[i].lo));
          }
        }
        const auto t0 = std::chrono::steady_clock::now();
        const auto s = fo::Optimizer(f.variables, o).run(ft::make_evaluator(f));
        wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        ++runs;
        n.push_back(evaluations_to_one_percent(f, s));
      }
      row.append(" ").append(median_cell(n, budget)).append(" |");
    }
    std::printf("%s %.3f |\n", row.c_str(), wall / runs);
    std::fflush(stdout);
  }
  std::printf(
      "\nmedian evaluations to 1 %% of the optimum over %d seeds (runs reaching it / runs); "
      "budgets: NLopt %d, surrogate %d\n",
      seeds, nlopt_budget, surrogate_budget);
  return 0;
}
