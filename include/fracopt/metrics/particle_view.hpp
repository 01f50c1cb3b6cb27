#pragma once
/// @file
/// @brief Read-only structure-of-arrays view of particles, the only particle input of `metrics`.

#include <cstddef>
#include <span>

namespace fracopt::metrics {

/// @brief Particle centres and radii, one entry per particle, SI units [m]. All spans have the
/// same length; the metrics never keep them beyond the call.
struct ParticleView {
  std::span<const double> x;       ///< along the slot length, from the inlet face [m]
  std::span<const double> y;       ///< height [m]
  std::span<const double> z;       ///< across the slot width [m]
  std::span<const double> radius;  ///< [m]

  /// @brief Number of particles (length of `x`).
  std::size_t size() const { return x.size(); }
};

}  // namespace fracopt::metrics
