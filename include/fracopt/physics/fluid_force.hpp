#pragma once
/// @file
/// @brief The fluid force on a particle besides drag (DESIGN.md §2, "The fluid force on a
/// particle"), the design's `numerics.fluid_force`:
///
/// - `consistent` (Zhou, Kuang, Chu, Yu 2010, J. Fluid Mech. 661, 482–510, model A; CFDEMcoupling
///   "set II"): F = V_p (−∇p + ∇·τ). The fluid's momentum equation carries −ε∇p + ∇·(ε τ) (the
///   fluid fraction's share), the particles the rest, so the mixture sees the whole −∇p + ∇·τ.
///   In still fluid ∇·τ = 0 and −V_p∇p is the buoyancy; in steady gap flow ∇·τ balances ∇p and a
///   neutrally buoyant grain feels drag alone.
/// - `pressure_gradient`: F = −V_p ∇p. The pressure half of model A without its viscous partner:
///   in gap flow every grain is pushed by V_p·12μū/w² (docs/cfd.md).
/// - `paper_eq5`: F = 0. The paper's eq (5) as printed: drag, contacts and m g only, no buoyancy.
///
/// ∇p is the total gradient (the hydrostatic ρ_f g included); ∇·τ is the fluid's viscous stress
/// divergence at the particle (depth-averaged: μ∇²ū − 12μū/w²; 3-D: μ∇²u), both sampled from
/// the fluid's cell fields with the coupling's stencil.

#include <array>

#include "fracopt/design/enums.hpp"

namespace fracopt::physics {

/// @brief Which formulation: the design's own `numerics.fluid_force` type.
using design::FluidForce;

/// @brief The non-drag fluid force on one particle [N].
/// @param model the formulation
/// @param volume particle volume V_p [m³]
/// @param pressure_gradient total ∇p at the particle, hydrostatic included [Pa/m]
/// @param viscous_divergence ∇·τ at the particle [N/m³]
inline std::array<double, 3> fluid_force(FluidForce model, double volume,
                                         const std::array<double, 3>& pressure_gradient,
                                         const std::array<double, 3>& viscous_divergence) {
  std::array<double, 3> f{};
  for (int a = 0; a < 3; ++a) {
    switch (model) {
      case FluidForce::kConsistent:
        f[a] = volume * (viscous_divergence[a] - pressure_gradient[a]);
        break;
      case FluidForce::kPressureGradient:
        f[a] = -volume * pressure_gradient[a];
        break;
      case FluidForce::kPaperEq5:
        f[a] = 0.0;
        break;
    }
  }
  return f;
}

}  // namespace fracopt::physics
