#pragma once
/// @file
/// @brief The whole contact law of one contact, once: Hertz normal force with damping, the
/// tangential history spring with its Coulomb cap, the coating adhesion, rolling resistance
/// (cdt, epsd2 or none). Particle pairs and walls both call it (a wall is the partner with
/// v_j = ω_j = 0, lever_j = 0, R* = R_i, m* = m_i).
///
/// It is the composition of hertz_mindlin, hertz_normal_force, tangential_force, cdt_torque and
/// epsd2_torque written without branches (selects instead), so that the DEM's loops over the
/// touching contacts vectorise for every rolling model; the rolling model is a template argument
/// so that the unused models cost nothing. tests/physics/contact_law_test.cpp holds the kernel
/// to that composition, to round-off, for all three models, pairs and walls.

#include <cmath>
#include <type_traits>

#include "fracopt/physics/hertz_mindlin.hpp"
#include "fracopt/physics/rolling.hpp"

namespace fracopt::physics {

/// @brief What a contact law needs besides the contact: one pair kind's constants.
struct ContactLawConstants {
  double e_star = 0;   ///< effective Young's modulus E* [Pa]
  double g_star = 0;   ///< effective shear modulus G* [Pa]
  double damp = 0;     ///< −2 √(5/6) β, β = restitution_beta(e) (≥ 0)
  double mu = 0;       ///< static friction μ_s
  double mu_roll = 0;  ///< rolling friction μ_r
  double dt = 0;       ///< time step [s]
  /// √(S_t/S_n) = √(4 G*/E*): c_t = c_n √(S_t/S_n) saves a square root per contact.
  double ct_over_cn = 0;
};

/// @brief Constants of one pair kind from its materials and coefficients.
inline ContactLawConstants contact_law_constants(double e_star, double g_star, double restitution,
                                                 double mu, double mu_roll, double dt) {
  return {e_star,
          g_star,
          -2.0 * kSqrtFiveOverSix * restitution_beta(restitution),
          mu,
          mu_roll,
          dt,
          std::sqrt(4.0 * g_star / e_star)};
}

/// @brief The force and torques one contact puts on its two sides.
struct ContactForces {
  double f0, f1, f2;     ///< force on i [N] (j receives −f)
  double ti0, ti1, ti2;  ///< torque on i [N m]
  double tj0, tj1, tj2;  ///< torque on j [N m]
  /// The dashpots acting: normal c_n, and tangential c_t while the contact sticks (0 when it
  /// slides: the capped spring has none) [kg/s]. What implicit damping needs (docs/dem.md).
  double damp_n, damp_t;
};

/// @brief One step of one touching contact (δ > 0).
/// @param e0,e1,e2        unit normal from j to i
/// @param delta           overlap δ > 0 [m]
/// @param r_star, m_star  effective radius [m] and mass [kg]
/// @param lever_i,lever_j distance from each centre to the contact point [m] (wall: the centre's
///                        distance to the plane, and 0)
/// @param vr0,vr1,vr2     v_i − v_j [m/s]
/// @param wi*, wj*        angular velocities [rad/s]
/// @param f_adhesion      attractive adhesion magnitude along the normal [N] (0: none)
/// @param h0,h1,h2        tangential displacement history ξ [m] (in/out)
/// @param q0,q1,q2        epsd2 rolling torque history [N m] (in/out; untouched otherwise)
template <RollingModel kRolling>
inline ContactForces contact_law(const ContactLawConstants& c, double e0, double e1, double e2,
                                 double delta, double r_star, double m_star, double lever_i,
                                 double lever_j, double vr0, double vr1, double vr2, double wi0,
                                 double wi1, double wi2, double wj0, double wj1, double wj2,
                                 double f_adhesion, double& h0, double& h1, double& h2, double& q0,
                                 double& q1, double& q2) {
  // Hertz–Mindlin stiffness and damping (hertz_mindlin).
  const double a = std::sqrt(r_star * delta);
  const double sn = 2.0 * c.e_star * a;
  const double kt = 8.0 * c.g_star * a;
  const double kn = 2.0 / 3.0 * sn;
  const double cn = c.damp * std::sqrt(sn * m_star);
  const double ct = cn * c.ct_over_cn;
  // Relative velocity at the contact point, tangential part.
  const double vn = vr0 * e0 + vr1 * e1 + vr2 * e2;
  const double wc0 = lever_i * wi0 + lever_j * wj0;
  const double wc1 = lever_i * wi1 + lever_j * wj1;
  const double wc2 = lever_i * wi2 + lever_j * wj2;
  const double vt0 = vr0 - vn * e0 - (wc1 * e2 - wc2 * e1);
  const double vt1 = vr1 - vn * e1 - (wc2 * e0 - wc0 * e2);
  const double vt2 = vr2 - vn * e2 - (wc0 * e1 - wc1 * e0);
  const double fn = kn * delta - cn * vn;  // hertz_normal_force
  const double fn_abs = std::fabs(fn);
  // Tangential history, projected into the tangent plane, Coulomb cap (tangential_force).
  double s0 = h0 + vt0 * c.dt, s1 = h1 + vt1 * c.dt, s2 = h2 + vt2 * c.dt;
  const double sd = s0 * e0 + s1 * e1 + s2 * e2;
  s0 -= sd * e0;
  s1 -= sd * e1;
  s2 -= sd * e2;
  const double fs0 = -kt * s0, fs1 = -kt * s1, fs2 = -kt * s2;
  const double fs_sq = fs0 * fs0 + fs1 * fs1 + fs2 * fs2;
  const double limit = c.mu * fn_abs;
  const bool slide = fs_sq > limit * limit;
  const double ratio = slide ? limit / std::sqrt(fs_sq) : 1.0;
  const double ft0 = slide ? fs0 * ratio : fs0 - ct * vt0;
  const double ft1 = slide ? fs1 * ratio : fs1 - ct * vt1;
  const double ft2 = slide ? fs2 * ratio : fs2 - ct * vt2;
  // Sliding: the spring rescaled onto the cap, ξ = F_t / (−k_t) = ratio · ξ (no division).
  h0 = slide ? s0 * ratio : s0;
  h1 = slide ? s1 * ratio : s1;
  h2 = slide ? s2 * ratio : s2;
  // Normal force with the adhesion's pull, tangential force, and the friction torque.
  const double fnt = fn - f_adhesion;
  ContactForces out;
  out.f0 = fnt * e0 + ft0;
  out.f1 = fnt * e1 + ft1;
  out.f2 = fnt * e2 + ft2;
  const double tq0 = e1 * ft2 - e2 * ft1, tq1 = e2 * ft0 - e0 * ft2, tq2 = e0 * ft1 - e1 * ft0;
  double m0 = 0.0, m1 = 0.0, m2 = 0.0;  // rolling torque on i (j receives −m)
  if constexpr (kRolling != RollingModel::kNone) {
    const double wr0 = wi0 - wj0, wr1 = wi1 - wj1, wr2 = wi2 - wj2;
    const double wn = wr0 * e0 + wr1 * e1 + wr2 * e2;
    const double p0 = wr0 - wn * e0, p1 = wr1 - wn * e1, p2 = wr2 - wn * e2;
    if constexpr (kRolling == RollingModel::kCdt) {
      // cdt_torque
      const double mag = std::sqrt(p0 * p0 + p1 * p1 + p2 * p2);
      const double s = mag > 0.0 ? -c.mu_roll * (kn * delta) * r_star / mag : 0.0;
      m0 = s * p0;
      m1 = s * p1;
      m2 = s * p2;
    } else {
      // epsd2_torque
      const double kr = kt * r_star * r_star;
      double g0 = q0 + kr * p0 * c.dt, g1 = q1 + kr * p1 * c.dt, g2 = q2 + kr * p2 * c.dt;
      const double cap = c.mu_roll * fn_abs * r_star;
      const double mag2 = g0 * g0 + g1 * g1 + g2 * g2;
      const double s = mag2 > cap * cap ? cap / std::sqrt(mag2) : 1.0;
      g0 *= s;
      g1 *= s;
      g2 *= s;
      q0 = g0;
      q1 = g1;
      q2 = g2;
      m0 = -g0;
      m1 = -g1;
      m2 = -g2;
    }
  }
  out.ti0 = -lever_i * tq0 + m0;
  out.ti1 = -lever_i * tq1 + m1;
  out.ti2 = -lever_i * tq2 + m2;
  out.tj0 = -lever_j * tq0 - m0;
  out.tj1 = -lever_j * tq1 - m1;
  out.tj2 = -lever_j * tq2 - m2;
  out.damp_n = cn;
  out.damp_t = slide ? 0.0 : ct;
  return out;
}

/// @brief Calls f(std::integral_constant<RollingModel, m>{}) for the run-time model m, so that
/// a loop templated on the model is chosen once, outside the loop.
template <class F>
decltype(auto) visit_rolling(RollingModel m, F&& f) {
  switch (m) {
    case RollingModel::kCdt:
      return f(std::integral_constant<RollingModel, RollingModel::kCdt>{});
    case RollingModel::kEpsd2:
      return f(std::integral_constant<RollingModel, RollingModel::kEpsd2>{});
    case RollingModel::kNone:
      break;
  }
  return f(std::integral_constant<RollingModel, RollingModel::kNone>{});
}

}  // namespace fracopt::physics
