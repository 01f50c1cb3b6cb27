#pragma once
/// @file
/// @brief Coating adhesion (paper eqs (8)–(9)), a contact-area cohesion like LIGGGHTS `cohesion
/// sjkr` (cohesion_model_sjkr.h).
///
/// Paper:  F_vis = K π (R* δ − δ²/4) · P/P_max, attractive along the normal, while δ > 0,
///         K = F_vis,max / (π (R*_max δ_n,max − δ_n,max²/4)).
/// sjkr:   F = k A, A = π a² the area of the circle where the undeformed spheres intersect:
///         A = −π/4 (r−R_i−R_j)(r+R_i−R_j)(r−R_i+R_j)(r+R_i+R_j)/r²  (equal radii: π(Rδ − δ²/4));
///         wall: A = π(2Rδ − δ²).
/// The paper's area uses R* = R/2 for equal spheres where sjkr uses R, so K_paper ≈ 2 k_sjkr
/// (exact to O(δ/R)); `AdhesionArea::kSjkrLens` reproduces sjkr exactly for comparisons.

#include <cmath>
#include <numbers>

namespace fracopt::physics {

/// @brief Which contact area the adhesion multiplies.
enum class AdhesionArea {
  kPaper,     ///< π (R* δ − δ²/4), Du et al. 2025 eq (8)
  kSjkrLens,  ///< the geometric intersection area of the undeformed spheres (LIGGGHTS sjkr)
};

/// @brief Paper contact area π (R* δ − δ²/4) [m²], never negative.
inline double paper_adhesion_area(double r_star, double overlap) {
  const double a = std::numbers::pi * (r_star * overlap - 0.25 * overlap * overlap);
  return a > 0.0 ? a : 0.0;
}

/// @brief sjkr intersection area of two spheres R_i, R_j [m] at centre distance r [m].
inline double sjkr_lens_area(double r_i, double r_j, double r) {
  const double a = -0.25 * std::numbers::pi * (r - r_i - r_j) * (r + r_i - r_j) * (r - r_i + r_j) *
                   (r + r_i + r_j) / (r * r);
  return a > 0.0 ? a : 0.0;
}

/// @brief sjkr wall area π(2Rδ − δ²) [m²].
inline double sjkr_wall_area(double radius, double overlap) {
  const double a = std::numbers::pi * (2.0 * radius * overlap - overlap * overlap);
  return a > 0.0 ? a : 0.0;
}

/// @brief Coating stiffness K [Pa] from the maximum adhesion force F_vis,max [N] reached at the
/// reference overlap δ_n,max [m] of the pair with the largest R*_max [m] (paper eq (9)).
inline double adhesion_k_from_max(double f_vis_max, double r_star_max, double overlap_max) {
  return f_vis_max / paper_adhesion_area(r_star_max, overlap_max);
}

/// @brief δ_n,max [m] of the reading "F_vis,max is the adhesion at the resting contact"
/// (docs/dem.md): the overlap where the Hertz repulsion 4/3 E* √R* δ^{3/2} of the pair with
/// R*_max [m] balances the adhesion at full softening. Since eq (9) makes that adhesion exactly
/// F_vis,max [N] at δ_n,max, the balance is 4/3 E*[Pa] √R*_max δ_n,max^{3/2} = F_vis,max:
/// δ_n,max = (3 F_vis,max / (4 E* √R*_max))^{2/3}, exactly (no small-overlap approximation).
inline double resting_reference_overlap(double f_vis_max, double e_star, double r_star_max) {
  return std::cbrt(std::pow(0.75 * f_vis_max / (e_star * std::sqrt(r_star_max)), 2.0));
}

/// @brief The overlap [m] where an adhesive contact rests at full softening: the Hertz repulsion
/// 4/3 E* √R* δ^{3/2} balances the adhesion K π (c δ − q δ²), the area of the law written with
/// its linear coefficient c [m] and quadratic one q: the paper's area π (R* δ − δ²/4) is c = R*,
/// q = 1/4, for a pair (R* = R/2 for equal spheres) and for a wall (R* = R); sjkr's wall area
/// π (2Rδ − δ²) is c = 2R, q = 1. Dividing by δ leaves √δ = 3 K π (c − q δ) / (4 E* √R*), whose
/// fixed point is reached from the q = 0 root in a few iterations (δ/c is 1e-3 at these forces).
/// With K from the resting reading and the pair's own c, q, R*, E* it is δ_n,max.
/// @param k K [Pa]; @param r_star R* [m]; @param e_star E* [Pa]
inline double adhesive_rest_overlap(double k, double r_star, double e_star, double c, double q) {
  const double a = 3.0 * k * std::numbers::pi / (4.0 * e_star * std::sqrt(r_star));
  double delta = a * a * c * c;
  for (int i = 0; i < 50; ++i) {
    const double root = a * (c - q * delta);
    const double next = root > 0.0 ? root * root : 0.0;
    if (next == delta) break;
    delta = next;
  }
  return delta;
}

/// @brief Pull-off force [N] of an adhesive pair at full softening: the largest tension the
/// contact holds, max_δ (K c δ − 4/3 E* √R* δ^{3/2}) = 4 (K c)³ / (27 (4/3 E* √R*)²) with
/// c = π R* (the paper's area to O(δ/R*), which it is at these sub-µm overlaps).
/// Invariant under the fidelity's E* → s E*, K → s^{2/3} K. With K from the "resting" reading of
/// the same pair it is (4/27) F_vis,max whatever the materials.
/// @param k K [Pa]; @param r_star R* [m]; @param e_star E* [Pa]
inline double adhesive_pull_off_force(double k, double r_star, double e_star) {
  const double kc = k * std::numbers::pi * r_star;
  const double a = 4.0 / 3.0 * e_star * std::sqrt(r_star);
  return 4.0 * kc * kc * kc / (27.0 * a * a);
}

/// @brief Paper adhesion magnitude K π (R* δ − δ²/4) P/P_max [N] (attractive).
inline double paper_adhesion_force(double k, double r_star, double overlap, double p_ratio) {
  return k * paper_adhesion_area(r_star, overlap) * p_ratio;
}

/// @brief The stiff time scale of an adhesive contact resting at its equilibrium overlap [s].
///
/// For small δ the coating force is K c δ (c = dA/dδ at δ → 0: π R* for the paper's area, π R
/// for the sjkr pair lens of equal spheres, 2π R for the sjkr wall). Hertz balances it at
/// δ_eq = (3 K c / (4 E* √R*))², where the Hertz stiffness is S = 2 E* √(R* δ_eq) = 1.5 K c
/// whatever E* is. The half period π √(m*/S) of that spring is what the explicit step must
/// resolve once F_vis,max is large enough that it is shorter than the impact's Hertz contact
/// time (pull-off ∝ K³/E*², so the coating sets the step beyond F_vis,max ≈ 1e-4 N for the
/// paper's 0.4 mm grains; docs/calibration.md).
/// @param k K [Pa]; @param area_coefficient c [m]; @param m_star effective mass [kg]
inline double adhesive_contact_time(double k, double area_coefficient, double m_star) {
  return std::numbers::pi * std::sqrt(m_star / (1.5 * k * area_coefficient));
}

}  // namespace fracopt::physics
