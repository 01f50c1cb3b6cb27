// Neighbour-list rebuild: re-sort particles by cell, rebuild the half list, carry the contact
// history over by particle identity.
#include <algorithm>
#include <cmath>
#include <limits>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

namespace {

constexpr std::uint32_t kGone = std::numeric_limits<std::uint32_t>::max();

struct OldContact {
  std::uint32_t a, b;  // new indices; a owns the history (relative to b)
  double xi[3];
  double roll[3];
};

}  // namespace

void System::rebuild(const std::vector<std::uint32_t>* drop) {
  const std::size_t n_old = pa_.size();
  const std::size_t listed = nb_start_.empty() ? 0 : nb_start_.size() - 1;
  const bool epsd2 = p_.rolling == physics::RollingModel::kEpsd2;

  // 1. Which particles stay, in cell order.
  std::vector<std::uint8_t> keep(n_old, 1);
  if (drop)
    for (std::uint32_t i : *drop)
      if (i < n_old) keep[i] = 0;
  const int nx = ncell_[0], ny = ncell_[1], nz = ncell_[2];
  const double inv[3] = {nx / p_.box[0], ny / p_.box[1], nz / p_.box[2]};
  const std::size_t ncells = static_cast<std::size_t>(nx) * ny * nz;
  auto cell_of = [&](double px, double py, double pz) {
    auto c = [](double v, double s, int m) {
      const int k = static_cast<int>(std::floor(v * s));
      return std::clamp(k, 0, m - 1);
    };
    return (static_cast<std::size_t>(c(px, inv[0], nx)) * ny + c(py, inv[1], ny)) * nz +
           c(pz, inv[2], nz);
  };
  std::vector<std::uint32_t> cell(n_old);
  // The grid has far more cells than particles (x-major, mostly empty above the bed): reuse
  // its arrays instead of allocating them per rebuild.
  cell_start_.assign(ncells + 1, 0);
  std::vector<std::uint32_t>& count = cell_start_;
  for (std::size_t i = 0; i < n_old; ++i) {
    if (!keep[i]) continue;
    cell[i] = static_cast<std::uint32_t>(cell_of(pa_.x[i], pa_.y[i], pa_.z[i]));
    ++count[cell[i] + 1];
  }
  for (std::size_t c = 0; c < ncells; ++c) count[c + 1] += count[c];
  const std::size_t n = count[ncells];
  // Re-sort by cell every sort_every rebuilds (and whenever particles are dropped or added);
  // otherwise keep the order and only compact.
  const bool sort_now = drop != nullptr || n_old != listed || p_.sort_every <= 1 ||
                        rebuilds_since_sort_ + 1 >= static_cast<std::size_t>(p_.sort_every);
  std::vector<std::uint32_t> order(n);
  std::vector<std::uint32_t> new_index(n_old, kGone);
  if (sort_now) {
    cell_pos_.assign(count.begin(), count.end() - 1);
    for (std::size_t i = 0; i < n_old; ++i) {
      if (!keep[i]) continue;
      const std::uint32_t k = cell_pos_[cell[i]]++;
      order[k] = static_cast<std::uint32_t>(i);
      new_index[i] = k;
    }
    rebuilds_since_sort_ = 0;
  } else {
    std::uint32_t k = 0;
    for (std::size_t i = 0; i < n_old; ++i) {
      if (!keep[i]) continue;
      order[k] = static_cast<std::uint32_t>(i);
      new_index[i] = k++;
    }
    ++rebuilds_since_sort_;
  }

  // 2. Contact history of the old list, renamed to new indices (owner = smaller index).
  std::vector<OldContact> old;
  for (std::size_t i = 0; i < listed; ++i) {
    for (std::uint32_t k = nb_start_[i]; k < nb_start_[i + 1]; ++k) {
      const bool has_xi = hxi_[0][k] != 0.0 || hxi_[1][k] != 0.0 || hxi_[2][k] != 0.0;
      const bool has_r =
          epsd2 && (hroll_[0][k] != 0.0 || hroll_[1][k] != 0.0 || hroll_[2][k] != 0.0);
      if (!has_xi && !has_r) continue;
      const std::uint32_t a = new_index[i], b = new_index[nb_j_[k]];
      if (a == kGone || b == kGone) continue;
      const double s = a < b ? 1.0 : -1.0;
      OldContact oc{std::min(a, b),
                    std::max(a, b),
                    {s * hxi_[0][k], s * hxi_[1][k], s * hxi_[2][k]},
                    {0, 0, 0}};
      if (epsd2)
        for (int c = 0; c < 3; ++c) oc.roll[c] = s * hroll_[c][k];
      old.push_back(oc);
    }
  }
  std::vector<std::uint32_t> old_start(n + 1, 0);
  for (const auto& oc : old) ++old_start[oc.a + 1];
  for (std::size_t i = 0; i < n; ++i) old_start[i + 1] += old_start[i];
  std::vector<std::uint32_t> old_sorted(old.size());
  {
    std::vector<std::uint32_t> pos(old_start.begin(), old_start.end() - 1);
    for (std::uint32_t q = 0; q < old.size(); ++q) old_sorted[pos[old[q].a]++] = q;
  }

  // 3. Move the particles.
  {
    bool identity = n == n_old;
    for (std::size_t k = 0; identity && k < n; ++k) identity = order[k] == k;
    if (!identity) {
      pa_.permute(order);
      std::vector<double> tmp(n);
      for (std::size_t k = 0; k < n; ++k) tmp[k] = p_ratio_[order[k]];
      p_ratio_.resize(n);
      for (std::size_t k = 0; k < n; ++k) p_ratio_[k] = tmp[k];
    }
  }

  // 4. The half list: every j > i within R_i + R_j + skin, over the 27 neighbouring cells.
  const double* x = pa_.x.data();
  const double* y = pa_.y.data();
  const double* z = pa_.z.data();
  const double* rad = pa_.radius.data();
  nb_start_.assign(n + 1, 0);
  nb_j_.clear();
  nb_i_.clear();
  for (int c = 0; c < 3; ++c) {
    hxi_[c].clear();
    hroll_[c].clear();
  }
  // Cell members by index (identity after a sort, else a counting sort of the new indices).
  std::vector<std::uint32_t> member(n);
  std::vector<std::uint32_t> new_cell(n);
  for (std::size_t k = 0; k < n; ++k) new_cell[k] = cell[order[k]];
  if (sort_now) {
    for (std::size_t k = 0; k < n; ++k) member[k] = static_cast<std::uint32_t>(k);
  } else {
    cell_pos_.assign(count.begin(), count.end() - 1);
    for (std::size_t k = 0; k < n; ++k)
      member[cell_pos_[new_cell[k]]++] = static_cast<std::uint32_t>(k);
  }
  // Threads build contiguous ranges of i into their own buffers, concatenated in range order:
  // the list is the same for any thread count.
  const int nb = std::max(1, std::min(p_.threads, static_cast<int>(n / 256) + 1));
  struct Part {
    std::vector<std::uint32_t> j;
    std::vector<double> h[6];
  };
  std::vector<Part> parts(nb);
#pragma omp parallel for num_threads(nb) schedule(static, 1)
  for (int t = 0; t < nb; ++t) {
    Part& pt = parts[t];
    const std::uint32_t a0 = static_cast<std::uint32_t>(n * t / nb);
    const std::uint32_t a1 = static_cast<std::uint32_t>(n * (t + 1) / nb);
    for (std::uint32_t i = a0; i < a1; ++i) {
      const std::uint32_t c0 = new_cell[i];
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
          for (std::uint32_t j = q0; j < q1; ++j) {
            const double dx = xi - x[j], dy = yi - y[j], dz = zi - z[j];
            const double cut = ri + rad[j] + skin_;
            if (dx * dx + dy * dy + dz * dz < cut * cut) pt.j.push_back(j);
          }
        }
      } else
        for (int a = -1; a <= 1; ++a)
          for (int b = -1; b <= 1; ++b)
            for (int d = -1; d <= 1; ++d) {
              const int jx = ix + a, jy = iy + b, jz = iz + d;
              if (jx < 0 || jx >= nx || jy < 0 || jy >= ny || jz < 0 || jz >= nz) continue;
              const std::size_t c1 = (static_cast<std::size_t>(jx) * ny + jy) * nz + jz;
              for (std::uint32_t q = cell_start_[c1]; q < cell_start_[c1 + 1]; ++q) {
                const std::uint32_t j = member[q];
                if (j <= i) continue;
                const double dx = x[i] - x[j], dy = y[i] - y[j], dz = z[i] - z[j];
                const double cut = rad[i] + rad[j] + skin_;
                if (dx * dx + dy * dy + dz * dz < cut * cut) pt.j.push_back(j);
              }
            }
      for (std::size_t e = before; e < pt.j.size(); ++e) {
        const std::uint32_t j = pt.j[e];
        double hv[6] = {0, 0, 0, 0, 0, 0};
        for (std::uint32_t q = old_start[i]; q < old_start[i + 1]; ++q) {
          const OldContact& oc = old[old_sorted[q]];
          if (oc.b != j) continue;
          for (int c = 0; c < 3; ++c) {
            hv[c] = oc.xi[c];
            hv[3 + c] = oc.roll[c];
          }
          break;
        }
        for (int c = 0; c < (epsd2 ? 6 : 3); ++c) pt.h[c].push_back(hv[c]);
      }
      nb_start_[i + 1] = static_cast<std::uint32_t>(pt.j.size() - before);
    }
  }
  for (std::size_t i = 0; i < n; ++i) nb_start_[i + 1] += nb_start_[i];
  const std::size_t total = nb_start_[n];
  nb_j_.resize(total);
  nb_i_.resize(total);
  for (int c = 0; c < 3; ++c) {
    hxi_[c].resize(total);
    if (epsd2) hroll_[c].resize(total);
  }
