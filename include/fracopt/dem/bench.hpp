#pragma once
/// @file
/// @brief The dry settling scenes of peers/liggghts/run-liggghts.sh + slot_settle.in, for
/// `fracopt bench dem` (DESIGN.md §6): the paper's slot 300 × 60 × 2 mm with six solid walls,
/// Table 1 materials, sjkr adhesion k = 3e5 Pa particle–particle only, cdt rolling, dt = 3e-6 s,
/// one untimed first step, then timed segments.

#include <cstdint>
#include <string>
#include <vector>

#include "fracopt/dem/params.hpp"

namespace fracopt::dem {

/// @brief One timed segment of a bench run.
struct BenchSegment {
  std::string name;
  std::uint64_t steps = 0;
  double seconds = 0;
  std::size_t contacts = 0;  ///< particle–particle contacts at the end
  std::size_t particles_at_end = 0;
  double particle_steps_per_s_per_core = 0;
};

struct BenchResult {
  std::string scenario;
  std::size_t particles = 0;
  int threads = 1;
  std::vector<BenchSegment> segments;
  double dt = 0;
  double max_overlap_ratio = 0;  ///< largest δ/R seen at the segment ends
};

/// @brief The bench scene's parameters (the LIGGGHTS deck's materials and models).
Params bench_params(int threads, double dt = 3e-6);

/// @brief Run `upper` (fill y 30–60 mm; fall 26000, bed 6000, settle 8000 steps) or `dense`
/// (fill y 0–h at 22 % solids; fall 1000, bed 7000 steps) with n particles on `threads` threads.
/// @throws std::invalid_argument for an unknown scenario
BenchResult run_bench(const std::string& scenario, std::size_t n, int threads,
                      std::uint64_t seed = 1, double dt = 3e-6);

}  // namespace fracopt::dem
