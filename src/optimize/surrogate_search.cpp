#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

#include <nlopt.hpp>

#include "fracopt/optimize/gaussian_process.hpp"
#include "fracopt/optimize/latin_hypercube.hpp"

#include "acquisition_peak.hpp"
#include "searches.hpp"

namespace fracopt::optimize::detail {
namespace {

struct Models {
  GaussianProcess objective;
  GaussianProcess placed;
  bool constrained = false;
  double min_placed = 0.0;
  double y_std = 1.0;
};

double probability_feasible(const Models& m, const Eigen::VectorXd& u) {
  if (!m.constrained) return 1.0;
  const GpPrediction p = m.placed.predict(u);
  if (p.std_dev <= 0) return p.mean >= m.min_placed ? 1.0 : 0.0;
  return 0.5 * std::erfc(-(p.mean - m.min_placed) / (p.std_dev * std::numbers::sqrt2));
}

struct AcquisitionData {
  const Models* models;
  double best;
  double xi;
};

double acquisition(const std::vector<double>& u, std::vector<double>&, void* data) {
  const auto* a = static_cast<const AcquisitionData*>(data);
  const Eigen::Map<const Eigen::VectorXd> v(u.data(), u.size());
  const GpPrediction p = a->models->objective.predict(v);
  return expected_improvement(p, a->best, a->xi) * probability_feasible(*a->models, v);
}

// Distance to the nearest screened point or proposal of the batch being built (`pending`): a
// batch must not spend two evaluations on one point.
double min_distance(const std::vector<double>& u, const EvaluationSession& s,
                    const std::vector<std::vector<double>>& pending) {
  double best = std::numeric_limits<double>::infinity();
  auto consider = [&](const std::vector<double>& p) {
    double d2 = 0;
    for (std::size_t i = 0; i < u.size(); ++i) d2 += (u[i] - p[i]) * (u[i] - p[i]);
    best = std::min(best, std::sqrt(d2));
  };
  for (const auto& p : s.screened()) consider(p.u);
  for (const auto& p : pending) consider(p);
  return best;
}

// Fit both models to every screened point (failed ones carry their penalty, which steers the
// acquisition away from where the evaluator breaks).
void fit(Models& m, const EvaluationSession& s, const OptimizerOptions& o) {
  const auto& pts = s.screened();
  const int n = static_cast<int>(pts.size()), d = s.dimension();
  Eigen::MatrixXd x(n, d);
  Eigen::VectorXd y(n), c(n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j < d; ++j) x(i, j) = pts[i].u[j];
    y[i] = pts[i].value.objective;
    c[i] = pts[i].value.placed_fraction;
  }
  m.objective.fit(x, y, o.kernel);
  m.constrained = s.constrained();
  m.min_placed = o.min_placed_fraction;
  if (m.constrained) m.placed.fit(x, c, o.kernel);
  const double mean = y.mean();
  m.y_std = std::sqrt((y.array() - mean).square().mean());
  if (!(m.y_std > 0)) m.y_std = 1.0;
}

// Posterior-mean ranking of the screened points: the noise-aware incumbent. A point counts as
// feasible when its observed mean placed fraction meets the constraint.
std::vector<Candidate> model_ranking(const Models& m, const EvaluationSession& s) {
  std::vector<Candidate> out;
  for (const auto& p : s.screened()) {
    const Eigen::Map<const Eigen::VectorXd> v(p.u.data(), p.u.size());
    out.push_back({p.u, m.objective.predict(v).mean, p.value.feasible});
  }
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    if (a.feasible != b.feasible) return a.feasible;
    return a.value > b.value;
  });
  return out;
}

AcquisitionPeak propose(const Models& m, double best, const EvaluationSession& s,
                        const std::vector<std::vector<double>>& pending, const OptimizerOptions& o,
                        int iteration) {
  AcquisitionData data{&m, best, o.ei_xi * m.y_std};
  return maximise_acquisition(
      s.dimension(),
      [&data](const std::vector<double>& u) {
        std::vector<double> unused;
        return acquisition(u, unused, &data);
      },
      [&s, &pending](const std::vector<double>& u) { return min_distance(u, s, pending); }, o,
      iteration);
}

