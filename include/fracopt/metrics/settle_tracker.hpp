#pragma once
/// @file
/// @brief Decides which particles are settled: speed below a threshold for a dwell time
/// (DESIGN.md §2 "Sandbank"; design keys /bank/settle_speed_mm_s, /bank/settle_dwell_s).

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fracopt::metrics {

/// @brief When a particle counts as settled.
struct SettleCriterion {
  double speed_m_s = 1.0e-3;  ///< speed must stay strictly below this [m/s]; > 0
  double dwell_s = 0.05;      ///< for at least this long [s]; >= 0
};

/// @brief Tracks, per stable particle id, since when the particle has been slow.
///
/// The tracker only sees the particles at the instants `update` is called: the dwell is measured
/// between samples, so a particle counts as settled once it was slow at every update over a span
/// of at least `dwell_s`. Call it at a fixed interval well below the dwell (the simulation calls
/// it every observation step). Ids are stable across injection and removal; storage is a dense
/// array indexed by id (ids are an injection counter, so this is O(ids ever issued), 16 B each).
/// An id that was absent from the previous update starts afresh, so a reused id never inherits
/// another particle's history.
class SettleTracker {
 public:
  /// @brief Throws std::invalid_argument if speed_m_s <= 0 or dwell_s < 0.
  explicit SettleTracker(SettleCriterion criterion = {});

  /// @brief Feed the particles present at model time `time_s` [s] (non-decreasing between
  /// calls) with their velocity components [m/s]; writes 1 (settled) or 0 into `settled_out`
  /// (same length as `ids`) and returns the number settled. Throws std::invalid_argument on
  /// mismatched lengths, a negative id, an id ≥ 2^32 or time going backwards.
  std::size_t update(double time_s, std::span<const std::int64_t> ids, std::span<const double> vx,
                     std::span<const double> vy, std::span<const double> vz,
                     std::span<std::uint8_t> settled_out);
  /// @brief Same, for 64-bit unsigned ids.
  std::size_t update(double time_s, std::span<const std::uint64_t> ids, std::span<const double> vx,
                     std::span<const double> vy, std::span<const double> vz,
                     std::span<std::uint8_t> settled_out);
  /// @brief Same, for 32-bit signed ids.
  std::size_t update(double time_s, std::span<const std::int32_t> ids, std::span<const double> vx,
                     std::span<const double> vy, std::span<const double> vz,
                     std::span<std::uint8_t> settled_out);
  /// @brief Same, for 32-bit unsigned ids.
  std::size_t update(double time_s, std::span<const std::uint32_t> ids, std::span<const double> vx,
                     std::span<const double> vy, std::span<const double> vz,
                     std::span<std::uint8_t> settled_out);

  /// @brief The criterion in use.
  const SettleCriterion& criterion() const { return criterion_; }

  /// @brief The tracker's state, for checkpoints (design/state_archive.hpp).
  template <class Ar>
  void checkpoint_fields(Ar& ar) {
    ar("criterion", criterion_);
    ar("entries", entries_);
    ar("updates", updates_);
    ar("last_time_s", last_time_s_);
  }

 private:
  template <class Id>
  std::size_t update_impl(double time_s, std::span<const Id> ids, std::span<const double> vx,
                          std::span<const double> vy, std::span<const double> vz,
                          std::span<std::uint8_t> settled_out);

  struct Entry {
    double slow_since_s = 0.0;  // first sample of the current slow run; NaN when not slow
    std::uint64_t seen_at = 0;  // update counter when last seen (0: never)
  };
  SettleCriterion criterion_;
  std::vector<Entry> entries_;
  std::uint64_t updates_ = 0;
  double last_time_s_ = 0.0;
};

}  // namespace fracopt::metrics
