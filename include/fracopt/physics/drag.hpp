#pragma once
/// @file
/// @brief Fluid–particle drag closures (DESIGN.md §2 "Drag"), as the per-particle exchange
/// coefficient k = V_p β / (1 − ε_l) [kg/s], so that F_drag = k (u − v) (paper eqs (10)–(13)).
///
/// All laws here are the drag alone ("set II", model A): buoyancy and the rest of the fluid force
/// come from V_p (−∇p + ∇·τ), applied separately by the coupling (fluid_force.hpp).
///
/// - Gidaspow (Gidaspow 1994, *Multiphase Flow and Fluidization*, ch. 5):
///   ε_l < 0.8 (Ergun):  β = 150 ε_s² μ / (ε_l d²) + 1.75 ε_s ρ |u − v| / d
///   ε_l ≥ 0.8 (Wen–Yu): β = 0.75 C_D ε_l ε_s ρ |u − v| ε_l^{−2.65} / d,
///   C_D = 24/Re (1 + 0.15 Re^{0.687}) for Re < 1000, 0.44 above (Schiller–Naumann),
///   Re = ρ ε_l d |u − v| / μ,  ε_s = 1 − ε_l.  Discontinuous at ε_l = 0.8.
/// - Huilin–Gidaspow blend (Huilin, Gidaspow, Bouillard, Wentie 2003, Chem. Eng. J. 95, 1–13):
///   β = ψ β_Ergun + (1 − ψ) β_WenYu,  ψ = 1/2 + arctan(262.5 (ε_s − 0.2)) / π. Smooth.
/// - Di Felice (1994, Int. J. Multiphase Flow 20, 153–159):
///   F = ½ C_D0 ρ (π d²/4) ε_l² |u − v| (u − v) ε_l^{−χ},  C_D0 = (0.63 + 4.8/√Re)²,
///   χ = 3.7 − 0.65 exp(−(1.5 − log10 Re)²/2),  Re as above.

#include <algorithm>
#include <cmath>
#include <numbers>

#include "fracopt/design/enums.hpp"

namespace fracopt::physics {

/// @brief Which drag closure: the design's own `numerics.drag` type.
using design::DragLaw;

/// @brief Local state one drag evaluation needs (SI units).
struct DragInput {
  double void_fraction;  ///< ε_l, fluid volume fraction [-], in (0, 1]
  double slip_speed;     ///< |u − v| [m/s]
  double diameter;       ///< particle diameter d [m]
  double fluid_density;  ///< ρ [kg/m³]
  double viscosity;      ///< dynamic viscosity μ [Pa s]
};

/// @brief Particle Reynolds number Re = ρ ε_l d |u − v| / μ [-].
inline double particle_reynolds(const DragInput& in) {
  return in.fluid_density * in.void_fraction * in.diameter * in.slip_speed / in.viscosity;
}

/// @brief C_D |u − v| of Schiller–Naumann (0.44 above Re 1000) [m/s]; finite as |u − v| → 0.
inline double schiller_naumann_cd_times_slip(const DragInput& in) {
  const double re = particle_reynolds(in);
  if (re < 1000.0) {
    return 24.0 * in.viscosity / (in.fluid_density * in.void_fraction * in.diameter) *
           (1.0 + 0.15 * std::pow(re, 0.687));
  }
  return 0.44 * in.slip_speed;
}

/// @brief Ergun's β divided by ε_s: β / (1 − ε_l) [kg/(m³ s)].
inline double ergun_beta_over_solid(const DragInput& in) {
  const double es = 1.0 - in.void_fraction;
  const double d = in.diameter;
  return 150.0 * es * in.viscosity / (in.void_fraction * d * d) +
         1.75 * in.fluid_density * in.slip_speed / d;
}

/// @brief Wen–Yu's β divided by ε_s: β / (1 − ε_l) [kg/(m³ s)].
inline double wen_yu_beta_over_solid(const DragInput& in) {
  const double el = in.void_fraction;
  return 0.75 * schiller_naumann_cd_times_slip(in) * el * in.fluid_density * std::pow(el, -2.65) /
         in.diameter;
}

/// @brief Huilin–Gidaspow weight ψ of the Ergun branch [-].
inline double huilin_gidaspow_weight(double void_fraction) {
  return 0.5 + std::atan(262.5 * ((1.0 - void_fraction) - 0.2)) / std::numbers::pi;
}

/// @brief Di Felice's k / V_p = β / (1 − ε_l) [kg/(m³ s)].
inline double di_felice_beta_over_solid(const DragInput& in) {
  const double el = in.void_fraction;
  const double d = in.diameter;
  const double re = std::max(particle_reynolds(in), 1e-12);
  // C_D0 |u − v| = (0.63 |u−v|^{1/2} + 4.8 √(μ / (ρ ε d)))², finite at zero slip.
  const double sqrt_cd_slip =
      0.63 * std::sqrt(in.slip_speed) + 4.8 * std::sqrt(in.viscosity / (in.fluid_density * el * d));
  const double lg = 1.5 - std::log10(re);
  const double chi = 3.7 - 0.65 * std::exp(-0.5 * lg * lg);
  // ½ C_D0 ρ (π d²/4) ε² |u−v| ε^{−χ} / V_p with V_p = π d³ / 6.
  return 0.75 * sqrt_cd_slip * sqrt_cd_slip * in.fluid_density * el * el * std::pow(el, -chi) / d;
}

/// @brief β / (1 − ε_l) of the chosen law [kg/(m³ s)]; k = V_p times this.
inline double drag_beta_over_solid(DragLaw law, const DragInput& in) {
  switch (law) {
    case DragLaw::kGidaspow:
      return in.void_fraction < 0.8 ? ergun_beta_over_solid(in) : wen_yu_beta_over_solid(in);
    case DragLaw::kGidaspowBlend: {
      const double psi = huilin_gidaspow_weight(in.void_fraction);
      return psi * ergun_beta_over_solid(in) + (1.0 - psi) * wen_yu_beta_over_solid(in);
    }
    case DragLaw::kDiFelice:
      return di_felice_beta_over_solid(in);
  }
  return 0.0;
}

/// @brief Interphase momentum exchange coefficient β [kg/(m³ s)].
inline double drag_beta(DragLaw law, const DragInput& in) {
  return (1.0 - in.void_fraction) * drag_beta_over_solid(law, in);
}

/// @brief Per-particle drag coefficient k = V_p β / (1 − ε_l) [kg/s]; F_drag = k (u − v).
inline double drag_coefficient(DragLaw law, const DragInput& in) {
  const double d = in.diameter;
  const double volume = std::numbers::pi * d * d * d / 6.0;
  return volume * drag_beta_over_solid(law, in);
}

/// @brief Faxén's retardation factor for a sphere on the mid-plane between two parallel walls,
/// λ = 1 − 1.004 s + 0.418 s³ + 0.21 s⁴ − 0.169 s⁵, s = d / w (Happel & Brenner 1965, §7.4),
/// valid for s ≲ 0.3 at Re ≪ 1. Multiplies the Stokes settling velocity; the drag divides by it.
inline double faxen_midplane_factor(double diameter_over_gap) {
  const double s = diameter_over_gap;
  return 1.0 - 1.004 * s + 0.418 * s * s * s + 0.21 * s * s * s * s - 0.169 * s * s * s * s * s;
}

}  // namespace fracopt::physics
