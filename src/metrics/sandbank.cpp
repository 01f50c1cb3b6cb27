#include "fracopt/metrics/sandbank.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <utility>
#include <vector>

namespace fracopt::metrics {
namespace {

void check(const ParticleView& p, std::span<const std::uint8_t> settled, const ColumnGrid& g,
           const SandbankOptions& o) {
  const std::size_t n = p.size();
  if (p.y.size() != n || p.z.size() != n || p.radius.size() != n || settled.size() != n)
    throw std::invalid_argument(
        "compute_sandbank: particle spans and settled flags differ in length");
  if (!(g.dx_m > 0.0) || g.nx == 0 || !(g.width_m > 0.0))
    throw std::invalid_argument("compute_sandbank: grid needs dx_m > 0, nx > 0, width_m > 0");
  if (!(o.packed_solid_fraction > 0.0 && o.packed_solid_fraction <= 1.0))
    throw std::invalid_argument("compute_sandbank: packed_solid_fraction must be in (0, 1]");
  if (!(o.min_layers >= 0.0))
    throw std::invalid_argument("compute_sandbank: min_layers must be >= 0");
  if (!(o.particle_diameter_m >= 0.0))
    throw std::invalid_argument("compute_sandbank: particle_diameter_m must be >= 0");
  if (!(o.reference_volume_m3 >= 0.0) || !std::isfinite(o.reference_volume_m3))
    throw std::invalid_argument("compute_sandbank: reference_volume_m3 must be finite and >= 0");
}

// The outline over columns gl..gr. The envelope is the level water would stand at if poured over
// the bank and held only by its own pillars ("trapped water"): each column rises to the lower of
// the highest column on its left and the highest on its right, so a channel between two pillars
// is filled to the lower pillar's top and counts as pore, and a pillar's flank is not.
std::vector<double> outline(const std::vector<double>& h, std::size_t gl, std::size_t gr,
                            BankOutline rule) {
  std::vector<double> out(h.size(), 0.0);
  if (rule == BankOutline::kColumns) {
    for (std::size_t j = gl; j <= gr; ++j) out[j] = h[j];
    return out;
  }
  double left = 0.0;
  for (std::size_t j = gl; j <= gr; ++j) {
    left = std::max(left, h[j]);
    out[j] = left;
  }
  double right = 0.0;
  for (std::size_t j = gr + 1; j-- > gl;) {
    right = std::max(right, h[j]);
    out[j] = std::min(out[j], right);
  }
  return out;
}

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

std::vector<std::uint8_t> settled_copy(std::span<const std::uint8_t> settled) {
  return {settled.begin(), settled.end()};
}

// Settled grains linked to the floor by touching settled grains: a breadth-first search over a
// hash of cells one contact distance wide. Touching: centre distance ≤ r_i + r_j + tol, and on the
// floor: y − r − floor ≤ tol, with tol a tenth of the diameter d (resting and adhered grains
// overlap by far less; a grain a tenth of a diameter away is not holding on).
std::vector<std::uint8_t> floor_linked(const ParticleView& p, std::span<const std::uint8_t> settled,
                                       double floor_y, double d) {
  const std::size_t n = p.size();
  std::vector<std::uint8_t> linked(n, 0);
  std::vector<std::size_t> ids;
  double r_max = 0.0;
  for (std::size_t i = 0; i < n; ++i)
    if (settled[i]) {
      ids.push_back(i);
      r_max = std::max(r_max, p.radius[i]);
    }
  if (ids.empty()) return linked;
  const double tol = 0.1 * d;
  const double h = 2.0 * r_max + tol;
  auto cell = [&](std::size_t i, int axis) {
    const double v = axis == 0 ? p.x[i] : axis == 1 ? p.y[i] : p.z[i];
    return static_cast<std::int64_t>(std::floor(v / h));
  };
  auto key = [](std::int64_t cx, std::int64_t cy, std::int64_t cz) {
    // 21 bits per axis: cells of a slot are far fewer than 2^20 along any axis.
    const std::int64_t m = (std::int64_t{1} << 21) - 1;
    return ((cx & m) << 42) | ((cy & m) << 21) | (cz & m);
  };
  std::vector<std::pair<std::int64_t, std::size_t>> table;
  table.reserve(ids.size());
  for (const std::size_t i : ids) table.emplace_back(key(cell(i, 0), cell(i, 1), cell(i, 2)), i);
  std::sort(table.begin(), table.end());

  std::vector<std::size_t> queue;
  for (const std::size_t i : ids)
    if (p.y[i] - p.radius[i] - floor_y <= tol) {
      linked[i] = 1;
      queue.push_back(i);
    }
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const std::size_t i = queue[head];
    const std::int64_t cx = cell(i, 0), cy = cell(i, 1), cz = cell(i, 2);
    for (std::int64_t ox = -1; ox <= 1; ++ox)
      for (std::int64_t oy = -1; oy <= 1; ++oy)
        for (std::int64_t oz = -1; oz <= 1; ++oz) {
          const std::int64_t k = key(cx + ox, cy + oy, cz + oz);
          auto it = std::lower_bound(table.begin(), table.end(), std::make_pair(k, std::size_t{0}));
          for (; it != table.end() && it->first == k; ++it) {
            const std::size_t j = it->second;
            if (linked[j]) continue;
            const double dx = p.x[i] - p.x[j], dy = p.y[i] - p.y[j], dz = p.z[i] - p.z[j];
            const double reach = p.radius[i] + p.radius[j] + tol;
            if (dx * dx + dy * dy + dz * dz <= reach * reach) {
              linked[j] = 1;
              queue.push_back(j);
            }
          }
        }
  }
  return linked;
}

}  // namespace

