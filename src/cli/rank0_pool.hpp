#pragma once
// Rank 0's evaluation pool for `fracopt optimize` and `fracopt sweep`: Ctrl-C / SIGTERM ends the
// run after the evaluation in flight (the journal keeps what is done), and the pool spreads
// evaluations over the MPI ranks, or runs them in place when there is one rank and no timeout.
// The worker ranks' side: serve_worker.

#include <memory>

#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/parallel.hpp"

#include "stop_signal.hpp"

namespace fracopt::cli {

/// A worker rank under mpirun: a forwarded SIGINT/SIGTERM stops its evaluation at the next step,
/// which writes its checkpoint (the evaluator's policy), so --resume continues it from there.
inline void serve_worker(const optimize::parallel::World& world,
                         const optimize::Evaluator& simulate) {
  install_stop_handler();
  optimize::parallel::serve(world, simulate);
}

inline std::unique_ptr<optimize::EvaluationPool> make_rank0_pool(
    optimize::parallel::World& world, const optimize::Evaluator& simulate, double timeout_s) {
  install_stop_handler();
  const optimize::Evaluator evaluate = [simulate](const optimize::EvaluationRequest& req) {
    if (stop_requested()) throw optimize::StopRun("stopped by signal; resume with --resume");
    return simulate(req);
  };
  if (world.size() > 1 || timeout_s > 0)
    return optimize::parallel::make_pool(world, evaluate, timeout_s);
  return std::make_unique<optimize::SerialPool>(evaluate);
}

}  // namespace fracopt::cli