#pragma omp parallel for num_threads(nb) schedule(static, 1)
  for (int t = 0; t < nb; ++t) {
    const Part& pt = parts[t];
    const std::uint32_t a0 = static_cast<std::uint32_t>(n * t / nb);
    const std::uint32_t a1 = static_cast<std::uint32_t>(n * (t + 1) / nb);
    const std::size_t off = nb_start_[a0];
    std::copy(pt.j.begin(), pt.j.end(), nb_j_.data() + off);
    for (std::uint32_t i = a0; i < a1; ++i)
      std::fill(nb_i_.data() + nb_start_[i], nb_i_.data() + nb_start_[i + 1], i);
    for (int c = 0; c < 3; ++c) {
      std::copy(pt.h[c].begin(), pt.h[c].end(), hxi_[c].data() + off);
      if (epsd2) std::copy(pt.h[3 + c].begin(), pt.h[3 + c].end(), hroll_[c].data() + off);
    }
  }

  // 5. Reference positions, thread blocks (balanced by list entries) and their reach.
  for (std::size_t i = 0; i < n; ++i) {
    pa_.x_ref[i] = x[i];
    pa_.y_ref[i] = y[i];
    pa_.z_ref[i] = z[i];
  }
  const int nt = p_.threads;
  block_.assign(nt + 1, 0);
  block_reach_.assign(nt, 0);
  const std::size_t entries = nb_j_.size();
  {
    std::size_t i = 0;
    for (int t = 1; t < nt; ++t) {
      const double target = static_cast<double>(t) / nt;
      while (i < n && (static_cast<double>(nb_start_[i]) + 2.0 * i) <
                          target * (static_cast<double>(entries) + 2.0 * n))
        ++i;
      block_[t] = static_cast<std::uint32_t>(i);
    }
    block_[nt] = static_cast<std::uint32_t>(n);
  }
  for (int t = 0; t < nt; ++t) {
    std::uint32_t reach = block_[t + 1];
    for (std::uint32_t i = block_[t]; i < block_[t + 1]; ++i)
      if (nb_start_[i + 1] > nb_start_[i]) reach = std::max(reach, nb_j_[nb_start_[i + 1] - 1] + 1);
    block_reach_[t] = reach;
    for (auto& col : foreign_[t]) col.resize(n);
  }
  stale_ = false;
  need_rebuild_ = false;
  ++list_builds_;
}

}  // namespace fracopt::dem
