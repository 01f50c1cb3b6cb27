// Random non-overlapping fill and the inlet injector.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <unordered_map>

#include "fracopt/dem/system.hpp"

namespace fracopt::dem {

namespace {

// Portable uniform in [0, 1): the standard distributions are implementation-defined.
double uniform(std::mt19937_64& g) {
  return static_cast<double>(g() >> 11) * 0x1.0p-53;
}

double draw_radius(std::mt19937_64& g, double mean, double spread, double r_max) {
  if (spread <= 0) return std::min(mean, r_max);
  const double u1 = std::max(uniform(g), 1e-300), u2 = uniform(g);
  double s = std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * std::numbers::pi * u2);
  s = std::clamp(s, -3.0, 3.0);
  return std::min(std::max(0.5 * mean, mean * (1.0 + spread * s)), r_max);
}

// A uniform grid of candidate neighbours for overlap tests during placement.
class PlacementGrid {
 public:
  PlacementGrid(double cell, const std::array<double, 3>& lo) : cell_(cell), lo_(lo) {}
  void insert(double x, double y, double z, double r) {
    pts_.push_back({x, y, z, r});
    map_[key(x, y, z)].push_back(static_cast<std::uint32_t>(pts_.size() - 1));
  }
  bool free(double x, double y, double z, double r) const {
    const auto [cx, cy, cz] = coords(x, y, z);
    for (int a = -1; a <= 1; ++a)
      for (int b = -1; b <= 1; ++b)
        for (int c = -1; c <= 1; ++c) {
          const auto it = map_.find(pack(cx + a, cy + b, cz + c));
          if (it == map_.end()) continue;
          for (std::uint32_t q : it->second) {
            const auto& p = pts_[q];
            const double dx = x - p[0], dy = y - p[1], dz = z - p[2], s = r + p[3];
            if (dx * dx + dy * dy + dz * dz < s * s) return false;
          }
        }
    return true;
  }

 private:
  std::array<long, 3> coords(double x, double y, double z) const {
    return {static_cast<long>(std::floor((x - lo_[0]) / cell_)),
            static_cast<long>(std::floor((y - lo_[1]) / cell_)),
            static_cast<long>(std::floor((z - lo_[2]) / cell_))};
  }
  static long long pack(long a, long b, long c) {
    return ((static_cast<long long>(a) + 1048576) << 42) ^
           ((static_cast<long long>(b) + 1048576) << 21) ^ (static_cast<long long>(c) + 1048576);
  }
  long long key(double x, double y, double z) const {
    const auto [a, b, c] = coords(x, y, z);
    return pack(a, b, c);
  }
  double cell_;
  std::array<double, 3> lo_;
  std::vector<std::array<double, 4>> pts_;
  std::unordered_map<long long, std::vector<std::uint32_t>> map_;
};

}  // namespace

std::size_t System::fill_random(const FillSpec& s) {
  std::mt19937_64 g(s.seed);
  PlacementGrid grid(2.0 * p_.max_radius, {0, 0, 0});
  for (std::size_t i = 0; i < pa_.size(); ++i)
    grid.insert(pa_.x[i], pa_.y[i], pa_.z[i], pa_.radius[i]);
  std::size_t placed = 0;
  for (std::size_t n = 0; n < s.count; ++n) {
    const double r = draw_radius(g, s.radius, s.size_spread, p_.max_radius);
    bool ok = false;
    for (std::size_t t = 0; t < s.max_tries_per_particle && !ok; ++t) {
      double c[3];
      for (int d = 0; d < 3; ++d) c[d] = s.lo[d] + r + uniform(g) * (s.hi[d] - s.lo[d] - 2 * r);
      if (!grid.free(c[0], c[1], c[2], r)) continue;
      ParticleInit pi;
      pi.x = c[0];
      pi.y = c[1];
      pi.z = c[2];
      pi.radius = r;
      pi.age_s = s.age_s;
      add_particle(pi);
      grid.insert(c[0], c[1], c[2], r);
      ok = true;
    }
    if (ok) ++placed;
  }
  return placed;
}

bool System::injector_active(const InjectorSpec& s, double t) {
  const double local = t - s.start_s;
  if (local < 0 || local >= s.duration_s) return false;
  if (!s.pulsed) return true;
  const double period = s.pulse_s + s.gap_s;
  return std::fmod(local, period) < s.pulse_s;
}

double System::injection_rate(const InjectorSpec& s) const {
  const double vp = 4.0 / 3.0 * std::numbers::pi * s.radius * s.radius * s.radius;
  return s.concentration * s.velocity * (s.y_max - s.y_min) * p_.box[2] / vp;
}

void System::set_injector(const InjectorSpec& spec) {
  inj_ = spec;
  has_injector_ = true;
  inj_owed_ = 0;
  inj_rng_.seed(spec.seed);
  inj_next_batch_ = time_;
}

void System::inject() {
  // The owed count grows with the schedule's sand-laden time; batches are placed every
  // interval in the band the slurry has advanced into since the last batch.
  if (injector_active(inj_, time_ - dt_)) inj_owed_ += injection_rate(inj_) * dt_;
  if (time_ + 1e-15 < inj_next_batch_ || inj_owed_ < 1.0) return;
  const double r_mean = inj_.radius;
  const double interval = inj_.interval_s > 0
                              ? inj_.interval_s
                              : (inj_.velocity > 0 ? 2.0 * r_mean / inj_.velocity : 1e30);
  inj_next_batch_ = time_ + interval;
  const double band = std::max(inj_.velocity * interval, 2.0 * r_mean);
  const double r_top = p_.max_radius;
  PlacementGrid grid(2.0 * r_top, {0, 0, 0});
  for (std::size_t i = 0; i < pa_.size(); ++i)
    if (pa_.x[i] < band + 3.0 * r_top) grid.insert(pa_.x[i], pa_.y[i], pa_.z[i], pa_.radius[i]);
  const std::size_t want = static_cast<std::size_t>(inj_owed_);
  std::size_t placed = 0;
  for (std::size_t n = 0; n < want; ++n) {
    const double r = draw_radius(inj_rng_, r_mean, inj_.size_spread, r_top);
    bool ok = false;
    for (int t = 0; t < 200 && !ok; ++t) {
      const double px = r + uniform(inj_rng_) * band;
      const double py = inj_.y_min + r + uniform(inj_rng_) * (inj_.y_max - inj_.y_min - 2 * r);
      const double pz = r + uniform(inj_rng_) * (p_.box[2] - 2 * r);
      if (!grid.free(px, py, pz, r)) continue;
      ParticleInit pi;
      pi.x = px;
      pi.y = py;
      pi.z = pz;
      pi.vx = inj_.velocity;
      pi.radius = r;
      pi.age_s = inj_.age_s;
      add_particle(pi);
      grid.insert(px, py, pz, r);
      ok = true;
    }
    if (!ok) break;
    ++placed;
  }
  inj_owed_ -= static_cast<double>(placed);
  flow_.injected += placed;
  flow_.deferred = static_cast<std::uint64_t>(inj_owed_);
}

}  // namespace fracopt::dem
