#pragma once
/// @file
/// @brief The volume-averaged incompressible slot-flow solver (DESIGN.md §2 "Fluid"), "set II":
///   ρ ε ∂u/∂t = −ε ∇p + ∇·(μ ε ∇u) + ε ρ g − K (u − ũ_p) + f  [− ε 12 μ u / w² depth-averaged]
///   ∂ε/∂t + ∇·(ε u) = 0
/// on a staggered (MAC) grid, one incremental-pressure projection per step (PISO with one
/// corrector), diffusion, drag and wall friction implicit. Inertia (u·∇u) is neglected: the
/// slot's reduced Reynolds number Re·w/L is below 1 (docs/cfd.md). Gravity is carried exactly by
/// solving for the dynamic pressure p − ρ g·r, so a hydrostatic outlet is a uniform p_out.

#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "fracopt/cfd/grid.hpp"
#include "fracopt/design/enums.hpp"

namespace fracopt::cfd {

/// @brief Which fluid model the scene asked for (`numerics.fluid_model`): kDepthAveraged,
/// Hele-Shaw–Brinkman on x–y with the gap-averaged velocity and one cell across w, or k3d, the
/// paper's 3-D grid with no-slip on the fracture faces z = ±w/2. kNone has no fluid to solve.
using design::FluidModel;

/// @brief Plain construction parameters, SI units.
struct FluidParams {
  FluidModel model = FluidModel::kDepthAveraged;
  double length = 0.3;                              ///< slot length along x [m]
  double height = 0.06;                             ///< slot height along y [m]
  double width = 0.002;                             ///< fracture width (gap) along z [m]
  std::array<double, 3> cell{0.003, 0.002, 0.001};  ///< requested cell size [m]; z unused when
                                                    ///< depth-averaged; rounded to fit the slot
  double z_min = -0.001;         ///< the face z of the slot: the gap is [z_min, z_min + w] [m]
  double viscosity = 0.02;       ///< μ [Pa s]
  double density = 1000.0;       ///< ρ_f [kg/m³]
  double inlet_y_min = 0.0;      ///< inlet span on the left face [m]
  double inlet_y_max = 0.06;     ///< [m]
  double inlet_velocity = 0.0;   ///< gap-mean (3-D: uniform) inlet velocity along +x [m/s]
  double outlet_pressure = 0.0;  ///< dynamic pressure on the right face [Pa]
  std::array<double, 3> gravity{0.0, -9.81, 0.0};  ///< [m/s²]
};

/// @brief Particle → fluid coupling terms per cell (each vector has Grid::cells() entries, or is
/// empty for "none").
struct ExchangeFields {
  std::vector<double> k;  ///< implicit coefficient K = Σ w k_i φ_i / V [kg/(m³ s)]
  std::array<std::vector<double>, 3> kv;     ///< explicit part Σ w k_i v_i / V [N/m³]
  std::array<std::vector<double>, 3> force;  ///< further explicit force density on the fluid [N/m³]
  /// @brief Size every field for n cells and zero it.
  void reset(int n);
};

/// @brief Its members for checkpoints (design/state_archive.hpp).
template <class Ar>
void checkpoint_fields(Ar& ar, ExchangeFields& f) {
  ar("k", f.k);
  ar("kv", f.kv);
  ar("force", f.force);
}

/// @brief The fluid state at one point.
struct FluidSample {
  std::array<double, 3> velocity{};  ///< [m/s] (depth-averaged: gap mean, no z reconstruction)
  std::array<double, 3> pressure_gradient{};  ///< total ∇p, hydrostatic included [Pa/m]
  /// Viscous stress divergence ∇·τ of the fluid [N/m³]: depth-averaged μ∇²ū − 12μū/w² (the
  /// gap-mean ū, interstitial), 3-D μ∇²u; the momentum equation's own stencil without ε.
  std::array<double, 3> viscous_divergence{};
  double void_fraction = 1.0;  ///< ε_l interpolated [-]
};

/// @brief What one step did, for diagnostics and the momentum balance.
struct FluidStepReport {
  std::array<double, 3> coupling_impulse{};  ///< Σ over faces V (Kv − K u* + f) dt [N s]
  std::array<double, 3> explicit_impulse{};  ///< Σ over faces V f dt [N s]
  double max_divergence = 0.0;  ///< largest |∇·(εu) + ∂ε/∂t| V after the projection [m³/s]
  int momentum_iterations = 0;  ///< CG iterations, all components together
};

/// @brief Depth-averaged or 3-D volume-averaged slot flow.
class Fluid {
 public:
  /// @throws fracopt::InputError on non-physical parameters.
  explicit Fluid(const FluidParams& params);
  ~Fluid();
  Fluid(Fluid&&) noexcept;
  Fluid& operator=(Fluid&&) noexcept;

