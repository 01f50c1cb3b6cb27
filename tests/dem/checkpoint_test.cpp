// The engine's state in a checkpoint (System::checkpoint_fields, docs/robustness.md
// "Checkpoints"), where it is saved between two steps of its own choosing.
#include <array>
#include <cmath>
#include <map>
#include <vector>

#include <gtest/gtest.h>

#include "fracopt/dem/system.hpp"

#include "checkpoint_round_trip.hpp"
#include "sleep_scenes.hpp"
#include "test_scenes.hpp"

namespace fd = fracopt::dem;
using namespace fracopt::dem::testing;

namespace {

std::map<std::uint64_t, std::array<double, 6>> by_id(const fd::System& s) {
  std::map<std::uint64_t, std::array<double, 6>> out;
  const auto& pa = s.particles();
  for (std::size_t i = 0; i < pa.size(); ++i)
    out[pa.id[i]] = {pa.x[i], pa.y[i], pa.z[i], pa.vx[i], pa.vy[i], pa.vz[i]};
  return out;
}

// Runs both engines on and expects the same finite grains, bit for bit.
void continue_both(fd::System& a, fd::System& b, std::uint64_t steps) {
  a.run(steps);
  b.run(steps);
  const auto end_a = by_id(a);
  for (const auto& [id, v] : end_a)
    for (double c : v) ASSERT_TRUE(std::isfinite(c)) << "grain " << id;
  EXPECT_TRUE(end_a == by_id(b));
}

}  // namespace

// A run stopped by SIGTERM saves the state after whatever step it was on; after a step that
// injected, the new grains lie past the last build's force blocks until the next step rebuilds.
// Such a state was refused as "inconsistent: force blocks" (a paper-slot run stopped at 2.2 s
// could not resume); it must read back and continue bit for bit.
TEST(DemCheckpoint, StateSavedBetweenAnInjectionAndTheNextBuildResumesBitForBit) {
  fd::System a(bed_params(false));
  settle_bed(a, 120, 5, 2000);
  // Two grains injected above the settling bed, one thrown down into it.
  a.add_particle(at(0.002, 0.0055, 0.001, 0.0, -0.3, 0.0));
  a.add_particle(at(0.006, 0.0055, 0.001));
  fd::System b(bed_params(false));
  checkpoint_round_trip(a, b);
  ASSERT_EQ(b.particles().size(), a.particles().size());
  continue_both(a, b, 3000);
}

// When grains leave, the build makes fewer force blocks but keeps the boundary buffers of the
// ones it no longer uses. A state saved then (a paper-slot run stopped at 2.2 s had 29 blocks
// and 38 buffers) was refused as "inconsistent: force blocks"; it must read back and continue
// bit for bit.
TEST(DemCheckpoint, StateWithMoreBlockBuffersThanBlocksResumesBitForBit) {
  fd::Params p = bed_params(false);
  p.block_particles = 8;
  fd::System a(p);
  settle_bed(a, 120, 7, 1000);
  std::vector<std::uint32_t> leave;
  for (std::uint32_t i = 0; i < 80; ++i) leave.push_back(i);
  a.remove_particles(leave);
  a.run(200);
  fd::System b(p);
  checkpoint_round_trip(a, b);
  ASSERT_EQ(b.particles().size(), 40u);
  continue_both(a, b, 2000);
}
