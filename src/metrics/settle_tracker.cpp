#include "fracopt/metrics/settle_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>

namespace fracopt::metrics {

SettleTracker::SettleTracker(SettleCriterion criterion) : criterion_(criterion) {
  if (!(criterion_.speed_m_s > 0.0))
    throw std::invalid_argument("SettleTracker: speed_m_s must be > 0, got " +
                                std::to_string(criterion_.speed_m_s));
  if (!(criterion_.dwell_s >= 0.0))
    throw std::invalid_argument("SettleTracker: dwell_s must be >= 0, got " +
                                std::to_string(criterion_.dwell_s));
  if (!(criterion_.displacement_m > 0.0))
    throw std::invalid_argument("SettleTracker: displacement_m must be > 0, got " +
                                std::to_string(criterion_.displacement_m));
  if (!(criterion_.window_s > 0.0))
    throw std::invalid_argument("SettleTracker: window_s must be > 0, got " +
                                std::to_string(criterion_.window_s));
}

template <class Id>
std::size_t SettleTracker::update_impl(double time_s, std::span<const Id> ids,
                                       const Positions* positions, std::span<const double> vx,
                                       std::span<const double> vy, std::span<const double> vz,
                                       std::span<std::uint8_t> settled_out) {
  const std::size_t n = ids.size();
  if (vx.size() != n || vy.size() != n || vz.size() != n || settled_out.size() != n)
    throw std::invalid_argument(
        "SettleTracker::update: ids, velocities and output differ in length");
  const bool by_displacement = criterion_.rule == SettleRule::kDisplacement;
  if (by_displacement && (!positions || positions->x.size() != n || positions->y.size() != n ||
                          positions->z.size() != n))
    throw std::invalid_argument(
        "SettleTracker::update: the displacement rule needs one position per id");
  if (updates_ > 0 && time_s < last_time_s_)
    throw std::invalid_argument("SettleTracker::update: time went backwards");
  const std::uint64_t previous = updates_;
  const std::uint64_t current = ++updates_;
  last_time_s_ = time_s;
  const double limit2 = criterion_.speed_m_s * criterion_.speed_m_s;
  constexpr double kNotSlow = std::numeric_limits<double>::quiet_NaN();
  constexpr float kAbsent = std::numeric_limits<float>::quiet_NaN();
  // Displacement rule: is this update a checkpoint, and which checkpoint is the reference (the
  // newest at least one window old; −1: none yet)?
  int write_slot = -1, reference = -1;
  if (by_displacement) {
    const double spacing = criterion_.window_s / kCheckpointsPerWindow;
    const double slack = 1e-9 * criterion_.window_s;  // sample times a float step off the grid
    if (cp_head_ < 0 || time_s - cp_time_s_[cp_head_] >= spacing - slack) {
      cp_head_ = (cp_head_ + 1) % kSlots;
      cp_count_ = std::min(cp_count_ + 1, kSlots);
      cp_time_s_[cp_head_] = time_s;
      write_slot = cp_head_;
    }
    for (int k = 0; k < cp_count_; ++k) {
      const int slot = (cp_head_ - k + kSlots) % kSlots;
      if (time_s - cp_time_s_[slot] >= criterion_.window_s - slack) {
        reference = slot;
        break;
      }
    }
  }
  const double limit_d2 = criterion_.displacement_m * criterion_.displacement_m;
  std::size_t count = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto raw = ids[i];
    if constexpr (std::is_signed_v<Id>) {
      if (raw < 0) throw std::invalid_argument("SettleTracker::update: negative particle id");
    }
    const auto id = static_cast<std::uint64_t>(raw);
    if (id > std::numeric_limits<std::uint32_t>::max())
      throw std::invalid_argument("SettleTracker::update: particle id beyond 2^32");
    if (id >= entries_.size())
      entries_.resize(std::max<std::size_t>(id + 1, entries_.size() * 3 / 2));
    Entry& e = entries_[id];
    const bool fresh = e.seen_at != previous || previous == 0;  // new or returning id
    if (fresh) e.slow_since_s = kNotSlow;
    e.seen_at = current;
    if (by_displacement) {
      if (id >= cp_position_.size())
        cp_position_.resize(std::max<std::size_t>(id + 1, cp_position_.size() * 3 / 2));
      auto& track = cp_position_[id];
      if (fresh) track.fill(kAbsent);
      const double px = positions->x[i], py = positions->y[i], pz = positions->z[i];
      bool settled = false;
      if (reference >= 0 && !std::isnan(track[3 * reference])) {
        const double dx = px - track[3 * reference], dy = py - track[3 * reference + 1],
                     dz = pz - track[3 * reference + 2];
        settled = dx * dx + dy * dy + dz * dz < limit_d2;
      }
      if (write_slot >= 0) {
        track[3 * write_slot] = static_cast<float>(px);
        track[3 * write_slot + 1] = static_cast<float>(py);
        track[3 * write_slot + 2] = static_cast<float>(pz);
      }
      settled_out[i] = settled ? 1 : 0;
      count += settled ? 1 : 0;
      continue;
    }
    const double v2 = vx[i] * vx[i] + vy[i] * vy[i] + vz[i] * vz[i];
    if (v2 < limit2) {
      if (std::isnan(e.slow_since_s)) e.slow_since_s = time_s;
    } else {
      e.slow_since_s = kNotSlow;
    }
    const bool settled =
        !std::isnan(e.slow_since_s) && time_s - e.slow_since_s >= criterion_.dwell_s;
    settled_out[i] = settled ? 1 : 0;
    count += settled ? 1 : 0;
  }
  return count;
}

std::size_t SettleTracker::update(double time_s, std::span<const std::int64_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, nullptr, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::uint32_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, nullptr, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::uint64_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, nullptr, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::int32_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, nullptr, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::int64_t> ids,
                                  const Positions& positions, std::span<const double> vx,
                                  std::span<const double> vy, std::span<const double> vz,
                                  std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, &positions, vx, vy, vz, settled_out);
}

}  // namespace fracopt::metrics
