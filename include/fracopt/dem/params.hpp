#pragma once
/// @file
/// @brief Plain parameter structs of the DEM engine (SI units). The sim module maps a Design onto
/// these; the DEM knows nothing of the design file.

#include <array>
#include <cstdint>

#include "fracopt/physics/adhesion.hpp"
#include "fracopt/physics/rolling.hpp"
#include "fracopt/physics/softening.hpp"

namespace fracopt::dem {

/// @brief Elastic material of particles or walls.
struct Material {
  double youngs = 2.5e8;  ///< E [Pa] (E = 2G(1+ν))
  double poisson = 0.25;  ///< ν
};

/// @brief Contact coefficients of one pair kind (particle–particle or particle–wall).
struct ContactCoefficients {
  double restitution = 0.3;       ///< e, 0 < e ≤ 1
  double static_friction = 0.5;   ///< μ_s
  double rolling_friction = 0.1;  ///< μ_r
};

/// @brief Coating adhesion (paper eqs (8)–(9)).
struct Adhesion {
  bool enabled = false;  ///< coating on (coated proppant) or off (conventional sand)
  double k = 0.0;        ///< K [Pa]; see physics::adhesion_k_from_max
  physics::AdhesionArea area = physics::AdhesionArea::kPaper;
  bool wall = false;  ///< particle–wall adhesion (area π(R δ − δ²/4) with R* = R_i, same K)
  bool softening = true;  ///< scale by P/P_max of the pair (false: P/P_max = 1, as sjkr)
  physics::SofteningLaw law{};
};

/// @brief One face of the slot box [0,Lx]×[0,Ly]×[0,Lz]. Index: 0 x=0, 1 x=Lx, 2 y=0, 3 y=Ly,
/// 4 z=0, 5 z=Lz.
enum class Face : int { kXMin = 0, kXMax, kYMin, kYMax, kZMin, kZMax };

/// @brief Unit of the contact-force thresholds of dem::Sleep.
enum class SleepForceUnit : std::uint8_t {
  /// F_v = m v_sleep / dwell_s: the unbalanced force that takes a free grain from rest to
  /// v_sleep within one dwell, so the force rule speaks of the same motion as the speed rule.
  kSleepSpeed = 0,
  /// m|g|, the grain's weight: the rule of the first sleeping commit (64f0a21), kept so that it
  /// can be stated (Sleep::weight_rule) and compared.
  kWeight = 1,
};

/// @brief Sleeping of grains at rest (docs/dem.md "Sleeping"). A grain whose speed, angular speed
/// × radius and change of net contact force stay below the sleep thresholds for the dwell stops
/// being integrated (Particles::sleeping = kAsleep) and its contacts with other sleepers and the
/// walls are skipped, their histories frozen. It wakes when an awake grain that is moving or
/// accelerating comes within `wake_margin` of contact, when the contact force its awake partners
/// apply changes, or when the fluid force on it (drag_k·u_f + f_ext at rest) changes, each beyond
/// its wake threshold; a woken grain is integrated from the next step on. The speed and force wake
/// thresholds are `hysteresis` times the sleep ones, so that a grain jiggling just at the sleep
/// threshold neither wakes its sleeping neighbours nor, once asleep, is woken by that jiggle.
struct Sleep {
  bool enabled = false;
  double speed = 1e-4;    ///< v_sleep: |v| and |ω|R below this [m/s]
  double dwell_s = 5e-4;  ///< for this long [s] (rounded up to whole steps)
  SleepForceUnit force_unit = SleepForceUnit::kSleepSpeed;  ///< of force_change
  /// Falls asleep only while |ΔF_contact| over the dwell stays below this × force_unit [-]. 2 in
  /// F_v: the unbalanced force that takes a free grain across the whole band the speed rule
  /// admits (−v_sleep to +v_sleep) within one dwell, so the force rule asks no more stillness
  /// than the speed rule does.
  double force_change = 2.0;
  double hysteresis = 2.0;     ///< wake thresholds over sleep thresholds (≥ 1) [-]: an awake
                               ///< partner faster than hysteresis × v_sleep wakes, and so does a
                               ///< |ΔF_contact| from awake partners beyond hysteresis ×
                               ///< force_change × force_unit
  double wake_accel = 1.0;     ///< ... or an awake partner accelerating faster than this × |g|
  double wake_margin = 0.1;    ///< ... within this × skin of contact
  double drag_fraction = 0.1;  ///< |Δ(drag_k u_f + f_ext)| beyond this × m|g| wakes

