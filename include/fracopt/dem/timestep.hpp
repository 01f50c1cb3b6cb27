#pragma once
/// @file
/// @brief DEM time step from the Rayleigh and Hertz limits (DESIGN.md §2 "Particles").

#include "fracopt/dem/params.hpp"

namespace fracopt::dem {

/// @brief The two stability limits and the step chosen from them.
struct TimeStepLimits {
  double rayleigh_s;  ///< T_R of the smallest particle [s]
  double hertz_s;     ///< elastic Hertz contact time at the fastest expected impact [s]
  /// physics::adhesive_contact_time at the full softening (P = P_max), the shorter of pair and
  /// wall (wall only with wall adhesion), divided by √6 for a grain resting on six such contacts
  /// in a cluster; +inf without adhesion [s]
  double adhesion_s;
  /// min(rayleigh_fraction·T_R, hertz_s / steps_per_contact,
  /// adhesion_s / adhesive_steps_per_contact) or the fixed dt
  double chosen_s;
  bool fixed;  ///< true when params.dt > 0 was used as given
};

/// @brief Rayleigh, Hertz and adhesion limits for particles of radius r_min [m] hitting at v_max
/// [m/s] (the faster of particle–particle and particle–wall is used).
/// @param rayleigh_fraction   fraction of T_R allowed (default 0.3; the paper's 3e-6 s is 0.93)
/// @param steps_per_contact   steps resolving the impact's Hertz contact (default 10)
/// @param adhesive_steps_per_contact steps resolving the resting adhesive contact (adhesion_s);
///        0: steps_per_contact. Below about 2.7 a packing of coordination 6 may have modes the
///        step no longer integrates stably (docs/dem.md "The adhesive step rule").
TimeStepLimits choose_time_step(const Params& p, double r_min, double v_max,
                                double rayleigh_fraction = 0.3, double steps_per_contact = 10,
                                double adhesive_steps_per_contact = 0);

}  // namespace fracopt::dem
