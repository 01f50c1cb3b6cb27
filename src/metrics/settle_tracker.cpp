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
}

template <class Id>
std::size_t SettleTracker::update_impl(double time_s, std::span<const Id> ids,
                                       std::span<const double> vx, std::span<const double> vy,
                                       std::span<const double> vz,
                                       std::span<std::uint8_t> settled_out) {
  const std::size_t n = ids.size();
  if (vx.size() != n || vy.size() != n || vz.size() != n || settled_out.size() != n)
    throw std::invalid_argument(
        "SettleTracker::update: ids, velocities and output differ in length");
  if (updates_ > 0 && time_s < last_time_s_)
    throw std::invalid_argument("SettleTracker::update: time went backwards");
  const std::uint64_t previous = updates_;
  const std::uint64_t current = ++updates_;
  last_time_s_ = time_s;
  const double limit2 = criterion_.speed_m_s * criterion_.speed_m_s;
  constexpr double kNotSlow = std::numeric_limits<double>::quiet_NaN();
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
    if (e.seen_at != previous || previous == 0) e.slow_since_s = kNotSlow;  // new or returning id
    e.seen_at = current;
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
  return update_impl(time_s, ids, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::uint32_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::uint64_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, vx, vy, vz, settled_out);
}

std::size_t SettleTracker::update(double time_s, std::span<const std::int32_t> ids,
                                  std::span<const double> vx, std::span<const double> vy,
                                  std::span<const double> vz, std::span<std::uint8_t> settled_out) {
  return update_impl(time_s, ids, vx, vy, vz, settled_out);
}

}  // namespace fracopt::metrics
