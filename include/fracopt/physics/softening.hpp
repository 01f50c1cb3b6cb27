#pragma once
/// @file
/// @brief Coating softening: penetration degree P(t) = a ln t + b (Du et al. 2025, Processes 13,
/// 1062, §2.2; a = 7.6118, b = 22.435 fitted to the laboratory test), t in softening minutes,
/// clamped to [0, P_max] with P_max = P(t_sat) (t_sat = 10 min: P_max ≈ 39.96).

#include <algorithm>
#include <cmath>

namespace fracopt::physics {

/// @brief Softening law parameters.
struct SofteningLaw {
  double a = 7.6118;            ///< slope of P against ln(t/min)
  double b = 22.435;            ///< P at t = 1 min
  double saturation_min = 10;   ///< softening time at which P saturates [min]
  double time_scale = 2;        ///< softening minutes per model second
  double age_at_inlet_min = 0;  ///< softening already done when a particle enters [min]
};

/// @brief Unclamped-above penetration degree a ln(t) + b, clamped at 0 (t ≤ 0 gives 0); t [min].
inline double penetration_degree_raw(const SofteningLaw& s, double t_min) {
  if (t_min <= 0.0) return 0.0;
  return std::max(0.0, s.a * std::log(t_min) + s.b);
}

/// @brief P_max = P(saturation_min).
inline double penetration_max(const SofteningLaw& s) {
  return penetration_degree_raw(s, s.saturation_min);
}

/// @brief Softening minutes of a particle of wetted age [s]: age·time_scale + age_at_inlet_min.
inline double softening_minutes(const SofteningLaw& s, double age_s) {
  return age_s * s.time_scale + s.age_at_inlet_min;
}

/// @brief P(t) clamped to [0, P_max] for a particle of wetted age [s].
inline double penetration_degree(const SofteningLaw& s, double age_s) {
  return std::min(penetration_degree_raw(s, softening_minutes(s, age_s)), penetration_max(s));
}

/// @brief P/P_max ∈ [0, 1] for a particle of wetted age [s] (0 when P_max ≤ 0).
inline double penetration_ratio(const SofteningLaw& s, double age_s) {
  const double pmax = penetration_max(s);
  return pmax > 0.0 ? penetration_degree(s, age_s) / pmax : 0.0;
}

}  // namespace fracopt::physics
