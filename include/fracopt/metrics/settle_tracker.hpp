#pragma once
/// @file
/// @brief Decides which particles are settled (design key /bank/settle_rule, docs/metrics.md):
/// - `displacement`: the grain moved less than `displacement_m` over the last `window_s`
///   (/bank/settle_displacement_mm, /bank/settle_window_s);
/// - `speed`: its speed stayed below `speed_m_s` for `dwell_s` (/bank/settle_speed_mm_s,
///   /bank/settle_dwell_s; DESIGN.md §2 as first written).

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "fracopt/design/enums.hpp"

namespace fracopt::metrics {

using design::SettleRule;

/// @brief When a particle counts as settled. The struct's default rule is `kSpeed`, the only one
/// the velocity-only `update` overloads can apply; the design's default is `kDisplacement`.
struct SettleCriterion {
  double speed_m_s = 1.0e-3;  ///< speed rule: speed must stay strictly below this [m/s]; > 0
  double dwell_s = 0.05;      ///< speed rule: for at least this long [s]; >= 0
  SettleRule rule = SettleRule::kSpeed;
  /// displacement rule: the net displacement over the window must be strictly below this [m]; > 0
  double displacement_m = 0.2e-3;
  double window_s = 0.2;  ///< displacement rule: the window [s]; > 0
};

/// @brief Particle centres [m] for the displacement rule, same order as the ids.
struct Positions {
  std::span<const double> x, y, z;
};

/// @brief Tracks, per stable particle id, since when the particle has been slow (speed rule) or
/// where it was a window ago (displacement rule).
///
/// Displacement rule: every update at least window_s / kCheckpointsPerWindow after the last
/// checkpoint is a checkpoint, at which the position of every present particle is kept (the last
/// kCheckpointsPerWindow + 1 of them, as floats: 60 B per id, allocated only for this rule). A
/// particle is settled when, against the newest checkpoint at least window_s old, its centre has
/// moved less than displacement_m; a particle not present at that checkpoint is not settled. The
/// window actually spanned is therefore between window_s and window_s (1 + 1/kCheckpointsPerWindow)
/// plus one update interval.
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

  /// @brief Any rule: 64-bit signed ids, with the particle centres (required by the displacement
  /// rule, ignored by the speed rule). Throws std::invalid_argument as above, or when the
  /// displacement rule gets positions of another length.
  std::size_t update(double time_s, std::span<const std::int64_t> ids, const Positions& positions,
                     std::span<const double> vx, std::span<const double> vy,
                     std::span<const double> vz, std::span<std::uint8_t> settled_out);

  /// Checkpoints per displacement window (the window's time resolution is window_s / this).
  static constexpr int kCheckpointsPerWindow = 4;

  /// @brief The criterion in use.
  const SettleCriterion& criterion() const { return criterion_; }

  /// @brief The tracker's state, for checkpoints (design/state_archive.hpp).
  template <class Ar>
  void checkpoint_fields(Ar& ar) {
    ar("criterion", criterion_);
    ar("entries", entries_);
    ar("updates", updates_);
    ar("last_time_s", last_time_s_);
    ar("cp_time_s", cp_time_s_);
    ar("cp_head", cp_head_);
    ar("cp_count", cp_count_);
    ar("cp_position", cp_position_);
  }

 private:
  template <class Id>
  std::size_t update_impl(double time_s, std::span<const Id> ids, const Positions* positions,
                          std::span<const double> vx, std::span<const double> vy,
                          std::span<const double> vz, std::span<std::uint8_t> settled_out);
  static constexpr int kSlots = kCheckpointsPerWindow + 1;

  struct Entry {
    double slow_since_s = 0.0;  // first sample of the current slow run; NaN when not slow
    std::uint64_t seen_at = 0;  // update counter when last seen (0: never)
  };
  SettleCriterion criterion_;
  std::vector<Entry> entries_;
  std::uint64_t updates_ = 0;
  double last_time_s_ = 0.0;
  // Displacement rule: checkpoint times (ring of kSlots, newest at cp_head_), and per id the
  // position at each checkpoint (x, y, z per slot; NaN: not present then).
  std::array<double, kSlots> cp_time_s_{};
  int cp_head_ = -1;  // −1: no checkpoint yet
  int cp_count_ = 0;
  std::vector<std::array<float, 3 * kSlots>> cp_position_;
};

}  // namespace fracopt::metrics