  /// @brief The cell grid (depth-averaged: nz = 1, dz = w).
  const Grid& grid() const { return grid_; }
  /// @brief The parameters, cell size as rounded.
  const FluidParams& params() const { return params_; }

  /// @brief Set ε_l for the coming step; the previous field is kept for ∂ε/∂t.
  /// @param void_fraction one value per cell [-]
  void set_void_fraction(std::span<const double> void_fraction);
  /// @brief Replace both the old and the new ε (initial state, tests): no ∂ε/∂t source.
  void reset_void_fraction(std::span<const double> void_fraction);

  /// @brief Change the inlet velocity [m/s] (a rate schedule); the span stays.
  void set_inlet_velocity(double velocity);

  /// @brief Advance by dt [s] with the particles' exchange fields.
  FluidStepReport step(double dt, const ExchangeFields& exchange);

  /// @brief Fluid velocity, total pressure gradient, viscous stress divergence and ε at a point,
  /// interpolated trilinearly between cell centres (the same stencil as the spreading).
  FluidSample sample(double x, double y, double z) const;

  /// @brief Cell-centred velocity component a (0, 1, 2) [m/s], one value per cell.
  std::span<const double> cell_velocity(int a) const { return cell_velocity_[a]; }
  /// @brief Cell-centred viscous stress divergence ∇·τ, component a [N/m³]: the mean of the
  /// cell's unknown faces of the momentum equation's diffusion (and, depth-averaged, wall
  /// friction) applied to the solved velocity without ε, as the pressure gradient is averaged.
  /// In a steady clear fluid it equals ∇p − ρ g cell by cell.
  std::span<const double> cell_viscous_divergence(int a) const { return cell_viscous_[a]; }
  /// @brief Cell pressure, dynamic + hydrostatic ρ g·r (r from the grid origin) [Pa].
  std::vector<double> cell_pressure() const;
  /// @brief Cell dynamic pressure p − ρ g·r [Pa].
  std::span<const double> dynamic_pressure() const { return pressure_; }
  /// @brief The implicit exchange force density the last step applied, Σ k v / V − K u, back on
  /// the cells (component a) [N/m³]; Σ V of it equals the implicit part of
  /// FluidStepReport::coupling_impulse / dt to round-off. For the momentum-corrected scheme.
  std::span<const double> implicit_exchange_force(int a) const { return implicit_exchange_[a]; }
  /// @brief Current ε_l per cell.
  std::span<const double> void_fraction() const { return eps_; }

  /// @brief Mean x-velocity component of the x-faces in column i (i = 0..nx), area weighted over
  /// the fluid, i.e. ε-weighted superficial flux / area [m/s]. For verification.
  double face_flux_x(int i) const;
  /// @brief Velocity on an x-face [m/s] (i = 0..nx). For verification.
  double face_u(int i, int j, int k) const;

  /// @brief The fields a step carries to the next, for checkpoints (design/state_archive.hpp):
  /// a member added here or to Impl that outlives a step gets its line in fluid.cpp's
  /// definition. Instantiated there for state::StateWriter and state::StateReader.
  template <class Ar>
  void checkpoint_fields(Ar& ar);

 private:
  struct Impl;
  FluidParams params_;
  Grid grid_;
  std::vector<double> eps_, eps_old_, pressure_;
  std::array<std::vector<double>, 3> cell_velocity_;
  std::array<std::vector<double>, 3> cell_gradient_;
  std::array<std::vector<double>, 3> cell_viscous_;
  std::array<std::vector<double>, 3> implicit_exchange_;
  std::unique_ptr<Impl> impl_;
  void update_cell_fields();
};

}  // namespace fracopt::cfd
