#include "fracopt/cfd/coupling.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fracopt/design/errors.hpp"

namespace fracopt::cfd {

Coupling::Coupling(const Fluid& fluid, const CouplingParams& params)
    : grid_(fluid.grid()),
      params_(params),
      depth_averaged_(fluid.params().model == FluidModel::kDepthAveraged),
      gap_(fluid.params().width),
      z_mid_(fluid.params().z_min + 0.5 * fluid.params().width),
      brinkman_length_(fluid.params().width / std::sqrt(12.0)) {
  if (!(params.void_fraction_floor > 0.0 && params.void_fraction_floor < 1.0)) {
    throw InputError("cfd: void fraction floor must lie in (0, 1)");
  }
  params_.threads = std::max(1, params.threads);
}

double Coupling::profile_factor(double z) const {
  if (!depth_averaged_) return 1.0;
  const double s = 2.0 * (z - z_mid_) / gap_;
  return std::max(0.0, 1.5 * (1.0 - s * s));
}

namespace {

/// g(d) / g(h) for a wall at distance d below the half cell h; 1 beyond it.
double near_wall_ratio(double d, double h, double brinkman_length) {
  if (d >= h) return 1.0;
  d = std::max(d, 0.0);
  if (brinkman_length <= 0.0) return d / h;
  return std::expm1(-d / brinkman_length) / std::expm1(-h / brinkman_length);
}

/// Spreads every particle into the per-cell fields `out`: `spread(i, add)` calls
/// `add(field, cell, value)` for particle i. Each chunk of kCouplingChunk particles fills its own
/// buffer; the buffers are then added per cell in chunk order, the cells split among the
/// threads. One chunk gives the bits of a plain serial loop, and no thread count changes them.
template <class Spread>
void spread_in_chunks(std::size_t particles, int cells, int threads, std::vector<double>& buffer,
                      const Spread& spread, std::span<const std::span<double>> out) {
  const int fields = static_cast<int>(out.size());
  const std::size_t chunks =
      std::max<std::size_t>(1, (particles + kCouplingChunk - 1) / kCouplingChunk);
  const std::size_t stride = static_cast<std::size_t>(cells) * fields;
  buffer.assign(chunks * stride, 0.0);
  const int team = static_cast<int>(std::min<std::size_t>(threads, chunks));
#pragma omp parallel for schedule(static) num_threads(team)
  for (std::size_t c = 0; c < chunks; ++c) {
    double* own = buffer.data() + c * stride;
    const auto add = [own, cells](int field, int cell, double v) {
      own[static_cast<std::size_t>(field) * cells + cell] += v;
    };
    const std::size_t i1 = std::min(particles, (c + 1) * kCouplingChunk);
    for (std::size_t i = c * kCouplingChunk; i < i1; ++i) spread(i, add);
  }
  const int sum_team = chunks > 1 ? threads : 1;
#pragma omp parallel for schedule(static) num_threads(sum_team)
  for (int cell = 0; cell < cells; ++cell) {
    for (int f = 0; f < fields; ++f) {
      const std::size_t at = static_cast<std::size_t>(f) * cells + cell;
      double sum = buffer[at];
      for (std::size_t c = 1; c < chunks; ++c) sum += buffer[c * stride + at];
      out[f][cell] = sum;
    }
  }
}

}  // namespace

double Coupling::wall_factor(double y, double z) const {
  const double lambda = depth_averaged_ ? brinkman_length_ : 0.0;
  const double hy = 0.5 * grid_.spacing[1];
  const double y0 = grid_.origin[1];
  const double y1 = y0 + grid_.ny * grid_.spacing[1];
  double f = near_wall_ratio(std::min(y - y0, y1 - y), hy, lambda);
  if (!depth_averaged_) {
    const double hz = 0.5 * grid_.spacing[2];
    const double z0 = grid_.origin[2];
    const double z1 = z0 + grid_.nz * grid_.spacing[2];
    f *= near_wall_ratio(std::min(z - z0, z1 - z), hz, 0.0);
  }
  return f;
}

VoidFractionStats Coupling::void_fraction(const ParticleArrays& p, std::vector<double>& eps) const {
  const int n = grid_.cells();
  std::vector<double> solid(n, 0.0);
  VoidFractionStats stats;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const double r = p.radius[i];
    stats.solid_volume += 4.0 / 3.0 * std::numbers::pi * r * r * r;
  }
  const std::span<double> out[1] = {solid};
  spread_in_chunks(
      p.size(), n, params_.threads, buffer_,
      [&](std::size_t i, const auto& add) {
        const double r = p.radius[i];
        const double vp = 4.0 / 3.0 * std::numbers::pi * r * r * r;
        const Stencil st = trilinear_stencil(grid_, p.x[i], p.y[i], p.z[i]);
        for (int q = 0; q < st.size; ++q) add(0, st.cell[q], st.weight[q] * vp);
      },
      out);
  eps.resize(n);
  const double inv_v = 1.0 / grid_.cell_volume();
  for (int c = 0; c < n; ++c) {
    const double e = 1.0 - solid[c] * inv_v;
    stats.min_raw = std::min(stats.min_raw, e);
    if (e < params_.void_fraction_floor) {
      ++stats.clamped_cells;
      eps[c] = params_.void_fraction_floor;
    } else {
      eps[c] = e;
    }
  }
  return stats;
}

