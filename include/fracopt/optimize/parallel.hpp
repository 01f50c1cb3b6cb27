#pragma once
/// @file
/// @brief Evaluations spread over MPI ranks (docs/mpi.md). Rank 0 owns the results file, the
/// journal and the driver; it hands requests (JSON over MPI point-to-point) to the other ranks
/// from a dynamic queue and evaluates one itself on a thread. Nothing here needs mpi.h: a build
/// without MPI (FRACOPT_MPI=OFF) links a stand-in where the world is rank 0 of 1.

#include <memory>

#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/evaluation_pool.hpp"

namespace fracopt::optimize::parallel {

/// @brief True when this build has MPI (FRACOPT_MPI=ON).
bool built_with_mpi();

/// @brief This process's MPI job. Initialises MPI (thread level FUNNELED: only the main thread
/// calls MPI) when the process was started by an MPI launcher (mpirun, srun: their environment
/// variables), so a plain `fracopt sweep` never touches MPI. Finalises on destruction.
class World {
 public:
  /// @throws fracopt::InputError when launched as several ranks by a build without MPI (each
  /// rank would run the whole job and write the same files).
  World();
  ~World();
  World(const World&) = delete;
  World& operator=(const World&) = delete;

  int rank() const { return rank_; }
  int size() const { return size_; }
  /// @brief How many of the job's ranks share this rank's node (MPI_COMM_TYPE_SHARED); 1
  /// without MPI. Rank 0 uses it to borrow the idle workers' cores for work after the pool.
  int node_size() const { return node_size_; }

  /// @brief End the job: rank 0 tells every worker to stop (a worker still in an evaluation
  /// that rank 0 gave up on exits without finishing it), MPI is finalised, and `exit_code` is
  /// returned — or the process ends with it at once when an abandoned evaluation still runs on
  /// one of this process's threads (it cannot be joined).
  int finish(int exit_code);

 private:
  int rank_ = 0;
  int size_ = 1;
  int node_size_ = 1;
  bool initialised_ = false;
  bool finished_ = false;
};

/// @brief Threads for what rank 0 runs after the pool has finished (the optimum's re-run): the
/// workers on its node are idle then (they sleep between probes), so it takes their cores too —
/// `threads` per evaluation times the node's ranks, at most the node's `cores` but never fewer
/// than `threads`; 0 (all cores) stays 0, and so does `cores` 0 (unknown). An evaluation's result
/// does not depend on its thread count (the force blocks, docs/dem.md), so the re-run still
/// reproduces the journalled one.
int threads_after_pool(int threads, int node_ranks, int cores);

/// @brief On a worker rank (rank ≠ 0): evaluate what rank 0 sends until it says stop. Each
/// evaluation runs on a thread while the main thread keeps listening, so a stop arrives even
/// during an evaluation rank 0 has given up on.
void serve(const World& world, const Evaluator& evaluate);

/// @brief On rank 0: a pool of world.size() slots, one per worker rank plus one thread on rank 0,
/// fed from a dynamic queue. `timeout_s` > 0: an evaluation still running that long after it was
/// handed out is reported failed ("timed out") and not waited for; its slot takes new work once
/// it has finished (its late result is dropped). With one rank it is a one-slot pool on a thread.
std::unique_ptr<EvaluationPool> make_pool(const World& world, Evaluator evaluate, double timeout_s);

}  // namespace fracopt::optimize::parallel
