#pragma once
// The two search phases: NLopt's algorithms and the Gaussian-process surrogate. Both screen
// through an EvaluationSession and hand back candidates for confirmation, best first.

#include <optional>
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

/// The surrogate searches' stop rule: a round's first expected improvement below `multiple` x
/// the fitted noise std-dev at kPatience rounds in a row (one low value can be a refit's
/// accident); `multiple` 0: never.
class StopRule {
 public:
  static constexpr int kPatience = 3;
  /// `noise_of` names whose noise it is in the termination text ("objective's").
  StopRule(double multiple, const char* noise_of, int batch_size)
      : multiple_(multiple), noise_of_(noise_of), batch_size_(batch_size) {}
  /// A round's first expected improvement and the noise std-dev it is judged against: the
  /// termination text ("expected improvement E below K x the <noise_of> noise std-dev N at 3
  /// proposals in a row", rounds with batches) once the rule holds, else none.
  std::optional<std::string> observe(double ei, double noise);

 private:
  double multiple_;
  const char* noise_of_;
  int batch_size_;
  int low_ = 0;
};

}  // namespace fracopt::optimize::detail
