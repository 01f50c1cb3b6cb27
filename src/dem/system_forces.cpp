// One step's forces and update: the pair pass (system_pairs.cpp) and the wall pass
// (system_walls.cpp) per force block, the boundary buffers summed in block order, then the
// block's integration.
#include <algorithm>

#include <omp.h>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

namespace {
// Steps over which the threads' times are summed before the split may move by one block.
constexpr int kSplitWindow = 16;
}  // namespace

void System::forces_and_integrate() {
  const int nt = p_.threads;
  double* F[6] = {pa_.fx.data(), pa_.fy.data(), pa_.fz.data(),
                  pa_.tx.data(), pa_.ty.data(), pa_.tz.data()};
  std::size_t contacts = 0, wall_contacts = 0;
  double max_ov = 0.0;
  int moved = 0;
  const bool sleep_on = p_.sleep.enabled;
  const std::size_t n = pa_.size();
  const int blocks = std::max(0, static_cast<int>(block_.size()) - 1);
  if (sleep_on) {
    wake_.resize(n);
    for (int b = 0; b < blocks; ++b) wake_foreign_[b].resize(block_reach_[b] - block_[b + 1]);
  }
  const bool implicit = p_.implicit_damping;
  if (implicit) {
    for (auto& c : aug_) c.resize_for_overwrite(n);  // zeroed per block below
    for (int b = 0; b < blocks; ++b)
      for (auto& c : foreign_aug_[b]) c.resize_for_overwrite(block_reach_[b] - block_[b + 1]);
  }
  // In each pass thread v takes the contiguous blocks [first[v], first[v + 1]) and keeps
  // them from step to step, so its particles stay in its cache (handing blocks to whichever
  // thread is free cost 1.6x on two threads here). Where the ranges split follows the
  // threads' measured times in that pass (rebalance_split); the two passes' splits differ by a
  // few blocks at most. Which thread computes a block changes nothing in it, so the split
  // moves the time only, never the result.
  const int team = std::max(1, std::min(nt, blocks));
  for (int pass = 0; pass < 2; ++pass) {
    Split& sp = split_[pass];
    if (static_cast<int>(sp.at.size()) != team + 1) {
      sp.at.resize(team + 1);
      for (int v = 0; v <= team; ++v) sp.at[v] = static_cast<double>(v) / team;
      sp.seconds.assign(team, 0.0);
      sp.steps = 0;
    }
    sp.first.assign(team + 1, 0);
    for (int v = 1; v < team; ++v)
      sp.first[v] = std::clamp(static_cast<int>(std::lround(sp.at[v] * blocks)),
                               sp.first[v - 1] + 1, blocks - (team - v));
    sp.first[team] = blocks;
  }
  const std::vector<int>& first = split_[0].first;
  const std::vector<int>& second = split_[1].first;
  std::uint64_t slept = 0, woken = 0;
  int granted = team;
#pragma omp parallel num_threads(team) reduction(+ : contacts, wall_contacts, slept, woken) \
    reduction(max : max_ov) reduction(| : moved)
  {
    const int me = omp_get_thread_num(), size = omp_get_num_threads();
    const double t_start = omp_get_wtime();
    // A smaller team than asked walks the ranges in turn.
    for (int v = me; v < team; v += size)
      for (int b = first[v]; b < first[v + 1]; ++b) {
        const std::uint32_t i0 = block_[b], i1 = block_[b + 1];
        for (int c = 0; c < 6; ++c) std::fill(F[c] + i0, F[c] + i1, 0.0);
        double* G[6];
        for (int c = 0; c < 6; ++c) {
          G[c] = foreign_[b][c].data();
          foreign_[b][c].fill(0.0);
        }
        double* GA[kAugChannels] = {};
        if (implicit)
          for (int c = 0; c < kAugChannels; ++c) {
            std::fill(aug_[c].data() + i0, aug_[c].data() + i1, 0.0);
            GA[c] = foreign_aug_[b][c].data();
            foreign_aug_[b][c].fill(0.0);
          }
        if (sleep_on) {
          std::fill(wake_.begin() + i0, wake_.begin() + i1, std::uint8_t{0});
          std::fill(wake_foreign_[b].begin(), wake_foreign_[b].end(), std::uint8_t{0});
        }
        std::size_t c_local = 0, w_local = 0;
        double ov_pairs = 0.0, ov_walls = 0.0;
        pair_forces(b, i0, i1, G, GA, c_local, ov_pairs);
        wall_forces(i0, i1, w_local, ov_walls);
        contacts += c_local;
        wall_contacts += w_local;
        max_ov = std::max({max_ov, ov_pairs, ov_walls});
      }
    const double t_forces = omp_get_wtime();
    // Each block adds the forces lower blocks put on its particles, in block order
    // (deterministic), then integrates itself.
#pragma omp barrier
    const double t_update = omp_get_wtime();
    for (int v = me; v < team; v += size)
      for (int b = second[v]; b < second[v + 1]; ++b) {
        const std::uint32_t i0 = block_[b], i1 = block_[b + 1];
        for (int s = 0; s < b; ++s) {
          const std::uint32_t base = block_[s + 1];
          const std::uint32_t j0 = std::max(i0, base);
          const std::uint32_t j1 = std::min(i1, block_reach_[s]);
          for (int c = 0; c < 6; ++c) {
            const double* g = foreign_[s][c].data();
            for (std::uint32_t j = j0; j < j1; ++j) F[c][j] += g[j - base];
          }
          if (implicit)
            for (int c = 0; c < kAugChannels; ++c) {
              const double* g = foreign_aug_[s][c].data();
              double* a = aug_[c].data();
              for (std::uint32_t j = j0; j < j1; ++j) a[j] += g[j - base];
            }
          if (sleep_on) {
            const std::uint8_t* wf = wake_foreign_[s].data();
            for (std::uint32_t j = j0; j < j1; ++j) wake_[j] |= wf[j - base];
          }
        }
        moved |= integrate_block(i0, i1) ? 1 : 0;
        if (sleep_on) sleep_block(i0, i1, slept, woken);
      }
    if (size == team) {
      split_[0].seconds[me] += t_forces - t_start;
      split_[1].seconds[me] += omp_get_wtime() - t_update;
    }
    if (me == 0) granted = size;
  }
  if (granted == team)
    for (auto& sp : split_) rebalance_split(sp, blocks);
  if (moved) need_rebuild_ = true;
  sleeps_ += slept;
  wakes_ += woken;
  sleep_rebase_ = slept + woken > 0;
  last_contacts_ = contacts;
  last_wall_contacts_ = wall_contacts;
  last_max_overlap_ = max_ov;
}

void System::rebalance_split(Split& sp, int blocks) {
  const int team = static_cast<int>(sp.seconds.size());
  if (team < 2 || ++sp.steps < kSplitWindow) return;
  // Move each boundary by at most one block per window, towards the faster neighbour, and only
  // when the slower one is behind by more than one of its blocks: a move changes the difference
  // by about two blocks, so a balanced split stays put instead of swinging.
  const double step = 1.0 / blocks;
  for (int v = 1; v < team; ++v) {
    const int left = sp.first[v] - sp.first[v - 1];
    const int right = sp.first[v + 1] - sp.first[v];
    const double tl = sp.seconds[v - 1], tr = sp.seconds[v];
    if (tl - tr > tl / left && left > 1)
      sp.at[v] = std::max(sp.at[v - 1], sp.at[v] - step);
    else if (tr - tl > tr / right && right > 1)
      sp.at[v] = std::min(sp.at[v + 1], sp.at[v] + step);
  }
  std::fill(sp.seconds.begin(), sp.seconds.end(), 0.0);
  sp.steps = 0;
}

}  // namespace fracopt::dem
