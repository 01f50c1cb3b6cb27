#pragma once
// The two search phases: NLopt's algorithms and the Gaussian-process surrogate. Both screen
// through an EvaluationSession and hand back candidates for confirmation, best first.

#include <string>
#include <vector>

#include "evaluation_session.hpp"

namespace fracopt::optimize::detail {

struct Candidate {
  std::vector<double> u;  // normalised
  double value = 0.0;     // observed (NLopt) or posterior-mean (surrogate) objective
  bool feasible = true;
};

struct SearchOutcome {
  std::string termination;
  std::string nlopt_result;
  std::vector<Candidate> ranking;  // best first, feasible before infeasible
};

SearchOutcome run_nlopt_search(EvaluationSession& session, Algorithm algorithm,
                               const OptimizerOptions& options);
SearchOutcome run_surrogate_search(EvaluationSession& session, const OptimizerOptions& options);
/// Co-kriging over ladder[0] (tier 0) and ladder[1] (tier 1); the ranking holds tier-1 points.
SearchOutcome run_multi_fidelity_search(EvaluationSession& session,
                                        const OptimizerOptions& options);

/// Observed ranking of the screened points: feasible first, then by objective, descending.
std::vector<Candidate> observed_ranking(const EvaluationSession& session);

/// The surrogate searches' stop rule must hold at this many rounds in a row (one low expected
/// improvement can be a refit's accident).
inline constexpr int kStopPatience = 3;

/// The stop rule's termination text: "expected improvement E below K x the <noise> noise
/// std-dev N at 3 proposals in a row" (or rounds, with batches).
std::string stop_rule_termination(double ei, double multiple, const char* noise_of, double noise,
                                  int batch_size);

}  // namespace fracopt::optimize::detail
