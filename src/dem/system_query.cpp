// Diagnostics, contacts and clusters read from the current state.
#include <cmath>
#include <numeric>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

std::vector<ContactInfo> System::contacts() const {
  std::vector<ContactInfo> out;
  const std::size_t listed = nb_start_.empty() ? 0 : nb_start_.size() - 1;
  for (std::size_t i = 0; i < listed && i < pa_.size(); ++i)
    for (std::uint32_t k = nb_start_[i]; k < nb_start_[i + 1]; ++k) {
      const std::uint32_t j = nb_j_[k];
      const double dx = pa_.x[i] - pa_.x[j], dy = pa_.y[i] - pa_.y[j], dz = pa_.z[i] - pa_.z[j];
      const double d = pa_.radius[i] + pa_.radius[j] - std::sqrt(dx * dx + dy * dy + dz * dz);
      if (d > 0) out.push_back({static_cast<std::uint32_t>(i), j, pa_.id[i], pa_.id[j], d});
    }
  return out;
}

Clusters System::clusters() const {
  const std::size_t n = pa_.size();
  std::vector<std::uint32_t> parent(n);
  std::iota(parent.begin(), parent.end(), 0u);
  auto find = [&](std::uint32_t a) {
    while (parent[a] != a) a = parent[a] = parent[parent[a]];
    return a;
  };
  if (p_.adhesion.enabled && p_.adhesion.k > 0)
    for (const auto& c : contacts()) {
      if (0.5 * (p_ratio_[c.i] + p_ratio_[c.j]) <= 0) continue;
      const std::uint32_t a = find(c.i), b = find(c.j);
      if (a != b) parent[std::max(a, b)] = std::min(a, b);
    }
  Clusters out;
  out.label.assign(n, 0);
  std::vector<std::uint32_t> root_label(n, UINT32_MAX);
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint32_t r = find(static_cast<std::uint32_t>(i));
    if (root_label[r] == UINT32_MAX) {
      root_label[r] = static_cast<std::uint32_t>(out.sizes.size());
      out.sizes.push_back(0);
    }
    out.label[i] = root_label[r];
    ++out.sizes[root_label[r]];
  }
  return out;
}

Diagnostics System::diagnostics() const {
  Diagnostics d;
  d.max_overlap_ratio = last_max_overlap_;
  d.contacts = last_contacts_;
  d.wall_contacts = last_wall_contacts_;
  for (std::size_t i = 0; i < pa_.size(); ++i) {
    const double m = pa_.mass[i], r = pa_.radius[i];
    const double v2 = pa_.vx[i] * pa_.vx[i] + pa_.vy[i] * pa_.vy[i] + pa_.vz[i] * pa_.vz[i];
    const double w2 = pa_.wx[i] * pa_.wx[i] + pa_.wy[i] * pa_.wy[i] + pa_.wz[i] * pa_.wz[i];
    d.kinetic_energy += 0.5 * m * v2;
    d.rotational_energy += 0.5 * 0.4 * m * r * r * w2;
    if (!std::isfinite(v2) || !std::isfinite(pa_.x[i] + pa_.y[i] + pa_.z[i])) d.finite = false;
  }
  return d;
}

std::array<double, 3> System::contact_history(std::uint64_t id_a, std::uint64_t id_b) const {
  const std::size_t listed = nb_start_.empty() ? 0 : nb_start_.size() - 1;
  for (std::size_t i = 0; i < listed; ++i)
    for (std::uint32_t k = nb_start_[i]; k < nb_start_[i + 1]; ++k) {
      const std::uint32_t j = nb_j_[k];
      const bool fwd = pa_.id[i] == id_a && pa_.id[j] == id_b;
      const bool rev = pa_.id[i] == id_b && pa_.id[j] == id_a;
      if (!fwd && !rev) continue;
      const double s = fwd ? 1.0 : -1.0;
      return {s * hxi_[0][k], s * hxi_[1][k], s * hxi_[2][k]};
    }
  return {0, 0, 0};
}

}  // namespace fracopt::dem
