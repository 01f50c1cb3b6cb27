#include "fracopt/optimize/options.hpp"

#include <cmath>
#include <sstream>

namespace fracopt::optimize {
namespace {

// One line per broken rule: "field: rule, got value".
class Problems {
 public:
  template <typename T>
  void check(bool ok, const char* field, const char* rule, const T& value) {
    if (!ok) out_ << field << ": " << rule << ", got " << value << '\n';
  }
  std::string str() const {
    std::string s = out_.str();
    if (!s.empty()) s.pop_back();
    return s;
  }

 private:
  std::ostringstream out_;
};

}  // namespace

bool OptimizerOptions::is_valid(std::string* error) const {
  Problems p;
  p.check(is_local(mlsl_local_algorithm), "mlsl_local_algorithm",
          "must be LN_BOBYQA, LN_COBYLA or LN_SBPLX", to_string(mlsl_local_algorithm));
  p.check(max_evaluations >= 1, "max_evaluations", "must be >= 1", max_evaluations);
  p.check(std::isfinite(xtol_rel) && xtol_rel >= 0, "xtol_rel", "must be >= 0", xtol_rel);
  p.check(std::isfinite(ftol_abs) && ftol_abs >= 0, "ftol_abs", "must be >= 0", ftol_abs);
  p.check(initial_step > 0 && initial_step <= 1, "initial_step", "must be in (0, 1]", initial_step);
  p.check(!ladder.empty(), "ladder", "must name at least one fidelity", "[]");
  for (std::size_t i = 0; i < ladder.size(); ++i)
    p.check(!ladder[i].empty(), "ladder", "labels must not be empty",
            "\"\" at " + std::to_string(i));
  p.check(screen_replicas >= 1, "screen_replicas", "must be >= 1", screen_replicas);
  p.check(confirm_candidates >= 1, "confirm_candidates", "must be >= 1", confirm_candidates);
  p.check(confirm_replicas >= 1, "confirm_replicas", "must be >= 1", confirm_replicas);
  p.check(min_placed_fraction >= 0 && min_placed_fraction < 1, "min_placed_fraction",
          "must be in [0, 1)", min_placed_fraction);
  p.check(std::isfinite(constraint_tol) && constraint_tol >= 0, "constraint_tol", "must be >= 0",
          constraint_tol);
  p.check(std::isfinite(failure_margin) && failure_margin >= 0, "failure_margin", "must be >= 0",
          failure_margin);
  p.check(std::isfinite(failure_value), "failure_value", "must be finite", failure_value);
  p.check(initial_points == 0 || initial_points >= 2, "initial_points", "must be 0 (auto) or >= 2",
          initial_points);
  const Algorithm resolved = resolve_algorithm(*this);
  if (resolved == Algorithm::kSurrogate && initial_points > 0)
    p.check(max_evaluations > initial_points * screen_replicas, "max_evaluations",
            "must exceed initial_points * screen_replicas for the surrogate", max_evaluations);
  if (resolved == Algorithm::kSurrogate && initial_points == 0)
    p.check(max_evaluations >= 4 * screen_replicas, "max_evaluations",
            "must be >= 4 * screen_replicas for the surrogate", max_evaluations);
  if (resolved == Algorithm::kMultiFidelity) {
    p.check(ladder.size() >= 2, "ladder",
            "must have two levels (low, high) for multi_fidelity, levels", ladder.size());
    p.check(min_placed_fraction == 0, "min_placed_fraction",
            "must be 0: multi_fidelity has no constraint model", min_placed_fraction);
    p.check(max_evaluations >= 4 * screen_replicas, "max_evaluations",
            "must be >= 4 * screen_replicas for multi_fidelity", max_evaluations);
  }
  p.check(fidelity_costs.empty() || fidelity_costs.size() == ladder.size(), "fidelity_costs",
          "must be empty (measured) or one per ladder level, entries", fidelity_costs.size());
  for (double c : fidelity_costs)
    p.check(std::isfinite(c) && c > 0, "fidelity_costs", "entries must be > 0", c);
  p.check(initial_high_points == 0 || initial_high_points >= 2, "initial_high_points",
          "must be 0 (auto) or >= 2", initial_high_points);
  if (stop_ei_noise)
    p.check(std::isfinite(*stop_ei_noise) && *stop_ei_noise >= 0, "stop_ei_noise", "must be >= 0",
            *stop_ei_noise);
  p.check(batch_size >= 1, "batch_size", "must be >= 1", batch_size);
  if (batch_size > 1)
    p.check(resolved == Algorithm::kSurrogate || resolved == Algorithm::kMultiFidelity,
            "batch_size", "must be 1 unless the algorithm is surrogate or multi_fidelity",
            std::to_string(batch_size) + " (algorithm " + to_string(resolved) + ")");
  p.check(std::isfinite(ei_xi) && ei_xi >= 0, "ei_xi", "must be >= 0", ei_xi);
  p.check(acquisition_evaluations >= 50, "acquisition_evaluations", "must be >= 50",
          acquisition_evaluations);
  p.check(std::isfinite(candidate_separation) && candidate_separation >= 0, "candidate_separation",
          "must be >= 0", candidate_separation);
  for (double v : initial_point)
    p.check(std::isfinite(v), "initial_point", "entries must be finite", v);
  const std::string msg = p.str();
  if (error) *error = msg;
  return msg.empty();
}

Algorithm resolve_algorithm(const OptimizerOptions& options) {
  if (options.algorithm != Algorithm::kAuto) return options.algorithm;
  // The CFD-DEM objective costs minutes and carries seed noise: the surrogate spends the
  // fewest evaluations there (docs/optimization.md, table). Past a few hundred points the GP's
  // O(n^3) refits outweigh cheap evaluations, and DIRECT-L is the robust global choice.
  return options.max_evaluations <= 300 ? Algorithm::kSurrogate : Algorithm::kGnDirectL;
}

}  // namespace fracopt::optimize
