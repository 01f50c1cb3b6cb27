// The multi-fidelity search (docs/optimization.md, "The multi-fidelity search"): co-kriging over
// the ladder's first two levels, expected improvement on the high tier's posterior, the tier of
// each proposal chosen by the high tier's variance it removes per unit cost, and a stop when the
// expected improvement falls below the high tier's noise.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include <nlopt.hpp>

#include "fracopt/optimize/latin_hypercube.hpp"
#include "fracopt/optimize/multi_fidelity_gp.hpp"

#include "acquisition_peak.hpp"
#include "searches.hpp"

namespace fracopt::optimize::detail {
namespace {

constexpr int kLow = 0, kHigh = 1;

double min_distance(const std::vector<double>& u, const EvaluationSession& s, int tier) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : s.screened()) {
    if (p.tier != tier) continue;
    double d2 = 0;
    for (std::size_t i = 0; i < u.size(); ++i) d2 += (u[i] - p.u[i]) * (u[i] - p.u[i]);
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

int points_at(const EvaluationSession& s, int tier) {
  int n = 0;
  for (const auto& p : s.screened()) n += p.tier == tier;
  return n;
}

void fit(MultiFidelityGp& gp, const EvaluationSession& s, const OptimizerOptions& o) {
  const int d = s.dimension();
  const int n_lo = points_at(s, kLow), n_hi = points_at(s, kHigh);
  Eigen::MatrixXd x_lo(n_lo, d), x_hi(n_hi, d);
  Eigen::VectorXd y_lo(n_lo), y_hi(n_hi);
  int i_lo = 0, i_hi = 0;
  for (const auto& p : s.screened()) {
    auto& x = p.tier == kLow ? x_lo : x_hi;
    auto& y = p.tier == kLow ? y_lo : y_hi;
    int& i = p.tier == kLow ? i_lo : i_hi;
    for (int j = 0; j < d; ++j) x(i, j) = p.u[j];
    y[i++] = p.value.objective;
  }
  gp.refit(x_lo, y_lo, x_hi, y_hi, o.kernel);
}

// The high-tier points ranked by the high tier's posterior mean: the noise-aware incumbent and
// the candidates for confirmation (a low-tier point alone is never reported).
std::vector<Candidate> ranking(const MultiFidelityGp* gp, const EvaluationSession& s) {
  std::vector<Candidate> out;
  for (const auto& p : s.screened()) {
    if (p.tier != kHigh) continue;
    const Eigen::Map<const Eigen::VectorXd> v(p.u.data(), p.u.size());
    out.push_back({p.u, gp ? gp->predict(v).mean : p.value.objective, true});
  }
  std::stable_sort(out.begin(), out.end(),
                   [](const Candidate& a, const Candidate& b) { return a.value > b.value; });
  return out;
}

struct Acquisition {
  const MultiFidelityGp* gp;
  double best;
  double xi;
};

double expected_improvement_at(const std::vector<double>& u, std::vector<double>&, void* data) {
  const auto* a = static_cast<const Acquisition*>(data);
  const Eigen::Map<const Eigen::VectorXd> v(u.data(), u.size());
  return expected_improvement(a->gp->predict(v), a->best, a->xi);
}

double min_distance(const std::vector<double>& u,
                    const std::vector<EvaluationSession::TierPoint>& ps) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& p : ps) {
    double d2 = 0;
    for (std::size_t i = 0; i < u.size(); ++i) d2 += (u[i] - p.u[i]) * (u[i] - p.u[i]);
    best = std::min(best, std::sqrt(d2));
  }
  return best;
}

// EI's peak over the box; one on a point already evaluated at the high tier, or on a proposal
// of the batch being built (`pending`, any tier), is replaced by the best point away from such
// points (maximise_acquisition).
std::pair<std::vector<double>, double> propose(
    const Acquisition& acq, const EvaluationSession& s,
    const std::vector<EvaluationSession::TierPoint>& pending, const OptimizerOptions& o,
    int iteration) {
  auto* data = const_cast<Acquisition*>(&acq);
  const auto peak = maximise_acquisition(
      s.dimension(),
      [data](const std::vector<double>& u) {
        std::vector<double> unused;
        return expected_improvement_at(u, unused, data);
      },
      [&s, &pending](const std::vector<double>& u) {
        return std::min(min_distance(u, s, kHigh), min_distance(u, pending));
      },
      o, iteration);
  return {peak.u, peak.value};
}

// The tier that removes the most high-tier variance at u per unit cost; the high one where
// the low tier already knows u.
int choose_tier(const MultiFidelityGp& gp, const std::vector<double>& u,
                const EvaluationSession& s) {
  const Eigen::Map<const Eigen::VectorXd> v(u.data(), u.size());
  const auto& cost = s.tier_costs();
  if (min_distance(u, s, kLow) >= kDuplicateDistance &&
      gp.variance_reduction(v, kLow) / cost[kLow] > gp.variance_reduction(v, kHigh) / cost[kHigh])
    return kLow;
  return kHigh;
}