  /// @brief The contact-force change that keeps a grain of mass m awake (below it, with the
  /// speeds, it falls asleep) [N]; `g` = |gravity|.
  double sleep_force(double m, double g) const {
    return force_change * (force_unit == SleepForceUnit::kWeight ? m * g : m * speed / dwell_s);
  }
  /// @brief The contact-force change from awake partners that wakes a sleeper of mass m [N].
  double wake_force(double m, double g) const { return hysteresis * sleep_force(m, g); }
  /// @brief The speed above which an awake partner near contact wakes a sleeper [m/s].
  double wake_speed() const { return hysteresis * speed; }

  /// @brief This rule with the thresholds of the first sleeping commit (64f0a21; measured in
  /// docs/profile.md "Sleeping"): force change 0.1 m|g| to sleep and to wake, wake speed v_sleep.
  Sleep weight_rule() const {
    Sleep s = *this;
    s.force_unit = SleepForceUnit::kWeight;
    s.force_change = 0.1;
    s.hysteresis = 1.0;
    return s;
  }
};

/// @brief Everything the engine needs besides the particles.
struct Params {
  std::array<double, 3> box{0.3, 0.06, 0.002};     ///< slot extent Lx, Ly, Lz [m]
  std::array<bool, 6> open{};                      ///< per Face: open (removes particles) or solid
  std::array<double, 3> gravity{0.0, -9.81, 0.0};  ///< [m/s²]
  double particle_density = 2200;                  ///< ρ_p [kg/m³]
  Material particle{};
  Material wall{1.7584e10, 0.12};
  ContactCoefficients pp{0.3, 0.5, 0.1};
  ContactCoefficients pw{0.24, 0.194, 0.005};
  physics::RollingModel rolling = physics::RollingModel::kCdt;
  Adhesion adhesion{};
  double dt = 0.0;               ///< fixed time step [s]; 0: chosen by choose_time_step
  double dt_radius = 2e-4;       ///< smallest particle radius for the automatic step [m]
  double dt_impact_speed = 1.0;  ///< fastest expected impact for the automatic step [m/s]
  double skin = 0.0;             ///< Verlet skin [m]; 0: 0.25 × max_radius (docs/dem.md)
  double max_radius = 2e-4;      ///< largest radius the scene will hold (sets the cell size) [m]
  int threads = 1;  ///< OpenMP threads (the result does not depend on the count: docs/dem.md)
  /// Particles per force block (the units the threads share a step in; docs/dem.md "Threads").
  /// The result depends on it in the round-off only: the force sums' order changes.
  std::size_t block_particles = 1024;
  int sort_every = 1;  ///< re-sort by cell every this many list rebuilds (1: every one, which
                       ///< lets the build use the forward half stencil; docs/dem.md)
  /// Contact dashpots linearly implicit in each grain's own velocity (Jacobi): the step divides
  /// a grain's velocity change by 1 + Σ over its contacts of dt c/2 (c the contact mode's damping
  /// rate, normal and tangential apart), so that the damped stability floor falls to the
  /// undamped one (docs/dem.md "Implicit contact damping"). false: the dashpot at the step's
  /// start velocities, as symplectic Euler has it.
  bool implicit_damping = false;
  int softening_update_steps = 100;  ///< steps between refreshes of each particle's P/P_max
  Sleep sleep{};                     ///< sleeping of grains at rest (off by default)
};

}  // namespace fracopt::dem
