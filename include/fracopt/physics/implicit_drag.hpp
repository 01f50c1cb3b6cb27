#pragma once
/// @file
/// @brief The semi-implicit particle-side drag update shared by the DEM integrator and the
/// coupling (DESIGN.md §2 "Coupling"). A packed bank's drag relaxation time is shorter than the
/// fluid step, so drag is never applied as an explicit force.

#include <cmath>

namespace fracopt::physics {

/// @brief Exact solution over one step of  m dv/dt = k (u − v) + F  with k, u, F held constant.
///
/// v(dt) = v∞ + (v0 − v∞) e^{−k dt / m},  v∞ = u + F / k.
/// Unconditionally stable for any k ≥ 0 (k → 0 gives v0 + F dt / m). The drag impulse over the
/// step, for the fluid's reaction (momentum conservation to round-off), is
///   J = m (v(dt) − v0) − F dt.
/// @param v0   particle velocity component at the start of the step [m/s]
/// @param u    fluid velocity component at the particle [m/s]
/// @param F    every other force on the particle along this component (contacts, gravity,
///             pressure gradient, adhesion) [N]
/// @param k    drag exchange coefficient per particle, V_p β / (1 − ε_l) [kg/s]
/// @param m    particle mass [kg]
/// @param dt   time step [s]
/// @return velocity at the end of the step [m/s]
/// @brief The factor 1 − e^{−k dt / m} of implicit_drag_velocity. It is the same for a
/// particle's three components, so the integrator computes it once per particle (the profile's
/// largest single cost was three expm1 calls per particle, docs/profile.md).
struct DragRelaxation {
  double a = 0.0;      ///< k dt / m
  double relax = 0.0;  ///< 1 − e^{−a}; unused below a = 1e-12 (the k → 0 limit)
};

inline DragRelaxation drag_relaxation(double k, double m, double dt) {
  const double a = k * dt / m;
  // -expm1(-a) = 1 − e^{−a}, accurate for small a.
  return {a, a < 1e-12 ? 0.0 : -std::expm1(-a)};
}

/// @brief implicit_drag_velocity with the relaxation factor of drag_relaxation(k, m, dt):
/// bit-identical to it.
inline double implicit_drag_velocity(double v0, double u, double F, double k, double m, double dt,
                                     const DragRelaxation& r) {
  if (r.a < 1e-12) return v0 + F * dt / m;
  const double v_inf = u + F / k;
  return v0 + (v_inf - v0) * r.relax;
}

inline double implicit_drag_velocity(double v0, double u, double F, double k, double m, double dt) {
  return implicit_drag_velocity(v0, u, F, k, m, dt, drag_relaxation(k, m, dt));
}

}  // namespace fracopt::physics