// Given costs, or the measured mean wall times once both tiers have one (1 : 1 before).
void update_costs(EvaluationSession& s, const OptimizerOptions& o) {
  if (!o.fidelity_costs.empty()) {
    s.set_tier_costs({o.fidelity_costs[0] / o.fidelity_costs[1], 1.0});
    return;
  }
  const double w_lo = s.mean_wall_time(kLow), w_hi = s.mean_wall_time(kHigh);
  s.set_tier_costs({w_lo > 0 && w_hi > 0 ? w_lo / w_hi : 1.0, 1.0});
}

}  // namespace

SearchOutcome run_multi_fidelity_search(EvaluationSession& s, const OptimizerOptions& o) {
  const int d = s.dimension();
  const int n_lo = initial_design_size(o, d);
  const int n_hi = o.initial_high_points > 0 ? o.initial_high_points : std::max(d + 1, 3);
  SearchOutcome out;
  out.nlopt_result = "n/a (multi_fidelity; NLopt maximises the acquisition)";
  out.termination = "evaluation budget reached (" + std::to_string(o.max_evaluations) +
                    " high-tier evaluations' cost)";
  update_costs(s, o);
  bool budget = false;
  // Initial design: a Latin hypercube at each tier (the high one seeded apart), low first.
  for (const int tier : {kLow, kHigh}) {
    const auto design = latin_hypercube(tier == kLow ? n_lo : n_hi, d, o.seed + tier);
    s.prefetch_screen(design, tier);
    for (const auto& u : design) {
      if (budget) break;
      try {
        s.screen(u, tier);
      } catch (const BudgetReached&) {
        budget = true;
      }
      update_costs(s, o);
      const auto rank = ranking(nullptr, s);
      if (!budget && tier == kHigh && !rank.empty()) s.push_trace(s.to_model(rank.front().u));
    }
  }
  if (points_at(s, kLow) < 2 || points_at(s, kHigh) < 2) {
    out.ranking = ranking(nullptr, s);
    if (!out.ranking.empty()) s.push_trace(s.to_model(out.ranking.front().u));
    return out;
  }
  MultiFidelityGp gp;
  fit(gp, s, o);
  StopRule stop_rule(o.stop_ei_noise.value_or(1.0), "high tier's", o.batch_size);
  int proposal = 0;  // seeds the fallback candidates; one per round when batch_size is 1
  for (int it = 0; !budget; ++it) {
    const auto rank = ranking(&gp, s);
    if (it > 0) s.push_trace(s.to_model(rank.front().u));
    // ei_xi is relative to the spread of the high tier's observations, as the surrogate's.
    double spread = 0;
    {
      double mean = 0;
      int n = 0;
      for (const auto& p : s.screened())
        if (p.tier == kHigh) mean += p.value.objective, ++n;
      mean /= n;
      for (const auto& p : s.screened())
        if (p.tier == kHigh) spread += (p.value.objective - mean) * (p.value.objective - mean);
      spread = n > 0 ? std::sqrt(spread / n) : 1.0;
    }
    // The round's proposals, by the kriging believer (surrogate_search.cpp): after each, the
    // co-kriging believes its posterior mean at that point's tier, without a refit. The stop
    // rule reads the first proposal's EI, the only one on observed data alone (the believed
    // points lower the later ones' by construction), so it counts rounds: with batch_size 1,
    // proposals as before.
    std::vector<EvaluationSession::TierPoint> batch;
    std::optional<MultiFidelityGp> believer;
    double best = rank.front().value;
    bool stop = false;
    for (int j = 0; j < std::max(1, o.batch_size); ++j) {
      const MultiFidelityGp& model = believer ? *believer : gp;
      const Acquisition acq{&model, best, o.ei_xi * spread};
      const auto [u, ei] = propose(acq, s, batch, o, proposal++);
      if (j == 0) {
        if (auto t = stop_rule.observe(ei, gp.noise_std_dev(kHigh))) {
          out.termination = std::move(*t);
          stop = true;
          break;
        }
      }
      batch.push_back({u, choose_tier(model, u, s)});
      if (j + 1 == o.batch_size) break;
      if (!believer) believer = gp;
      const Eigen::Map<const Eigen::VectorXd> v(u.data(), u.size());
      const MultiFidelityPrediction p = believer->predict_both(v);
      const int tier = batch.back().tier;
      believer->condition(v, tier == kHigh ? p.high.mean : p.low.mean, tier);
      // A believed high point joins the incumbent candidates as an observed one would.
      if (tier == kHigh) best = std::max(best, p.high.mean);
    }
    if (stop) break;
    // One proposal is screened as before batches existed (no prefetch): batch_size 1 is the
    // serial path bit for bit.
    if (batch.size() > 1) s.prefetch_screen(batch);
    bool screened = false;
    for (const auto& p : batch) {
      try {
        s.screen(p.u, p.tier);
        screened = true;
      } catch (const BudgetReached&) {
        budget = true;  // the batch is cut where the budget ends
        break;
      }
    }
    // Costs are updated after the whole batch, so that screen() applies the costs the batch's
    // prefetch budgeted with (with one proposal: as before, after it). A batch cut by the
    // budget still refits: the final ranking must see what it screened.
    if (screened) {
      update_costs(s, o);
      fit(gp, s, o);
    }
  }
  out.ranking = ranking(&gp, s);
  s.push_trace(s.to_model(out.ranking.front().u));
  return out;
}

}  // namespace fracopt::optimize::detail
