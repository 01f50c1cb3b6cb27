#pragma once
/// @file
/// @brief The plain data of a `simulate` results file (DESIGN.md §6): grid, series rows and
/// snapshot views for writing, owned copies for reading. Layout: docs/results-file.md.

#include <array>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

namespace fracopt::io {

/// @brief The fluid grid: cells in C order with x fastest (index = i + nx (j + ny k)).
struct GridInfo {
  std::array<std::uint64_t, 3> shape{0, 0, 0};  ///< nx, ny, nz (nz = 1 when depth-averaged)
  std::array<double, 3> origin_m{0, 0, 0};      ///< corner of cell (0, 0, 0) [m]
  std::array<double, 3> spacing_m{0, 0, 0};     ///< dx, dy, dz [m]
  /// @brief nx ny nz.
  std::size_t cells() const { return shape[0] * shape[1] * shape[2]; }
  bool operator==(const GridInfo&) const = default;
};

/// @brief One observation of /series.
struct SeriesRow {
  double time_s = 0.0;  ///< model time [s]
  std::uint64_t injected = 0, settled = 0, exited = 0;
  double bank_height_m = 0.0;      ///< Sandbank::max_height_m [m]
  double pore_volume_ratio = 0.0;  ///< C at this time
};

/// @brief Particles of one snapshot, structure of arrays, all spans of length n.
struct ParticleSnapshotView {
  std::span<const double> x, y, z;        ///< [m]
  std::span<const double> vx, vy, vz;     ///< [m/s]
  std::span<const double> radius;         ///< [m]
  std::span<const double> age_s;          ///< wetted age [s]
  std::span<const std::int32_t> cluster;  ///< cluster label, −1 for none
};

/// @brief Cell-centred fluid fields of one snapshot, spans of length GridInfo::cells().
struct FluidSnapshotView {
  std::span<const double> ux, uy, uz;     ///< [m/s]
  std::span<const double> pressure;       ///< [Pa]
  std::span<const double> void_fraction;  ///< fluid volume fraction ε_l
};

/// @brief /series read back: one entry per observation in each vector.
struct Series {
  std::vector<double> time_s;
  std::vector<std::uint64_t> injected, settled, exited;
  std::vector<double> bank_height_m, pore_volume_ratio;
};

/// @brief A snapshot read back. position and velocity are n×3 row-major (x, y, z per particle);
/// fluid velocity is cells×3. `has_fluid` is false when the run wrote no fluid fields.
struct Snapshot {
  double time_s = 0.0;
  std::vector<double> position, velocity, radius, age_s;
  std::vector<std::int32_t> cluster;
  bool has_fluid = false;
  std::vector<double> fluid_velocity, pressure, void_fraction;
  /// @brief Number of particles.
  std::size_t particle_count() const { return radius.size(); }
};

}  // namespace fracopt::io
