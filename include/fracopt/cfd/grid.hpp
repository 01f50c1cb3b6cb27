#pragma once
/// @file
/// @brief The structured fluid grid over the slot (DESIGN.md §6 `/grid`: cells in C order with x
/// fastest, index = i + nx (j + ny k)) and the trilinear cell-centre stencil that the void
/// fraction, the sampling and the reaction spreading all share.

#include <algorithm>
#include <array>
#include <cmath>

namespace fracopt::cfd {

/// @brief A uniform box of nx × ny × nz cells.
struct Grid {
  int nx = 1, ny = 1, nz = 1;
  std::array<double, 3> spacing{1.0, 1.0, 1.0};  ///< cell size dx, dy, dz [m]
  std::array<double, 3> origin{0.0, 0.0, 0.0};   ///< lower corner [m]

  /// @brief Number of cells.
  int cells() const { return nx * ny * nz; }
  /// @brief Linear cell index, x fastest.
  int index(int i, int j, int k) const { return i + nx * (j + ny * k); }
  /// @brief Cell volume [m³].
  double cell_volume() const { return spacing[0] * spacing[1] * spacing[2]; }
  /// @brief Centre coordinate of cell number c along axis a [m].
  double centre(int a, int c) const { return origin[a] + (c + 0.5) * spacing[a]; }
  /// @brief Number of cells along axis a.
  int count(int a) const { return a == 0 ? nx : (a == 1 ? ny : nz); }
};

/// @brief Up to eight cells and their weights (summing to 1) around one point.
struct Stencil {
  std::array<int, 8> cell{};
  std::array<double, 8> weight{};
  int size = 0;
};

/// @brief Trilinear (cloud-in-cell) weights from a point to the surrounding cell centres.
///
/// The kernel is the tent of one cell width on each side: a particle's volume is divided among
/// the cells it overlaps in proportion to its distance from their centres. Beyond the outermost
/// centre (within half a cell of a wall) all weight stays in the boundary cell, so the weights
/// always sum to one and nothing is lost at walls.
inline Stencil trilinear_stencil(const Grid& g, double x, double y, double z) {
  const std::array<double, 3> p{x, y, z};
  std::array<int, 3> lo{};
  std::array<double, 3> frac{};
  std::array<int, 3> width{};
  for (int a = 0; a < 3; ++a) {
    const int n = g.count(a);
    const double s = (p[a] - g.origin[a]) / g.spacing[a] - 0.5;
    int i0 = static_cast<int>(std::floor(s));
    double f = s - i0;
    if (i0 < 0) {
      i0 = 0;
      f = 0.0;
    } else if (i0 >= n - 1) {
      i0 = n - 1;
      f = 0.0;
    }
    lo[a] = i0;
    frac[a] = f;
    width[a] = (f > 0.0) ? 2 : 1;
  }
  Stencil st;
  for (int dk = 0; dk < width[2]; ++dk) {
    const double wz = dk ? frac[2] : 1.0 - frac[2];
    for (int dj = 0; dj < width[1]; ++dj) {
      const double wy = dj ? frac[1] : 1.0 - frac[1];
      for (int di = 0; di < width[0]; ++di) {
        const double wx = di ? frac[0] : 1.0 - frac[0];
        st.cell[st.size] = g.index(lo[0] + di, lo[1] + dj, lo[2] + dk);
        st.weight[st.size] = wx * wy * wz;
        ++st.size;
      }
    }
  }
  return st;
}

}  // namespace fracopt::cfd
