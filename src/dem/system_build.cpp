// Neighbour-list rebuild: re-sort particles by cell, rebuild the half list, carry the contact
// history over by particle identity.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <immintrin.h>
#include <limits>

#include <omp.h>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

namespace {

constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();

// A step's work per particle, per list entry and per touching contact, for balancing the thread
// blocks. Measured on the calibration scene at 0.15 s (perf self time over the counts of 2 400
// particles, 1 900 list entries, 1 600 contacts; one thread): a touching contact's law and
// scatter cost about 3.5 list-entry checks, a particle's update and wall test about 2.8.
constexpr double kEntryWork = 1.0, kContactWork = 3.5, kParticleWork = 2.8;

// At most this many force blocks (Params::block_particles each, at least one block). Several
// blocks per thread let the threads' split move by less than a thread's share; a block's law
// scratch stays in cache; each block boundary costs a zeroed and summed buffer about one cell
// column long. The count depends on n alone, so the result does not depend on the threads.
constexpr std::size_t kMaxBlocks = 64;

}  // namespace

void System::rebuild(const std::vector<std::uint32_t>* drop) {
  const auto t_start = std::chrono::steady_clock::now();
  const std::size_t n_old = pa_.size();
  const bool epsd2 = p_.rolling == physics::RollingModel::kEpsd2;
  // Threads for the build's phases; every phase gives the same result for any count.
  const int nb = std::max(1, std::min(p_.threads, static_cast<int>(n_old / 256) + 1));

  // 1. Each particle's cell (kGone for dropped ones).
  const int nx = ncell_[0], ny = ncell_[1], nz = ncell_[2];
  const double inv[3] = {nx / p_.box[0], ny / p_.box[1], nz / p_.box[2]};
  const std::size_t ncells = static_cast<std::size_t>(nx) * ny * nz;
  {
    auto c = [](double v, double s, int m) {
      const int k = static_cast<int>(std::floor(v * s));
      return static_cast<std::size_t>(std::clamp(k, 0, m - 1));
    };
    cell_of_.resize(n_old);
    const double* px = pa_.x.data();
    const double* py = pa_.y.data();
    const double* pz = pa_.z.data();
#pragma omp parallel for num_threads(nb) schedule(static)
    for (std::size_t i = 0; i < n_old; ++i)
      cell_of_[i] = static_cast<std::uint32_t>(
          (c(px[i], inv[0], nx) * ny + c(py[i], inv[1], ny)) * nz + c(pz[i], inv[2], nz));
    if (drop)
      for (std::uint32_t i : *drop)
        if (i < n_old) cell_of_[i] = kGone;
    // The grains that left through an open face since the last build go with this one.
    for (std::uint32_t i : parked_)
      if (i < n_old) cell_of_[i] = kGone;
  }

  // 2. Counting sort by cell. Thread t owns a contiguous range of cells: it counts its cells'
  // particles, offsets its prefix sum by the lower ranges' totals and places its particles in
  // increasing old index, so the order is the serial one. The grid has far more cells than
  // particles (x-major, mostly empty above the bed): its arrays are reused, not reallocated.
  cell_start_.resize(ncells + 1);
  cell_pos_.resize(ncells);
  range_total_.assign(nb, 0);
  const bool sort_now = drop != nullptr || !parked_.empty() ||
                        n_old != (nb_start_.empty() ? 0 : nb_start_.size() - 1) ||
                        p_.sort_every <= 1 ||
                        rebuilds_since_sort_ + 1 >= static_cast<std::size_t>(p_.sort_every);
#pragma omp parallel num_threads(nb)
  {
    // Ranges by the team actually granted (it may be smaller than asked).
    const int t = omp_get_thread_num(), team = omp_get_num_threads();
    const std::size_t c0 = ncells * t / team, c1 = ncells * (t + 1) / team;
    std::uint32_t* cnt = cell_start_.data();
    if (t == 0) cnt[0] = 0;
    std::fill(cnt + c0 + 1, cnt + c1 + 1, 0u);
    for (std::size_t i = 0; i < n_old; ++i) {
      const std::uint32_t c = cell_of_[i];
      if (c >= c0 && c < c1) ++cnt[c + 1];
    }
    std::uint32_t acc = 0;
    for (std::size_t c = c0; c < c1; ++c) {
      acc += cnt[c + 1];
      cnt[c + 1] = acc;
    }
    range_total_[t] = acc;
#pragma omp barrier
    std::uint32_t offset = 0;
    for (int s = 0; s < t; ++s) offset += range_total_[s];
    for (std::size_t c = c0; c < c1; ++c) cnt[c + 1] += offset;
#pragma omp barrier
    if (sort_now) {
      std::copy(cnt + c0, cnt + c1, cell_pos_.data() + c0);
      std::uint32_t* order = nullptr;
#pragma omp single
      order_.resize(cnt[ncells]);
      order = order_.data();
      for (std::size_t i = 0; i < n_old; ++i) {
        const std::uint32_t c = cell_of_[i];
        if (c >= c0 && c < c1) order[cell_pos_[c]++] = static_cast<std::uint32_t>(i);
      }
    }
  }
  const std::size_t n = cell_start_[ncells];
  if (sort_now) {
    rebuilds_since_sort_ = 0;
  } else {
    // Keep the order and only compact.
    order_.resize(n);
    std::uint32_t k = 0;
    for (std::size_t i = 0; i < n_old; ++i)
      if (cell_of_[i] != kGone) order_[k++] = static_cast<std::uint32_t>(i);
    ++rebuilds_since_sort_;
  }

  // 3. Move the particles.
  {
    bool identity = n == n_old;
    for (std::size_t k = 0; identity && k < n; ++k) identity = order_[k] == k;
    if (!identity) {
      pa_.permute(order_, p_.threads);
      std::vector<double> tmp(n);
      for (std::size_t k = 0; k < n; ++k) tmp[k] = p_ratio_[order_[k]];
      p_ratio_.resize(n);
      for (std::size_t k = 0; k < n; ++k) p_ratio_[k] = tmp[k];
    }
  }

  // 4. The half list: every j > i within R_i + R_j + skin, over the neighbouring cells. The old
  // list is kept aside; each new entry looks its history up there by the pair's old indices (the
  // owner is the smaller old index; the sign flips when the owner changes).
  std::swap(old_start_, nb_start_);
  std::swap(old_j_, nb_j_);
  for (int c = 0; c < 3; ++c) {
    std::swap(old_hxi_[c], hxi_[c]);
    std::swap(old_hroll_[c], hroll_[c]);
  }
  const std::size_t listed = old_start_.empty() ? 0 : old_start_.size() - 1;
  const double* x = pa_.x.data();
  const double* y = pa_.y.data();
  const double* z = pa_.z.data();
  const double* rad = pa_.radius.data();
  const std::uint32_t* order = order_.data();
  const std::uint32_t* cell = cell_of_.data();
  nb_start_.assign(n + 1, 0);
  if (!sort_now) {
    // Cell members by new index: a counting sort of the new indices.
    member_.resize(n);
    cell_pos_.assign(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      member_[cell_pos_[cell[order[k]]]++] = static_cast<std::uint32_t>(k);
  }
  // Threads build contiguous ranges of i into their own buffers, concatenated in range order:
  // the list is the same for any thread count.
  if (static_cast<int>(parts_.size()) < nb) parts_.resize(nb);
  const std::uint32_t* ostart = old_start_.data();
  const std::uint32_t* oj = old_j_.data();
  const double* oh[6] = {old_hxi_[0].data(),   old_hxi_[1].data(),   old_hxi_[2].data(),
                         old_hroll_[0].data(), old_hroll_[1].data(), old_hroll_[2].data()};
  const int nh = epsd2 ? 6 : 3;
#pragma omp parallel for num_threads(nb) schedule(static, 1)
  for (int t = 0; t < nb; ++t) {
    BuildPart& pt = parts_[t];
    pt.j.clear();
    for (auto& h : pt.h) h.clear();
    const std::uint32_t a0 = static_cast<std::uint32_t>(n * t / nb);
    const std::uint32_t a1 = static_cast<std::uint32_t>(n * (t + 1) / nb);
    for (std::uint32_t i = a0; i < a1; ++i) {
      const std::uint32_t c0 = cell[order[i]];
      const int iz = static_cast<int>(c0 % nz), iy = static_cast<int>((c0 / nz) % ny),
                ix = static_cast<int>(c0 / (static_cast<std::size_t>(nz) * ny));
      const std::size_t before = pt.j.size();
      if (sort_now) {
        // Sorted by cell (x, y, z slowest to fastest), so every j > i lies in i's cell or a
        // later one: the forward half stencil, each (x, y) column's three z cells one
        // contiguous index range.
        const int zlo = std::max(iz - 1, 0), zhi = std::min(iz + 1, nz - 1);
        constexpr int kCols[5][2] = {{0, 0}, {0, 1}, {1, -1}, {1, 0}, {1, 1}};
        for (const auto& ab : kCols) {
          const int jx = ix + ab[0], jy = iy + ab[1];
          if (jx >= nx || jy < 0 || jy >= ny) continue;
          const std::size_t col = (static_cast<std::size_t>(jx) * ny + jy) * nz;
          std::uint32_t q0 = cell_start_[col + zlo];
          const std::uint32_t q1 = cell_start_[col + zhi + 1];
          if (ab[0] == 0 && ab[1] == 0) q0 = i + 1;
          const double xi = x[i], yi = y[i], zi = z[i], ri = rad[i];
          if (q1 <= q0) continue;
          std::size_t cnt = pt.j.size();
          pt.j.reserve(cnt + (q1 - q0) + 8);
          std::uint32_t* out = pt.j.data();
          std::uint32_t j = q0;
#if defined(__AVX512F__) && defined(__AVX512VL__)
          // The candidates are contiguous: eight at a time, plain loads, the passing indices
          // compressed in a register and stored full width (room for eight reserved above).
          const __m512d vxi = _mm512_set1_pd(xi), vyi = _mm512_set1_pd(yi),
                        vzi = _mm512_set1_pd(zi), vri = _mm512_set1_pd(ri),
                        vskin = _mm512_set1_pd(skin_);
          const __m256i lane = _mm256_setr_epi32(0, 1, 2, 3, 4, 5, 6, 7);
          for (; j < q1; j += 8) {
            const std::uint32_t left = q1 - j;
            const __mmask8 live =
                left >= 8 ? static_cast<__mmask8>(0xFF) : static_cast<__mmask8>((1u << left) - 1);
            const __m512d dx = _mm512_sub_pd(vxi, _mm512_maskz_loadu_pd(live, x + j));
            const __m512d dy = _mm512_sub_pd(vyi, _mm512_maskz_loadu_pd(live, y + j));
            const __m512d dz = _mm512_sub_pd(vzi, _mm512_maskz_loadu_pd(live, z + j));
            const __m512d cut =
                _mm512_add_pd(_mm512_add_pd(vri, _mm512_maskz_loadu_pd(live, rad + j)), vskin);
            const __m512d d2 =
                _mm512_fmadd_pd(dz, dz, _mm512_fmadd_pd(dy, dy, _mm512_mul_pd(dx, dx)));
            const __mmask8 m =
                _mm512_mask_cmp_pd_mask(live, d2, _mm512_mul_pd(cut, cut), _CMP_LT_OQ);
            const __m256i jj = _mm256_add_epi32(_mm256_set1_epi32(static_cast<int>(j)), lane);
            _mm256_storeu_si256(reinterpret_cast<__m256i*>(out + cnt),
                                _mm256_maskz_compress_epi32(m, jj));
            cnt += static_cast<std::uint32_t>(__builtin_popcount(m));
          }
#endif
          for (; j < q1; ++j) {
            const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
            const double cut = ri + rad[j] + skin_;
            out[cnt] = j;
            cnt += dx * dx + dy * dy + dz * dz < cut * cut ? 1 : 0;
          }
          pt.j.resize_for_overwrite(cnt);
        }
      } else
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            for (int d = -1; d <= 1; ++d) {
              const int jx = ix + a, jy = iy + b, jz = iz + d;
              if (jx < 0 || jx >= nx || jy < 0 || jy >= ny || jz < 0 || jz >= nz) continue;
              const std::size_t c1 = (static_cast<std::size_t>(jx) * ny + jy) * nz + jz;
              for (std::uint32_t q = cell_start_[c1]; q < cell_start_[c1 + 1]; ++q) {
                const std::uint32_t j = member_[q];
                if (j <= i) continue;
                const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
                const double cut = rad[i] + rad[j] + skin_;
                if (dx * dx + dy * dy + dz * dz < cut * cut) pt.j.push_back(j);
              }
            }
      const std::uint32_t oi = order[i];
      for (std::size_t e = before; e < pt.j.size(); ++e) {
        const std::uint32_t oj_ = order[pt.j[e]];
        const std::uint32_t lo = std::min(oi, oj_), hi = std::max(oi, oj_);
        double hv[6] = {0, 0, 0, 0, 0, 0};
        if (hi < listed)
          for (std::uint32_t q = ostart[lo]; q < ostart[lo + 1]; ++q) {
            if (oj[q] != hi) continue;
            bool has = false;
            for (int c = 0; c < nh; ++c) has |= oh[c][q] != 0.0;
            // Untouched histories stay +0 (a sign flip of zero would be -0).
            if (has) {
              const double s = oi < oj_ ? 1.0 : -1.0;
              for (int c = 0; c < nh; ++c) hv[c] = s * oh[c][q];
            }
            break;
          }
        for (int c = 0; c < nh; ++c) pt.h[c].push_back(hv[c]);
      }
      nb_start_[i + 1] = static_cast<std::uint32_t>(pt.j.size() - before);
    }
  }
  for (std::size_t i = 0; i < n; ++i) nb_start_[i + 1] += nb_start_[i];
  const std::size_t total = nb_start_[n];
  const std::size_t blocks =
      std::clamp<std::size_t>(n / std::max<std::size_t>(p_.block_particles, 8), 1, kMaxBlocks);
  nb_j_.resize(total);
  nb_i_.resize(total);
  nb_live_.resize(total);
  work_.resize(n + 1);
  work_[0] = 0.0;
  for (int c = 0; c < 3; ++c) {
    hxi_[c].resize(total);
    hroll_[c].resize(epsd2 ? total : 0);
  }
  double* xr = pa_.x_ref.data();
  double* yr = pa_.y_ref.data();
  double* zr = pa_.z_ref.data();
#pragma omp parallel for num_threads(nb) schedule(static, 1)
  for (int t = 0; t < nb; ++t) {
    const BuildPart& pt = parts_[t];
    const std::uint32_t a0 = static_cast<std::uint32_t>(n * t / nb);
    const std::uint32_t a1 = static_cast<std::uint32_t>(n * (t + 1) / nb);
    const std::size_t off = nb_start_[a0];
    std::copy(pt.j.data(), pt.j.data() + pt.j.size(), nb_j_.data() + off);
    for (std::uint32_t i = a0; i < a1; ++i)
      std::fill(nb_i_.data() + nb_start_[i], nb_i_.data() + nb_start_[i + 1], i);
    for (int c = 0; c < 3; ++c) {
      std::copy(pt.h[c].begin(), pt.h[c].end(), hxi_[c].data() + off);
      if (epsd2) std::copy(pt.h[3 + c].begin(), pt.h[3 + c].end(), hroll_[c].data() + off);
    }
    for (std::size_t e = 0; e < pt.j.size(); ++e) {
      bool has = false;
      for (int c = 0; c < nh; ++c) has |= pt.h[c][e] != 0.0;
      nb_live_[off + e] = has ? 1 : 0;
    }
    // Each particle's share of a step's work, for the force blocks below (few particles: one
    // block).
    for (std::uint32_t i = a0; blocks > 1 && i < a1; ++i) {
      std::uint32_t touching = 0;
      for (std::uint32_t k = nb_start_[i]; k < nb_start_[i + 1]; ++k) touching += nb_live_[k];
      work_[i + 1] =
          kParticleWork + kEntryWork * (nb_start_[i + 1] - nb_start_[i]) + kContactWork * touching;
    }
    // Reference positions for the skin test.
    std::copy(x + a0, x + a1, xr + a0);
    std::copy(y + a0, y + a1, yr + a0);
    std::copy(z + a0, z + a1, zr + a0);
  }

  // 5. Force blocks of equal work (kEntryWork...), not of equal list entries: a contact that
  // touched at the build (a live history) stands for one that will touch. The weights only
  // move the block boundaries, which depend on the particles and the list, not on the threads.
  block_.assign(blocks + 1, 0);
  block_reach_.assign(blocks, 0);
  if (blocks > 1) {
    for (std::size_t i = 0; i < n; ++i) work_[i + 1] += work_[i];
    std::size_t i = 0;
    for (std::size_t b = 1; b < blocks; ++b) {
      const double target = work_[n] * static_cast<double>(b) / static_cast<double>(blocks);
      while (i < n && work_[i] < target) ++i;
      // On a multiple of 8 particles: every column is 64-byte aligned, so the update's vector
      // loads of each block stay on whole cache lines (about 15 % of the update otherwise).
      i = std::min(n, (i + 7) / 8 * 8);
      block_[b] = static_cast<std::uint32_t>(i);
    }
  }
  block_[blocks] = static_cast<std::uint32_t>(n);
  size_block_buffers();
  for (std::size_t b = 0; b < blocks; ++b) {
    std::uint32_t reach = block_[b + 1];
    for (std::uint32_t i = block_[b]; i < block_[b + 1]; ++i)
      if (nb_start_[i + 1] > nb_start_[i]) reach = std::max(reach, nb_j_[nb_start_[i + 1] - 1] + 1);
    block_reach_[b] = reach;
    for (auto& col : foreign_[b]) col.resize(reach - block_[b + 1]);
  }
  parked_.clear();
  parked_flag_.assign(n, 0);
  watch_outlets();
  stale_ = false;
  need_rebuild_ = false;
  ++list_builds_;
  times_.rebuild_s +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t_start).count();
}

}  // namespace fracopt::dem
