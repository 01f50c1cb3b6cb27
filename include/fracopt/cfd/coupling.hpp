#pragma once
/// @file
/// @brief Two-way particle–fluid coupling on plain particle arrays (DESIGN.md §2 "Coupling").
///
/// One coupled step (the sim's loop), with the fluid step dt_f = cfd_dt:
///   1. `void_fraction(particles, eps)`; `fluid.set_void_fraction(eps)`
///   2. `particle_terms(fluid, particles, terms)`: per particle k_i, the fluid velocity at the
///      particle (depth-averaged: 1.5 ū (1 − (2ζ/w)²) at its offset ζ from the mid-plane) and
///      the fluid force besides drag, as `CouplingParams::fluid_force` asks
///      (physics/fluid_force.hpp: consistent V_p (−∇p + ∇·τ), buoyancy included)
///   3. `exchange_fields(particles, terms, fields)`: K = Σ w k_i φ_i / V on the fluid's momentum
///      diagonal, Σ w k_i v_i / V explicit (CFDEMcoupling's implicit K_sl)
///   4. `fluid.step(dt_f, fields)`; then step 2 again for the new fluid velocity
///   5. DEM sub-steps: v ← physics::implicit_drag_velocity(v, u_i, F_other + F_fluid, k_i, m,
///      dt_dem); J_i += m (v1 − v0) − F dt_dem
///   6. `momentum_correction(fluid, particles, J, dt_f, fields.force)` for the next step, so the
///      fluid's cumulative loss equals the particles' gain (docs/cfd.md); `spread_reaction` alone
///      is the fully explicit reaction (exact but unstable in a bank).
/// The same trilinear stencil (grid.hpp) serves void fraction, sampling and spreading.

#include <array>
#include <span>
#include <vector>

#include "fracopt/cfd/fluid.hpp"
#include "fracopt/physics/drag.hpp"
#include "fracopt/physics/fluid_force.hpp"

namespace fracopt::cfd {

/// @brief Particle state as the DEM store holds it: structure of arrays, SI units.
struct ParticleArrays {
  std::span<const double> x, y, z;     ///< centre [m]
  std::span<const double> vx, vy, vz;  ///< velocity [m/s]
  std::span<const double> radius;      ///< [m]
  /// @brief Number of particles.
  std::size_t size() const { return x.size(); }
};

/// @brief Coupling settings.
struct CouplingParams {
  physics::DragLaw drag = physics::DragLaw::kGidaspow;
  double void_fraction_floor = 0.35;  ///< ε_l is clamped up to this [-]
  double fluid_density = 1000.0;      ///< ρ_f [kg/m³]
  double viscosity = 0.02;            ///< μ [Pa s]
  /// The fluid force besides drag: consistent V_p (−∇p + ∇·τ), pressure_gradient −V_p ∇p, or
  /// paper_eq5 none (physics/fluid_force.hpp, docs/cfd.md).
  physics::FluidForce fluid_force = physics::FluidForce::kConsistent;
  /// Threads for the per-particle passes. The result does not depend on it: particles are
  /// spread in fixed chunks of `kCouplingChunk`, whose per-cell sums are added in chunk order.
  int threads = 1;
  /// Each particle is a parcel of k³ grains of diameter 2r/k (sim::Fidelity::coarse_grain): its
  /// drag coefficient is k³ times a grain's at the same slip and void fraction, so that a free
  /// parcel settles at a free grain's speed. 1: every particle is a grain.
  double coarse_grain = 1.0;
};

/// @brief Particles per chunk of the spreading passes: fixed, so that the per-cell sums, and
/// everything downstream, are the same bits on any number of threads.
inline constexpr std::size_t kCouplingChunk = 4096;

/// @brief What the void-fraction pass saw.
struct VoidFractionStats {
  int clamped_cells = 0;      ///< cells raised to the floor this call
  double min_raw = 1.0;       ///< smallest ε before the clamp [-]
  double solid_volume = 0.0;  ///< Σ V_p spread [m³]
};

/// @brief Per-particle coupling terms, one entry per particle in each vector.
struct ParticleTerms {
  std::vector<double> k;                              ///< drag coefficient k_i [kg/s]
  std::array<std::vector<double>, 3> fluid_velocity;  ///< u at the particle [m/s]
  /// The fluid force besides drag [N], per `CouplingParams::fluid_force` (consistent:
  /// V_p (−∇p + ∇·τ), buoyancy included).
  std::array<std::vector<double>, 3> fluid_force;
  std::vector<double> shape;          ///< φ_i, shape_factor at the particle [-]
  std::vector<double> void_fraction;  ///< ε_l at the particle [-]
};

/// @brief Its members for checkpoints (design/state_archive.hpp).
template <class Ar>
void checkpoint_fields(Ar& ar, ParticleTerms& t) {
  ar("k", t.k);
  ar("fluid_velocity", t.fluid_velocity);
  ar("fluid_force", t.fluid_force);
  ar("shape", t.shape);
  ar("void_fraction", t.void_fraction);
}

/// @brief The coupling operator for one fluid grid.
class Coupling {
 public:
  /// @brief Bind to a fluid (its grid, model and gap) with the given closures.
  Coupling(const Fluid& fluid, const CouplingParams& params);