Sandbank compute_sandbank(const ParticleView& p, std::span<const std::uint8_t> settled,
                          const ColumnGrid& g, const SandbankOptions& o) {
  check(p, settled, g, o);
  Sandbank b;
  b.columns_x_m.resize(g.nx);
  b.height_m.assign(g.nx, 0.0);
  b.outline_m.assign(g.nx, 0.0);
  b.reference_volume_m3 = o.reference_volume_m3;
  for (std::size_t j = 0; j < g.nx; ++j) b.columns_x_m[j] = g.x0_m + (j + 0.5) * g.dx_m;

  // A particle belongs to the column holding its centre; its whole volume counts there.
  std::vector<std::ptrdiff_t> column(p.size(), -1);
  std::vector<double> column_volume(g.nx, 0.0);
  std::vector<std::vector<std::size_t>> members(g.nx);
  double radius_sum = 0.0;
  std::size_t off_grid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!settled[i]) continue;
    const double s = std::floor((p.x[i] - g.x0_m) / g.dx_m);
    if (!(s >= 0.0 && s < static_cast<double>(g.nx))) {
      ++off_grid;
      continue;
    }
    members[static_cast<std::size_t>(s)].push_back(i);
    b.settled_volume_m3 += sphere_volume(p.radius[i]);
    radius_sum += p.radius[i];
    ++b.settled_count;
  }
  if (off_grid > 0)
    b.diagnostics.push_back(std::to_string(off_grid) +
                            " settled particles lie outside the bank columns and are ignored");

  b.diameter_threshold_m = o.particle_diameter_m > 0.0 ? o.particle_diameter_m
                           : b.settled_count > 0       ? 2.0 * radius_sum / b.settled_count
                                                       : 0.0;
  const double d = b.diameter_threshold_m;

  // The bank rests on the floor: a settled grain belongs to it when a chain of touching settled
  // grains links it to the floor. Grains held on the fracture faces with no such chain are not
  // sandbank and would otherwise set H_j (docs/metrics.md, "floor-connected"). Arches over a
  // channel stay: they are linked sideways.
  const std::vector<std::uint8_t> linked =
      o.floor_connected ? floor_linked(p, settled, g.floor_y_m, d) : settled_copy(settled);
  for (std::size_t j = 0; j < g.nx; ++j) {
    for (const std::size_t i : members[j]) {
      if (!linked[i]) {
        ++b.detached_count;
        continue;
      }
      b.height_m[j] = std::max(b.height_m[j], p.y[i] + p.radius[i] - g.floor_y_m);
      column[i] = static_cast<std::ptrdiff_t>(j);
      column_volume[j] += sphere_volume(p.radius[i]);
    }
  }
  if (b.detached_count > 0)
    b.diagnostics.push_back(
        std::to_string(b.detached_count) +
        " settled particles touch no chain of settled grains down to the floor "
        "(held on the fracture faces, not resting on the bank) and are not bank");
  // A column is bank only when it holds min_layers packed layers of its footprint: a few
  // scattered settled grains are not a sandbank, and without this rule five grains gave
  // C = 0.999 (docs/metrics.md, "minimum bank").
  b.min_column_volume_m3 = o.min_layers * o.packed_solid_fraction * g.dx_m * g.width_m * d;
  std::size_t sparse = 0;
  std::vector<double> tall;  // heights of bank columns above d, for the plateau
  for (std::size_t j = 0; j < g.nx; ++j) {
    if (b.settled_count == 0 || !(b.height_m[j] > d)) continue;
    if (column_volume[j] < b.min_column_volume_m3) {
      ++sparse;
      continue;
    }
    if (b.left_column < 0) b.left_column = static_cast<std::ptrdiff_t>(j);
    b.right_column = static_cast<std::ptrdiff_t>(j);
    tall.push_back(b.height_m[j]);
  }
  if (sparse > 0) {
    std::ostringstream msg;
    msg << sparse << " columns higher than one particle diameter hold less than the minimum bank ("
        << b.min_column_volume_m3 << " m3 of grains) and are not bank";
    b.diagnostics.push_back(msg.str());
  }
  if (b.left_column < 0) {
    b.diagnostics.push_back(
        "no sandbank: no column is higher than one particle diameter and holds one packed layer; "
        "pore volume ratio set to 0");
    return b;
  }
  b.has_bank = true;
  const auto gl = static_cast<std::size_t>(b.left_column);
  const auto gr = static_cast<std::size_t>(b.right_column);
  b.left_m = g.x0_m + gl * g.dx_m;
  b.right_m = g.x0_m + (gr + 1) * g.dx_m;
  b.length_m = b.right_m - b.left_m;
  b.outline_m = outline(b.height_m, gl, gr, o.outline);
  double height_sum = 0.0, outline_sum = 0.0;
  for (std::size_t j = gl; j <= gr; ++j) {
    height_sum += b.height_m[j];
    outline_sum += b.outline_m[j];
    b.max_height_m = std::max(b.max_height_m, b.height_m[j]);
    b.particle_volume_m3 += column_volume[j];
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (column[i] >= b.left_column && column[i] <= b.right_column) ++b.bank_particle_count;
  b.column_volume_m3 = g.dx_m * g.width_m * height_sum;
  b.volume_m3 = g.dx_m * g.width_m * outline_sum;

  std::sort(tall.begin(), tall.end());
  const std::size_t m = tall.size();
  b.equilibrium_height_m = m % 2 == 1 ? tall[m / 2] : 0.5 * (tall[m / 2 - 1] + tall[m / 2]);

  b.pore_volume_ratio = 1.0 - b.particle_volume_m3 / (b.volume_m3 * o.packed_solid_fraction);
  b.pore_volume_m3 = b.volume_m3 - b.particle_volume_m3 / o.packed_solid_fraction;
  b.pore_score = b.pore_volume_m3 / (b.volume_m3 + o.reference_volume_m3);
  if (b.pore_volume_ratio < 0.0) {
    std::ostringstream msg;
    msg << "pore volume ratio " << b.pore_volume_ratio
        << " < 0: the bank's solid fraction V_p/V_t = " << b.particle_volume_m3 / b.volume_m3
        << " exceeds packed_solid_fraction " << o.packed_solid_fraction << " (reported unclamped)";
    b.diagnostics.push_back(msg.str());
  }
  return b;
}

double placed_fraction(double settled_volume_m3, double injected_volume_m3) {
  return injected_volume_m3 > 0.0 ? settled_volume_m3 / injected_volume_m3 : 0.0;
}

}  // namespace fracopt::metrics
