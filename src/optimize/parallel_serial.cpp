// The parallel interface in a build without MPI: one rank, the pool a thread of this process.
#include <cstdio>
#include <cstdlib>

#include "fracopt/design/errors.hpp"
#include "fracopt/optimize/parallel.hpp"

#include "slot_pool.hpp"

namespace fracopt::optimize::parallel {

bool built_with_mpi() {
  return false;
}

World::World() {
  if (detail::launcher_world_size() > 1)
    throw InputError(
        "this fracopt was built without MPI (FRACOPT_MPI=OFF): started as several ranks, each "
        "would run the whole job; rebuild with -DFRACOPT_MPI=ON or run it without mpirun");
}

World::~World() = default;

int World::finish(int exit_code) {
  finished_ = true;
  if (detail::running_evaluation_threads() > 0) {
    std::fflush(nullptr);
    std::_Exit(exit_code);
  }
  return exit_code;
}

void serve(const World&, const Evaluator&) {}

std::unique_ptr<EvaluationPool> make_pool(const World&, Evaluator evaluate, double timeout_s) {
  std::vector<std::unique_ptr<detail::Slot>> slots;
  slots.push_back(std::make_unique<detail::ThreadSlot>(std::move(evaluate)));
  return std::make_unique<detail::SlotPool>(std::move(slots), timeout_s);
}

}  // namespace fracopt::optimize::parallel