void Coupling::particle_terms(const Fluid& fluid, const ParticleArrays& p,
                              ParticleTerms& out) const {
  const std::size_t np = p.size();
  out.k.resize(np);
  out.shape.resize(np);
  out.void_fraction.resize(np);
  for (int a = 0; a < 3; ++a) {
    out.fluid_velocity[a].resize(np);
    out.fluid_force[a].resize(np);
  }
  // A parcel of cg³ grains takes their drag: the grain's law at the grain's diameter, cg³ times.
  const double cg = params_.coarse_grain;
  const double grains_per_parcel = cg * cg * cg;
  // Each particle writes its own entries only: any split of them gives the same bits.
#pragma omp parallel for schedule(static) num_threads(params_.threads) if (np >= kCouplingChunk)
  for (std::size_t i = 0; i < np; ++i) {
    const FluidSample s = fluid.sample(p.x[i], p.y[i], p.z[i]);
    const double phi = shape_factor(p.y[i], p.z[i]);
    const std::array<double, 3> u{phi * s.velocity[0], phi * s.velocity[1],
                                  depth_averaged_ ? 0.0 : phi * s.velocity[2]};
    const std::array<double, 3> v{p.vx[i], p.vy[i], p.vz[i]};
    const double r = p.radius[i];
    const double vp = 4.0 / 3.0 * std::numbers::pi * r * r * r;
    const std::array<double, 3> f =
        physics::fluid_force(params_.fluid_force, vp, s.pressure_gradient, s.viscous_divergence);
    double slip2 = 0.0;
    for (int a = 0; a < 3; ++a) {
      out.fluid_velocity[a][i] = u[a];
      out.fluid_force[a][i] = f[a];
      slip2 += (u[a] - v[a]) * (u[a] - v[a]);
    }
    const double eps = std::max(s.void_fraction, params_.void_fraction_floor);
    out.void_fraction[i] = eps;
    out.shape[i] = phi;
    out.k[i] = grains_per_parcel *
               physics::drag_coefficient(params_.drag, {eps, std::sqrt(slip2), 2.0 * r / cg,
                                                        params_.fluid_density, params_.viscosity});
  }
}

void Coupling::exchange_fields(const ParticleArrays& p, const ParticleTerms& terms,
                               ExchangeFields& fields) const {
  const int n = grid_.cells();
  fields.reset(n);
  const double inv_v = 1.0 / grid_.cell_volume();
  const std::array<std::span<const double>, 3> v{p.vx, p.vy, p.vz};
  const std::span<double> out[4] = {fields.k, fields.kv[0], fields.kv[1], fields.kv[2]};
  spread_in_chunks(
      p.size(), n, params_.threads, buffer_,
      [&](std::size_t i, const auto& add) {
        const Stencil st = trilinear_stencil(grid_, p.x[i], p.y[i], p.z[i]);
        const double k = terms.k[i];
        for (int q = 0; q < st.size; ++q) {
          const double w = st.weight[q] * inv_v;
          const int c = st.cell[q];
          add(0, c, w * k * terms.shape[i]);
          for (int a = 0; a < 3; ++a) add(1 + a, c, w * k * v[a][i]);
        }
      },
      out);
}

void Coupling::spread_reaction(const ParticleArrays& p, std::span<const double> jx,
                               std::span<const double> jy, std::span<const double> jz, double dt,
                               std::array<std::vector<double>, 3>& force) const {
  const int n = grid_.cells();
  for (int a = 0; a < 3; ++a) force[a].assign(n, 0.0);
  const double scale = -1.0 / (grid_.cell_volume() * dt);
  const std::array<std::span<const double>, 3> j{jx, jy, jz};
  const std::span<double> out[3] = {force[0], force[1], force[2]};
  spread_in_chunks(
      p.size(), n, params_.threads, buffer_,
      [&](std::size_t i, const auto& add) {
        const Stencil st = trilinear_stencil(grid_, p.x[i], p.y[i], p.z[i]);
        for (int q = 0; q < st.size; ++q) {
          const double w = st.weight[q] * scale;
          for (int a = 0; a < 3; ++a) add(a, st.cell[q], w * j[a][i]);
        }
      },
      out);
}

void Coupling::momentum_correction(const Fluid& fluid, const ParticleArrays& p,
                                   std::span<const double> jx, std::span<const double> jy,
                                   std::span<const double> jz, double dt,
                                   std::array<std::vector<double>, 3>& force) const {
  spread_reaction(p, jx, jy, jz, dt, force);
  for (int a = 0; a < 3; ++a) {
    const auto applied = fluid.implicit_exchange_force(a);
    for (std::size_t c = 0; c < force[a].size(); ++c) force[a][c] -= applied[c];
  }
}

}  // namespace fracopt::cfd
