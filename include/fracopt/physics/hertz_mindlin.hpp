#pragma once
/// @file
/// @brief Hertz–Mindlin no-slip contact (paper eq (7); LIGGGHTS 3.8 `model hertz tangential
/// history`, normal_model_hertz.h and tangential_model_history.h).
///
/// Normal:      F_n = 4/3 E* √R* δ^{3/2} − c_n v_n,  S_n = 2 E* √(R* δ),
///              c_n = −2 √(5/6) β √(S_n m*),  β = ln e / √(ln² e + π²)
/// Tangential:  S_t = 8 G* √(R* δ), F_t = −S_t ξ − c_t v_t (ξ the accumulated tangential
///              displacement, projected into the current tangent plane), c_t = −2 √(5/6) β √(S_t
///              m*), capped at μ_s |F_n| (F_n the Hertz force without adhesion; damping off while
///              sliding).
/// Effective values (LIGGGHTS global_properties.cpp):
///   1/E* = (1−ν_i²)/E_i + (1−ν_j²)/E_j,  1/G* = 2(2−ν_i)(1+ν_i)/E_i + 2(2−ν_j)(1+ν_j)/E_j,
///   R* = R_i R_j/(R_i+R_j) (wall: R_i), m* = m_i m_j/(m_i+m_j) (wall: m_i).
/// References: Tsuji, Tanaka, Ishida, Powder Technol. 71 (1992) 239; Di Renzo & Di Maio, Chem. Eng.
/// Sci. 59 (2004) 525; Du et al., Processes 13 (2025) 1062, eq (7).

#include <cmath>
#include <numbers>

namespace fracopt::physics {

inline constexpr double kSqrtFiveOverSix = 0.91287092917527685576;

/// @brief Young's modulus from shear modulus [Pa] and Poisson ratio: E = 2 G (1 + ν).
inline double youngs_from_shear(double shear_modulus, double poisson) {
  return 2.0 * shear_modulus * (1.0 + poisson);
}

/// @brief Effective Young's modulus E* [Pa] of two materials (E [Pa], ν).
inline double effective_youngs(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / ((1.0 - nu_i * nu_i) / e_i + (1.0 - nu_j * nu_j) / e_j);
}

/// @brief Effective shear modulus G* [Pa] of two materials (E [Pa], ν), LIGGGHTS convention.
inline double effective_shear(double e_i, double nu_i, double e_j, double nu_j) {
  return 1.0 / (2.0 * (2.0 - nu_i) * (1.0 + nu_i) / e_i + 2.0 * (2.0 - nu_j) * (1.0 + nu_j) / e_j);
}

/// @brief Damping ratio β = ln e / √(ln² e + π²) for a coefficient of restitution 0 < e ≤ 1 (β ≤
/// 0).
inline double restitution_beta(double e) {
  const double l = std::log(e);
  return l / std::sqrt(l * l + std::numbers::pi * std::numbers::pi);
}

/// @brief Elastic Hertz normal force 4/3 E* √R* δ^{3/2} [N] for overlap δ [m].
inline double hertz_elastic_force(double e_star, double r_star, double overlap) {
  return 4.0 / 3.0 * e_star * std::sqrt(r_star * overlap) * overlap;
}

/// @brief Stiffnesses and damping of one Hertz–Mindlin contact at overlap δ.
struct HertzContact {
  double kn;  ///< secant normal stiffness 4/3 E*√(R*δ) [N/m]; elastic force = kn δ
  double cn;  ///< normal damping coefficient [kg/s], ≥ 0
  double kt;  ///< tangential stiffness S_t = 8 G*√(R*δ) [N/m]
  double ct;  ///< tangential damping coefficient [kg/s], ≥ 0
};

/// @brief Hertz–Mindlin stiffness and damping for overlap δ > 0 [m].
/// @param beta  restitution_beta(e) (≤ 0)
inline HertzContact hertz_mindlin(double e_star, double g_star, double r_star, double m_star,
                                  double beta, double overlap) {
  const double a = std::sqrt(r_star * overlap);
  const double sn = 2.0 * e_star * a;
  const double st = 8.0 * g_star * a;
  const double damp = -2.0 * kSqrtFiveOverSix * beta;
  return {2.0 / 3.0 * sn, damp * std::sqrt(sn * m_star), st, damp * std::sqrt(st * m_star)};
}

/// @brief Normal force magnitude along e_n (from j to i) [N]: kn δ − cn v_n, v_n = (v_i − v_j)·e_n
/// (< 0 approaching). Not clipped: the damping may pull at the end of a contact (LIGGGHTS default
/// `limitForce off`), which is what makes the input restitution come out exactly.
inline double hertz_normal_force(const HertzContact& c, double overlap, double vn) {
  return c.kn * overlap - c.cn * vn;
}

/// @brief One step of the tangential history spring with Coulomb cap (LIGGGHTS
/// tangential_model_history.h). Updates the displacement ξ in place and writes the force on i.
/// @param xi      accumulated tangential displacement [m] (in/out), already in the tangent plane
/// @param vt      tangential relative velocity at the contact point, v_i − v_j side [m/s]
/// @param fn_abs  |F_n| of the Hertz force (elastic + damping, no adhesion) [N]
/// @param mu      static friction coefficient
/// @param ft      tangential force on i [N] (out)
/// @return true when the contact slides (|F_t| = μ |F_n|)
inline bool tangential_force(const HertzContact& c, double xi[3], const double vt[3], double fn_abs,
                             double mu, double ft[3]) {
  const double fs0 = -c.kt * xi[0], fs1 = -c.kt * xi[1], fs2 = -c.kt * xi[2];
  const double fs2sum = fs0 * fs0 + fs1 * fs1 + fs2 * fs2;
  const double limit = mu * fn_abs;
  if (fs2sum > limit * limit) {
    const double ratio = limit / std::sqrt(fs2sum);
    ft[0] = fs0 * ratio;
    ft[1] = fs1 * ratio;
    ft[2] = fs2 * ratio;
    const double inv = c.kt > 0.0 ? -1.0 / c.kt : 0.0;
    xi[0] = ft[0] * inv;
    xi[1] = ft[1] * inv;
    xi[2] = ft[2] * inv;
    return true;
  }
  ft[0] = fs0 - c.ct * vt[0];
  ft[1] = fs1 - c.ct * vt[1];
  ft[2] = fs2 - c.ct * vt[2];
  return false;
}

/// @brief Elastic Hertz contact duration 2.87 (m*² / (R* E*² v))^{1/5} [s] of a head-on impact at
/// relative normal speed v [m/s] (Johnson, Contact Mechanics, 1985, §11.4).
inline double hertz_contact_time(double e_star, double r_star, double m_star, double v) {
  return 2.87 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2);
}

/// @brief Rayleigh time T_R = π R √(ρ/G) / (0.1631 ν + 0.8766) [s] of a sphere of radius R [m],
/// density ρ [kg/m³], shear modulus G [Pa] (Li, Xu, Thornton, Powder Technol. 160 (2005) 219).
inline double rayleigh_time(double radius, double density, double shear_modulus, double poisson) {
  return std::numbers::pi * radius * std::sqrt(density / shear_modulus) /
         (0.1631 * poisson + 0.8766);
}

}  // namespace fracopt::physics
