#pragma once
// The bookkeeping every search shares: seeds, the (x, fidelity, seed) cache fed by the journal,
// the screening budget, the failure penalty, the journal and the incumbent trace.

#include <chrono>
#include <cstdint>
#include <exception>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "fracopt/io/journal_file.hpp"
#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/optimizer.hpp"

namespace fracopt::optimize::detail {

/// Thrown inside the search when the next point would exceed the screening budget.
struct BudgetReached {};

/// Mean of a point's replicas as the search sees it.
struct PointValue {
  double objective = 0.0;        // mean objective (penalised where failed)
  double placed_fraction = 0.0;  // mean placed fraction (0 where failed)
  bool feasible = true;
  std::vector<const io::EvaluationRecord*> replicas;
};

class EvaluationSession {
 public:
  EvaluationSession(const std::vector<Variable>& variables, const OptimizerOptions& options,
                    const Evaluator& evaluate, const RunFiles& files,
                    const std::function<void(const Progress&)>& progress);

  int dimension() const { return static_cast<int>(variables_.size()); }
  std::vector<double> to_model(const std::vector<double>& u) const;
  std::vector<double> to_unit(const std::vector<double>& x) const;

  /// Seeds of a point's replicas (common random numbers or point-dependent).
  std::vector<std::uint64_t> seeds(const std::vector<double>& x, int replicas,
                                   std::uint64_t offset) const;

  /// Evaluate a point (normalised u) at search tier `tier` (fidelity ladder[tier]) with the
  /// screening replicas; throws BudgetReached when its new evaluations' cost would pass the
  /// budget.
  PointValue screen(const std::vector<double>& u, int tier = 0);
  /// Evaluate model-unit x at `fidelity` with the given seeds (no budget).
  PointValue confirm(const std::vector<double>& x, const std::string& fidelity,
                     const std::vector<std::uint64_t>& seeds);

  /// Evaluate through `pool` the batches the search announces (prefetch); nullptr or a
  /// one-slot pool: no batching, every evaluation when the search asks for it.
  void use_pool(EvaluationPool* pool) { pool_ = pool; }
  /// Run the requests not yet known in one batch, journalling each as it finishes; the search
  /// then asks for them in its own order and gets them as if evaluated then (docs/mpi.md).
  void prefetch(const std::vector<EvaluationRequest>& requests, const std::string& phase);
  /// The screening evaluations of these normalised points that fit the budget, as one batch.
  void prefetch_screen(const std::vector<std::vector<double>>& us, int tier = 0);
  /// The same for points each at its own tier (a multi-fidelity batch of proposals).
  struct TierPoint {
    std::vector<double> u;
    int tier = 0;
  };
  void prefetch_screen(const std::vector<TierPoint>& points);

  /// Cost of one evaluation per search tier, in units of the top tier's (the last entry, which
  /// the search sets to 1). The budget max_evaluations is spent in these units; the default,
  /// one tier of cost 1, counts evaluations. The observed incumbent is the top tier's.
  void set_tier_costs(const std::vector<double>& costs);
  const std::vector<double>& tier_costs() const { return tier_cost_; }
  /// Mean evaluator wall time of this tier's screening evaluations so far, s; 0 when none.
  double mean_wall_time(int tier) const;

  int screen_evaluations() const { return screen_used_; }
  /// Screening evaluations at one tier.
  int tier_evaluations(int tier) const;
  /// Screening cost spent, units of one top-tier evaluation.
  double screen_cost() const { return screen_cost_; }
  bool constrained() const { return options_.min_placed_fraction > 0; }

  /// Incumbent bookkeeping for the trace: the search calls this after each screened point.
  void push_trace(const std::vector<double>& x_model);
  /// Best feasible screened point by observed objective (NLopt's incumbent).
  const std::vector<double>& best_screen_x() const { return best_x_; }
  double best_screen_value() const { return best_value_; }
  bool has_best() const { return !best_x_.empty(); }

  /// Every distinct screened point, in order, with its value.
  struct Screened {
    std::vector<double> u;
    PointValue value;
    int tier = 0;  ///< search tier: fidelity ladder[tier] (the records carry the label too)
  };
  const std::vector<Screened>& screened() const { return screened_; }

  void fill_counts(RunSummary* s) const;
  std::vector<io::EvaluationRecord> records() const;
  std::vector<TracePoint> take_trace() { return std::move(trace_); }

  /// The first exception that must end the run (StopRun, InputError, journal I/O), if any.
  std::exception_ptr fatal;

 private:
  const io::EvaluationRecord& evaluate_one(const std::vector<double>& x,
                                           const std::string& fidelity, std::uint64_t seed,
                                           const std::string& phase);
  double penalty() const;
  /// The record of an evaluation just finished, numbered next and scored as the serial run
  /// scores it now.
  io::EvaluationRecord new_record(const EvaluationRequest& req, const EvaluationResult& res,
                                  const std::string& phase);
  PointValue summarise(std::vector<const io::EvaluationRecord*> recs) const;

  using Key = std::tuple<std::vector<double>, std::string, std::uint64_t>;
  const std::vector<Variable>& variables_;
  const OptimizerOptions& options_;
  const Evaluator& evaluate_;
  const std::function<void(const Progress&)>& progress_;
  std::map<Key, io::EvaluationRecord> journal_cache_;  // from the journal, not yet used
  std::map<Key, io::EvaluationRecord> prefetched_;     // batched ahead, not yet used
  EvaluationPool* pool_ = nullptr;
  std::map<Key, std::unique_ptr<io::EvaluationRecord>> used_;  // this run's evaluations
  std::vector<const io::EvaluationRecord*> order_;
  std::optional<io::JournalWriter> journal_;
  std::string journal_path_;  // empty: no journal (and no evaluation checkpoints)
  std::map<std::pair<std::vector<double>, int>, std::size_t> screened_index_;
  std::vector<Screened> screened_;
  int screen_used_ = 0;
  double screen_cost_ = 0.0;
  std::vector<double> tier_cost_ = {1.0};
  std::vector<int> tier_used_ = {0};
  std::vector<double> tier_wall_ = {0.0};
  std::uint64_t new_ = 0, replayed_ = 0, failed_ = 0, hits_ = 0, next_index_ = 0;
  double worst_ok_ = 0.0, best_ok_ = 0.0;
  bool any_ok_ = false;
  std::vector<double> best_x_;
  double best_value_ = 0.0;
  std::vector<TracePoint> trace_;
};

}  // namespace fracopt::optimize::detail