  /// @brief Void fraction per cell by the trilinear (cell-volume-weight) kernel, clamped to the
  /// floor. @param eps resized to the cell count.
  VoidFractionStats void_fraction(const ParticleArrays& p, std::vector<double>& eps) const;

  /// @brief Fluid velocity, drag coefficient and fluid force for every particle, from the
  /// fluid's current state (its ε included).
  void particle_terms(const Fluid& fluid, const ParticleArrays& p, ParticleTerms& out) const;

  /// @brief The fluid's implicit (K) and explicit (Σ k v) exchange fields, spread with the same
  /// kernel; `fields.force` is zeroed.
  void exchange_fields(const ParticleArrays& p, const ParticleTerms& terms,
                       ExchangeFields& fields) const;

  /// @brief Spread the particles' drag impulses J_i [N s] over a fluid step dt [s] as the
  /// reaction force density −Σ w J_i / (V dt) [N/m³]: Σ_cells V f dt = −Σ_i J_i to round-off.
  /// @param force three per-cell fields, overwritten (resized to the cell count)
  void spread_reaction(const ParticleArrays& p, std::span<const double> jx,
                       std::span<const double> jy, std::span<const double> jz, double dt,
                       std::array<std::vector<double>, 3>& force) const;

  /// @brief The momentum-corrected semi-implicit scheme's explicit force for the next fluid step:
  /// the reaction to the impulses J_i the particles took over the last interval, minus the
  /// implicit exchange the fluid applied for that interval (`fluid.implicit_exchange_force`).
  /// Passed as `fields.force` beside K and Σkv, the fluid's cumulative exchange equals −Σ J to
  /// round-off, lagging by one step; the correction is small where the implicit term was right,
  /// so the scheme keeps the implicit one's stability (docs/cfd.md).
  void momentum_correction(const Fluid& fluid, const ParticleArrays& p, std::span<const double> jx,
                           std::span<const double> jy, std::span<const double> jz, double dt,
                           std::array<std::vector<double>, 3>& force) const;

  /// @brief The z-profile factor φ(z) = 1.5 (1 − (2ζ/w)²) of the depth-averaged model (1 in 3-D).
  double profile_factor(double z) const;

  /// @brief The near-wall factor for a particle closer to a no-slip wall than the first cell
  /// centre, where the trilinear stencil would hand it the cell-centre velocity. The floor and
  /// the top (both models) and, in 3-D, the fracture faces: ψ = g(d) / g(h) with d the distance
  /// to the wall and h the half cell. The depth-averaged model's gap-mean velocity rises from a
  /// wall through a Brinkman layer of thickness λ = w/√12, so g(d) = 1 − exp(−d/λ); the 3-D
  /// grid resolves the profile linearly, g(d) = d. ψ = 1 from the first cell centre on
  /// (docs/cfd.md, "Near-wall sampling").
  double wall_factor(double y, double z) const;

  /// @brief profile_factor × wall_factor: the factor φ_i that scales the sampled fluid velocity
  /// for particle drag and the fluid's implicit coefficient alike.
  double shape_factor(double y, double z) const { return profile_factor(z) * wall_factor(y, z); }

 private:
  Grid grid_;
  CouplingParams params_;
  bool depth_averaged_;
  double gap_, z_mid_;
  double brinkman_length_;
  /// The spreading passes' per-chunk sums, kept between calls so that a step allocates nothing.
  mutable std::vector<double> buffer_;
};

}  // namespace fracopt::cfd
