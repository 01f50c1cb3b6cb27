#pragma once
/// @file
/// @brief Structure-of-arrays particle store. Indices change when the System re-sorts or removes
/// particles; `id` is the permanent name of a particle. Add and remove through dem::System so that
/// the contact history follows the particles.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "fracopt/dem/column.hpp"

namespace fracopt::dem {

/// @brief A particle to add: position [m], velocity [m/s], radius [m], wetted age [s].
struct ParticleInit {
  double x = 0, y = 0, z = 0;
  double vx = 0, vy = 0, vz = 0;
  double radius = 2e-4;
  double age_s = 0;
};

/// @brief Values of Particles::sleeping.
inline constexpr std::uint8_t kAwake = 0, kHeld = 1, kAsleep = 2;

/// @brief The particle arrays. Every per-particle quantity is one contiguous double array.
class Particles {
 public:
  Particles();

  std::size_t size() const { return id.size(); }

  Column<std::uint64_t> id;   ///< permanent particle id
  Column<double> x, y, z;     ///< position [m]
  Column<double> vx, vy, vz;  ///< velocity [m/s]
  Column<double> wx, wy, wz;  ///< angular velocity [rad/s]
  Column<double> fx, fy, fz;  ///< contact + adhesion force of the last step [N]
  Column<double> tx, ty, tz;  ///< contact torque of the last step [N m]
  Column<double> radius;      ///< [m]
  Column<double> mass;        ///< [kg]
  Column<double> age;         ///< wetted age [s] (advances with model time)
  /// 0 (kAwake): integrated. kHeld (1): not integrated, velocity held at zero, woken only by the
  /// caller (the exits parked until the next build, anchors in tests). kAsleep (2): put to sleep
  /// by the engine (Params::sleep), also held at rest, its contacts with other sleepers and the
  /// walls skipped with their histories frozen; the engine wakes it.
  Column<std::uint8_t> sleeping;
  // Coupling arrays, zero in dry scenes (set by the fluid coupling before each step).
  Column<double> drag_k;                  ///< drag exchange coefficient V_p β/(1−ε) [kg/s]
  Column<double> ufx, ufy, ufz;           ///< fluid velocity at the particle [m/s]
  Column<double> fext_x, fext_y, fext_z;  ///< external force (pressure gradient, buoyancy) [N]
  Column<double> jx, jy, jz;  ///< drag impulse accumulated since reset_drag_impulse [N s]
  // Per-particle wall contact history, one per Face (internal to the System).
  Column<double> wall_xi[6][3];        ///< tangential displacement [m]
  Column<double> wall_roll[6][3];      ///< epsd2 rolling torque [N m]
  Column<double> x_ref, y_ref, z_ref;  ///< positions at the last neighbour-list build
  Column<std::uint8_t> wall_touch;     ///< bit f set: in contact with Face f in the last step
  // The drag relaxation 1 − e^{−k dt/m} and the drag_k it was computed for (internal to the
  // System): drag_k changes once per fluid step, the DEM takes many steps in between.
  Column<double> drag_relax, drag_relax_k;
  // Sleeping state (internal to the System, all zero while Params::sleep is off): steps the grain
  // has been quiet; 1 when it moved or accelerated beyond the wake thresholds in the last step;
  // the contact force the quiet dwell (awake) or the wake test (asleep) compares against; the
  // fluid force drag_k u_f + f_ext when it fell asleep.
  Column<std::uint32_t> quiet_steps;
  Column<std::uint8_t> restless;
  Column<double> fref_x, fref_y, fref_z;
  Column<double> flref_x, flref_y, flref_z;

  /// @brief Sets the drag impulse accumulators to zero.
  void reset_drag_impulse();

  /// @brief Every column, for checkpoints (design/state_archive.hpp): the columns of
  /// for_each_column, so a column added there is saved and restored with no further line.
  /// Instantiated in particles.cpp for state::StateWriter and state::StateReader.
  template <class Ar>
  void checkpoint_fields(Ar& ar);

 private:
  friend class System;
  void append(const ParticleInit& p, std::uint64_t new_id, double density);
  /// @brief Reorder: new index k holds old index order[k] (order may drop indices); columns are
  /// spread over up to `threads` OpenMP threads. x_ref, y_ref, z_ref are only resized: the System
  /// sets them after every reorder.
  void permute(const std::vector<std::uint32_t>& order, int threads);
  template <class F>
  void for_each_column(F&& f);
  std::vector<double> scratch_;                      // reused by permute (double-aligned)
  std::vector<std::vector<double>> thread_scratch_;  // one per permute thread
};

}  // namespace fracopt::dem
