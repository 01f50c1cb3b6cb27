#pragma once
// What the pair and wall law passes share: the particles they read as plain pointers (their loops
// vectorise over them).
#include <cstdint>

#include "fracopt/dem/particles.hpp"
#include "fracopt/physics/contact_law.hpp"

namespace fracopt::dem {

struct LawParticles {
  const double *rad, *mass, *pr;
  const double *vx, *vy, *vz, *wx, *wy, *wz;
};

inline LawParticles law_particles(const Particles& pa, const double* p_ratio) {
  return {pa.radius.data(), pa.mass.data(), p_ratio,      pa.vx.data(), pa.vy.data(),
          pa.vz.data(),     pa.wx.data(),   pa.wy.data(), pa.wz.data()};
}

/// law(q0, q1, q2) with entry k's epsd2 rolling history h[3..5][k], or with a throw-away one
/// for the models that keep none (h[3..5] are null then).
template <physics::RollingModel kRolling, class Law>
physics::ContactForces with_rolling_history(double* const* h, std::uint32_t k, Law&& law) {
  if constexpr (kRolling == physics::RollingModel::kEpsd2) {
    return law(h[3][k], h[4][k], h[5][k]);
  } else {
    double none0 = 0.0, none1 = 0.0, none2 = 0.0;
    return law(none0, none1, none2);
  }
}

}  // namespace fracopt::dem
