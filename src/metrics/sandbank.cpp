#include "fracopt/metrics/sandbank.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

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
}

double sphere_volume(double r) {
  return 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

}  // namespace

Sandbank compute_sandbank(const ParticleView& p, std::span<const std::uint8_t> settled,
                          const ColumnGrid& g, const SandbankOptions& o) {
  check(p, settled, g, o);
  Sandbank b;
  b.columns_x_m.resize(g.nx);
  b.height_m.assign(g.nx, 0.0);
  for (std::size_t j = 0; j < g.nx; ++j) b.columns_x_m[j] = g.x0_m + (j + 0.5) * g.dx_m;

  // A particle belongs to the column holding its centre; its whole volume counts there.
  std::vector<std::ptrdiff_t> column(p.size(), -1);
  std::vector<double> column_volume(g.nx, 0.0);
  double radius_sum = 0.0;
  std::size_t off_grid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    if (!settled[i]) continue;
    const double s = std::floor((p.x[i] - g.x0_m) / g.dx_m);
    if (!(s >= 0.0 && s < static_cast<double>(g.nx))) {
      ++off_grid;
      continue;
    }
    const auto j = static_cast<std::size_t>(s);
    column[i] = static_cast<std::ptrdiff_t>(j);
    b.height_m[j] = std::max(b.height_m[j], p.y[i] + p.radius[i] - g.floor_y_m);
    const double v = sphere_volume(p.radius[i]);
    column_volume[j] += v;
    b.settled_volume_m3 += v;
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
  double height_sum = 0.0;
  for (std::size_t j = gl; j <= gr; ++j) {
    height_sum += b.height_m[j];
    b.max_height_m = std::max(b.max_height_m, b.height_m[j]);
    b.particle_volume_m3 += column_volume[j];
  }
  for (std::size_t i = 0; i < p.size(); ++i)
    if (column[i] >= b.left_column && column[i] <= b.right_column) ++b.bank_particle_count;
  b.volume_m3 = g.dx_m * g.width_m * height_sum;

  std::sort(tall.begin(), tall.end());
  const std::size_t m = tall.size();
  b.equilibrium_height_m = m % 2 == 1 ? tall[m / 2] : 0.5 * (tall[m / 2 - 1] + tall[m / 2]);

  b.pore_volume_ratio = 1.0 - b.particle_volume_m3 / (b.volume_m3 * o.packed_solid_fraction);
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
