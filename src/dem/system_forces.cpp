// One step's forces and update: the pair pass (system_pairs.cpp) and the wall pass
// (system_walls.cpp) per thread block, the boundary buffers summed in thread order, then the
// block's integration.
#include <algorithm>

#include <omp.h>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

void System::forces_and_integrate() {
  const int nt = p_.threads;
  double* F[6] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(),
                  pa_.tx.data(), pa_.ty.data(), pa_.tz.data()};
  std::size_t contacts = 0, wall_contacts = 0;
  double max_ov = 0.0;
  int moved = 0;
  const bool sleep_on = p_.sleep.enabled;
  const std::size_t n = pa_.size();
  if (sleep_on) {
    wake_.resize(n);
    for (auto& wf : wake_foreign_) wf.resize(n);
  }
  std::uint64_t slept = 0, woken = 0;
#pragma omp parallel num_threads(nt) reduction(+ : contacts, wall_contacts, slept, woken) \
    reduction(max : max_ov) reduction(| : moved)
  {
    for (int b0 = 0; b0 < nt; b0 += omp_get_num_threads()) {
      // One block per thread; a smaller team than asked walks the blocks in turn.
      const int t = b0 + omp_get_thread_num();
      if (t >= nt) continue;
      const std::uint32_t i0 = block_[t], i1 = block_[t + 1];
      const std::uint32_t reach = block_reach_[t];
      for (int c = 0; c < 6; ++c) std::fill(F[c] + i0, F[c] + i1, 0.0);
      double* G[6];
      for (int c = 0; c < 6; ++c) {
        G[c] = foreign_[t][c].data();
        if (reach > i1) std::fill(G[c] + i1, G[c] + reach, 0.0);
      }
      if (sleep_on) {
        std::fill(wake_.begin() + i0, wake_.begin() + i1, std::uint8_t{0});
        if (reach > i1)
          std::fill(wake_foreign_[t].begin() + i1, wake_foreign_[t].begin() + reach,
                    std::uint8_t{0});
      }
      std::size_t c_local = 0, w_local = 0;
      double ov_pairs = 0.0, ov_walls = 0.0;
      pair_forces(t, i0, i1, G, c_local, ov_pairs);
      wall_forces(t, i0, i1, w_local, ov_walls);
      contacts += c_local;
      wall_contacts += w_local;
      max_ov = std::max({max_ov, ov_pairs, ov_walls});
    }
    // Each block adds the forces lower blocks' threads put on its particles, in thread order
    // (deterministic), then integrates itself.
#pragma omp barrier
    for (int b0 = 0; b0 < nt; b0 += omp_get_num_threads()) {
      const int t = b0 + omp_get_thread_num();
      if (t >= nt) continue;
      const std::uint32_t i0 = block_[t], i1 = block_[t + 1];
      for (int s = 0; s < t; ++s) {
        const std::uint32_t j0 = std::max(i0, block_[s + 1]);
        const std::uint32_t j1 = std::min(i1, block_reach_[s]);
        for (int c = 0; c < 6; ++c) {
          const double* g = foreign_[s][c].data();
          for (std::uint32_t j = j0; j < j1; ++j) F[c][j] += g[j];
        }
        if (sleep_on) {
          const std::uint8_t* wf = wake_foreign_[s].data();
          for (std::uint32_t j = j0; j < j1; ++j) wake_[j] |= wf[j];
        }
      }
      moved |= integrate_block(i0, i1) ? 1 : 0;
      if (sleep_on) sleep_block(i0, i1, slept, woken);
    }
  }
  if (moved) need_rebuild_ = true;
  sleeps_ += slept;
  wakes_ += woken;
  sleep_rebase_ = slept + woken > 0;
  last_contacts_ = contacts;
  last_wall_contacts_ = wall_contacts;
  last_max_overlap_ = max_ov;
}

}  // namespace fracopt::dem