// batch_size proposals by the kriging believer (Ginsbourger et al. 2010): each next one is the
// acquisition's peak after believing the models' posterior means at the ones before. The means
// do not move, so only the variance the earlier proposals will remove steers the later ones
// away; no refit, the hyper-parameters are the ones fitted to real data. A believed point
// counts as the incumbent where its mean beats the incumbent and its placed fraction is
// predicted feasible, as an observation would. `first_value` is the first proposal's
// acquisition, the only one on observed data alone (the stop rule reads it).
std::vector<std::vector<double>> propose_batch(const Models& m, double best,
                                               const EvaluationSession& s,
                                               const OptimizerOptions& o, int& proposal,
                                               double& first_value) {
  std::vector<std::vector<double>> batch;
  if (o.batch_size <= 1) {
    AcquisitionPeak peak = propose(m, best, s, batch, o, proposal++);
    first_value = peak.value;
    batch.push_back(std::move(peak.u));
    return batch;
  }
  Models believer = m;
  for (int j = 0; j < o.batch_size; ++j) {
    AcquisitionPeak peak = propose(believer, best, s, batch, o, proposal++);
    if (j == 0) first_value = peak.value;
    batch.push_back(std::move(peak.u));
    if (j + 1 == o.batch_size) break;
    const Eigen::Map<const Eigen::VectorXd> v(batch.back().data(), batch.back().size());
    const double mean = believer.objective.predict(v).mean;
    believer.objective.condition(v, mean);
    bool feasible = true;
    if (believer.constrained) {
      const double placed = believer.placed.predict(v).mean;
      believer.placed.condition(v, placed);
      feasible = placed >= believer.min_placed;
    }
    if (feasible) best = std::max(best, mean);
  }
  return batch;
}

}  // namespace

SearchOutcome run_surrogate_search(EvaluationSession& s, const OptimizerOptions& o) {
  const int d = s.dimension();
  const int n0 = initial_design_size(o, d);
  SearchOutcome out;
  out.nlopt_result = "n/a (surrogate; NLopt maximises the acquisition)";
  out.termination = "evaluation budget reached (" + std::to_string(o.max_evaluations) + ")";
  bool budget = false;
  const auto design = latin_hypercube(n0, d, o.seed);
  s.prefetch_screen(design);  // the initial design is one batch where evaluations run in parallel
  for (const auto& u : design) {
    try {
      s.screen(u);
    } catch (const BudgetReached&) {
      budget = true;
      break;
    }
    s.push_trace(s.has_best() ? s.best_screen_x() : s.to_model(u));
  }
  Models m;
  if (s.screened().size() < 2) {
    out.ranking = observed_ranking(s);
    return out;
  }
  fit(m, s, o);
  int proposal = 0;  // seeds the fallback candidates; one per round when batch_size is 1
  // The stop rule (off unless the design asks), as multi_fidelity's on the objective's noise.
  // With noisy evaluations an improvement smaller than the noise cannot be told from it, so
  // spending more evaluations there buys nothing a confirmation would show.
  StopRule stop_rule(o.stop_ei_noise.value_or(0.0), "objective's", o.batch_size);
  for (int it = 0; !budget; ++it) {
    const auto ranking = model_ranking(m, s);
    const double best = ranking.front().value;
    if (it > 0) s.push_trace(s.to_model(ranking.front().u));
    double ei = 0.0;
    const auto batch = propose_batch(m, best, s, o, proposal, ei);
    if (auto stop = stop_rule.observe(ei, m.objective.noise_std_dev())) {
      out.termination = std::move(*stop);
      break;
    }
    // One proposal is screened as before batches existed (no prefetch): batch_size 1 is the
    // serial path bit for bit.
    if (batch.size() > 1) s.prefetch_screen(batch);
    bool screened = false;
    for (const auto& u : batch) {
      try {
        s.screen(u);
        screened = true;
      } catch (const BudgetReached&) {
        budget = true;  // the batch is cut where the budget ends, as the serial search would be
        break;
      }
    }
    // A batch cut by the budget still refits: the final ranking must see what it screened.
    if (screened) fit(m, s, o);
  }
  out.ranking = model_ranking(m, s);
  s.push_trace(s.to_model(out.ranking.front().u));
  return out;
}

std::optional<std::string> StopRule::observe(double ei, double noise) {
  if (!(multiple_ > 0 && ei < multiple_ * noise)) {
    low_ = 0;
    return std::nullopt;
  }
  if (++low_ < kPatience) return std::nullopt;
  char buf[256];
  std::snprintf(buf, sizeof buf, "expected improvement %.3g below %.3g x the %s noise std-dev %.3g",
                ei, multiple_, noise_of_, noise);
  return std::string(buf) + " at " + std::to_string(kPatience) +
         (batch_size_ > 1 ? " rounds in a row (each round's first proposal)"
                          : " proposals in a row");
}

}  // namespace fracopt::optimize::detail
