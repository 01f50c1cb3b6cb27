#pragma once
/// @file
/// @brief Rolling resistance models (LIGGGHTS 3.8 rolling_model_cdt.h, rolling_model_epsd2.h).
///
/// cdt (constant directional torque, EDEM "type A" with LIGGGHTS's lever arm):
///   M_i = −μ_r (k_n δ) R* ω_r/|ω_r|,  ω_r = ω_i − ω_j projected into the tangent plane,
///   k_n δ the elastic Hertz force only. No limiter: near ω_r = 0 the torque flips the spin every
///   step (chatter).
/// epsd2 (elastic-plastic spring, no dashpot; Iwashita & Oda 1998, Ai et al. Powder Technol. 206
///   (2011) 269): M += k_r ω_r dt, k_r = k_t R*², |M| ≤ μ_r |F_n| R*, M_i = −M; history zeroed
///   when the contact opens; not rotated with the contact.

#include <cmath>

#include "fracopt/design/enums.hpp"

namespace fracopt::physics {

/// @brief Rolling model selected by the design.
using design::RollingModel;

/// @brief cdt torque on i [N m] (j receives the opposite).
/// @param wr        relative angular velocity ω_i − ω_j [rad/s]
/// @param en        unit normal from j to i
/// @param fn_el     elastic Hertz force k_n δ [N]
/// @param mu_r      rolling friction coefficient
/// @param r_star    lever arm R* [m] (wall: R_i)
inline void cdt_torque(const double wr[3], const double en[3], double fn_el, double mu_r,
                       double r_star, double m[3]) {
  const double wn = wr[0] * en[0] + wr[1] * en[1] + wr[2] * en[2];
  const double w0 = wr[0] - wn * en[0], w1 = wr[1] - wn * en[1], w2 = wr[2] - wn * en[2];
  const double mag = std::sqrt(w0 * w0 + w1 * w1 + w2 * w2);
  if (mag <= 0.0) {
    m[0] = m[1] = m[2] = 0.0;
    return;
  }
  const double s = -mu_r * fn_el * r_star / mag;
  m[0] = s * w0;
  m[1] = s * w1;
  m[2] = s * w2;
}

/// @brief epsd2 torque on i [N m]; updates the spring history `hist` [N m] (j receives −m).
/// @param kt      tangential stiffness 8 G*√(R*δ) [N/m]
/// @param fn_abs  |F_n| of the Hertz force (elastic + damping) [N]
inline void epsd2_torque(double hist[3], const double wr[3], const double en[3], double kt,
                         double fn_abs, double mu_r, double r_star, double dt, double m[3]) {
  const double wn = wr[0] * en[0] + wr[1] * en[1] + wr[2] * en[2];
  const double kr = kt * r_star * r_star;
  hist[0] += kr * (wr[0] - wn * en[0]) * dt;
  hist[1] += kr * (wr[1] - wn * en[1]) * dt;
  hist[2] += kr * (wr[2] - wn * en[2]) * dt;
  const double cap = mu_r * fn_abs * r_star;
  const double mag2 = hist[0] * hist[0] + hist[1] * hist[1] + hist[2] * hist[2];
  if (mag2 > cap * cap) {
    const double s = cap / std::sqrt(mag2);
    hist[0] *= s;
    hist[1] *= s;
    hist[2] *= s;
  }
  m[0] = -hist[0];
  m[1] = -hist[1];
  m[2] = -hist[2];
}

}  // namespace fracopt::physics
