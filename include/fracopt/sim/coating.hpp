#pragma once
/// @file
/// @brief The coating's adhesion as the design fixes it (K of eq (9) and its δ_n,max, from the
/// design's own materials, before any fidelity scaling), and the check of a scene's bond against
/// what would break it (docs/dem.md "Adhesion and softening").

#include <optional>
#include <string>

#include "fracopt/dem/params.hpp"
#include "fracopt/design/design.hpp"

namespace fracopt::sim {

/// @brief K of eq (9) and what it was formed from.
struct CoatingAdhesion {
  bool resting = true;               ///< δ_n,max by the "resting" reading (else given)
  double reference_overlap_m = 0.0;  ///< δ_n,max [m]
  double r_star_max_m = 0.0;         ///< R*_max: two of the largest grains [m]
  double e_star_Pa = 0.0;            ///< the design's own grain–grain E* (unscaled) [Pa]
  double k_Pa = 0.0;                 ///< K [Pa], before the fidelity's stiffness scaling
};

/// @brief The design's coating adhesion. "resting": δ_n,max = (3 F_vis,max / (4 E* √R*_max))^{2/3}
/// with the design's unscaled E* (physics::resting_reference_overlap), so the pair with R*_max
/// rests at full softening where its adhesion is F_vis,max; the fidelity then scales E* by s and
/// K by s^{2/3}, which keeps that force and the pull-off.
CoatingAdhesion coating_adhesion(const design::Design& design);

/// @brief A mean grain held on a fracture face by the coating at full softening (particle-wall
/// adhesion on): what holds it in place against the fluid. The sliding and rolling caps are the
/// contact law's at rest, μ_w and μ_r,w times the Hertz force F_rest; a face-held grain rolls
/// once the drag's torque about its contact passes the rolling cap, long before the drag passes
/// the sliding cap (reports/paper-calibration/README.md measures it).
struct FaceCheck {
  double rest_force_N = 0.0;    ///< Hertz force (= the adhesion) at the resting overlap [N]
  double pull_off_N = 0.0;      ///< the largest normal tension the face contact holds [N]
  double sliding_cap_N = 0.0;   ///< μ_w F_rest [N]
  double rolling_cap_Nm = 0.0;  ///< μ_r,w F_rest R [N m]; 0 without a rolling model
  /// The slip speed [m/s] whose Stokes drag 3 π μ d v reaches the sliding cap; none when dry.
  std::optional<double> sliding_slip_m_s;
  /// The slip speed [m/s] whose Stokes drag's torque 3 π μ d v R reaches the rolling cap.
  std::optional<double> rolling_slip_m_s;
  /// @brief "face contact at full softening: rests at ... N ..."
  std::string describe() const;
};

/// @brief A bond of two mean grains at full softening against a grain's weight and the drag of
/// the slurry on it.
struct BondCheck {
  double pull_off_N = 0.0;              ///< physics::adhesive_pull_off_force with the scene's E*, K
  double weight_N = 0.0;                ///< submerged weight of a mean grain (its weight when dry)
  std::optional<double> drag_N;         ///< the design's drag law on a mean grain at rest in the
                                        ///< slurry velocity, ε_l = 1; none without a flow
  std::optional<double> stokes_drag_N;  ///< 3 π μ d U, the same grain at Re → 0
  std::optional<FaceCheck> face;        ///< with particle-wall adhesion on

  double pull_off_over_weight() const { return pull_off_N / weight_N; }
  std::optional<double> pull_off_over_drag() const {
    return drag_N ? std::optional<double>(pull_off_N / *drag_N) : std::nullopt;
  }
  /// @brief The diagnostic line: "bond of two grains at full softening: pull-off ... N = ...
  /// grain weights ..."
  std::string describe() const;
};

/// @brief The bond check of a scene's DEM parameters (K, E*, gravity already set).
/// @param fluid_density ρ_f [kg/m³], 0 in a dry scene; @param viscosity μ [Pa s];
/// @param slurry_velocity U [m/s], 0 in still fluid or a dry scene
BondCheck bond_check(const dem::Params& params, const design::Design& design, double fluid_density,
                     double viscosity, double slurry_velocity);

}  // namespace fracopt::sim
