#pragma once
/// @file
/// @brief The sandbank envelope and its pore volume ratio, paper eqs (15)–(16) with DESIGN.md §2:
///
///   H_j = max over the floor-linked settled particles of column j of (y + r − floor)
///         (linked: a chain of touching settled grains reaches the floor),
///   g_L, g_R = first and last column with H_j > d (one particle diameter) holding at least one
///              packed layer of grains, φ_pack l w d (the minimum bank),
///   V_t = Σ_{j=g_L}^{g_R} l Ĥ_j w, Ĥ the bank's outline: the envelope
///         min(max_{g_L≤k≤j} H_k, max_{j≤k≤g_R} H_k) (default; a channel between pillars is
///         pore) or H_j itself (eq (15) read literally),
///   V_p = Σ over settled particles with centre in columns g_L..g_R of (4/3) π r³,
///   C = 1 − V_p / (V_t φ_pack),
///   pore score S = V_h / (V_t + V_ref), V_h = V_t − V_p/φ_pack the pore volume under the outline
///         beyond a packed bed, V_ref a reference volume: S = C · V_t/(V_t + V_ref), → C for a
///         developed bank (V_t ≫ V_ref) and → 0 as the bank vanishes.
///
/// Du et al., Processes 2025, 13(4), 1062, eqs (15)–(16). φ_pack is the packed solid fraction
/// (the paper's "ε = 0.6"): a bank packed like a random close pack gives C = 0. See
/// docs/metrics.md for every decision (column of a particle, no bank, C < 0).

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "fracopt/design/enums.hpp"
#include "fracopt/metrics/particle_view.hpp"

namespace fracopt::metrics {

using design::BankOutline;

/// @brief The columns: the fluid grid's x cells and the slot's width.
struct ColumnGrid {
  double x0_m = 0.0;      ///< x of the left face of column 0 [m]
  double dx_m = 3e-3;     ///< column width l, the fluid cell's dx [m]; > 0
  std::size_t nx = 100;   ///< number of columns; > 0
  double floor_y_m = 0;   ///< y of the slot floor; heights are measured from it [m]
  double width_m = 2e-3;  ///< slot width w [m]; > 0
};

/// @brief Parameters of the bank evaluation.
struct SandbankOptions {
  double packed_solid_fraction = 0.6;  ///< φ_pack, /bank/packed_solid_fraction; in (0, 1]
  /// One particle diameter d, the height a column must exceed to be bank [m]. 0: twice the mean
  /// radius of the settled particles.
  double particle_diameter_m = 0.0;
  /// Packed layers of its footprint (φ_pack l w d each) a column's settled grains must fill for
  /// the column to be bank; 0 counts any column higher than d (hand-built verification cases).
  double min_layers = 1.0;
  /// Count a settled grain only when touching settled grains link it to the floor (grains held
  /// on the fracture faces above the bank are not bank).
  bool floor_connected = true;
  /// The outline Ĥ_j whose volume is V_t (/bank/outline): the envelope counts a channel between
  /// two pillars as pore; `kColumns` is each column's own H_j (before issue 16).
  BankOutline outline = BankOutline::kEnvelope;
  /// V_ref of the pore score S = V_h / (V_t + V_ref) [m³]; >= 0 (0: S = C). The simulation
  /// passes slot length × width × /bank/score_reference_height_mm.
  double reference_volume_m3 = 0.0;
};

/// @brief The bank at one instant.
struct Sandbank {
  bool has_bank = false;            ///< some column exceeds one particle diameter
  std::vector<double> columns_x_m;  ///< column centres [m], all nx columns
  std::vector<double> height_m;     ///< H_j [m], 0 for a column with no settled particle
  /// Ĥ_j, the outline whose volume is V_t [m]: the envelope or H_j (options.outline) over
  /// g_L..g_R, 0 outside the bank; all nx columns.
  std::vector<double> outline_m;
  std::ptrdiff_t left_column = -1;      ///< g_L, −1 without a bank
  std::ptrdiff_t right_column = -1;     ///< g_R, −1 without a bank
  double left_m = 0.0;                  ///< left face of column g_L [m] (0 without a bank)
  double right_m = 0.0;                 ///< right face of column g_R [m] (0 without a bank)
  double length_m = 0.0;                ///< right_m − left_m [m]
  double max_height_m = 0.0;            ///< max_j H_j over g_L..g_R [m]
  double equilibrium_height_m = 0.0;    ///< median of H_j over bank columns with H_j > d [m]
  double volume_m3 = 0.0;               ///< V_t = Σ l w Ĥ_j over g_L..g_R [m³]
  double column_volume_m3 = 0.0;        ///< Σ l w H_j over g_L..g_R, whatever the outline [m³]
  double pore_volume_m3 = 0.0;          ///< V_h = V_t − V_p/φ_pack [m³] (0 without a bank)
  double reference_volume_m3 = 0.0;     ///< V_ref used [m³]
  double particle_volume_m3 = 0.0;      ///< V_p [m³]
  double settled_volume_m3 = 0.0;       ///< every settled particle in the grid [m³]
  std::size_t settled_count = 0;        ///< settled particles inside the grid
  std::size_t bank_particle_count = 0;  ///< settled particles in columns g_L..g_R
  std::size_t detached_count = 0;       ///< settled particles not linked to the floor
  /// C = 1 − V_p/(V_t φ_pack), not clamped (negative when the bank is denser than φ_pack);
  /// 0 without a bank.
  double pore_volume_ratio = 0.0;
  /// S = V_h / (V_t + V_ref): C · V_t/(V_t + V_ref), unclamped like C; 0 without a bank.
  double pore_score = 0.0;
  double diameter_threshold_m = 0.0;  ///< d actually used [m]
  /// Settled grain volume a column needs to be bank: min_layers × φ_pack l w d [m³].
  double min_column_volume_m3 = 0.0;
  std::vector<std::string> diagnostics;  ///< why C is 0 or out of [0, 1), particles off-grid
};

/// @brief Its members for checkpoints (design/state_archive.hpp): a member added to Sandbank
/// gets its line here.
template <class Ar>
void checkpoint_fields(Ar& ar, Sandbank& b) {
  ar("has_bank", b.has_bank);
  ar("columns_x_m", b.columns_x_m);
  ar("height_m", b.height_m);
  ar("left_column", b.left_column);
  ar("right_column", b.right_column);
  ar("left_m", b.left_m);
  ar("right_m", b.right_m);
  ar("length_m", b.length_m);
  ar("max_height_m", b.max_height_m);
  ar("equilibrium_height_m", b.equilibrium_height_m);
  ar("outline_m", b.outline_m);
  ar("volume_m3", b.volume_m3);
  ar("column_volume_m3", b.column_volume_m3);
  ar("pore_volume_m3", b.pore_volume_m3);
  ar("reference_volume_m3", b.reference_volume_m3);
  ar("particle_volume_m3", b.particle_volume_m3);
  ar("settled_volume_m3", b.settled_volume_m3);
  ar("settled_count", b.settled_count);
  ar("bank_particle_count", b.bank_particle_count);
  ar("detached_count", b.detached_count);
  ar("pore_volume_ratio", b.pore_volume_ratio);
  ar("pore_score", b.pore_score);
  ar("diameter_threshold_m", b.diameter_threshold_m);
  ar("min_column_volume_m3", b.min_column_volume_m3);
  ar("diagnostics", b.diagnostics);
}

/// @brief Evaluate the bank from the particles and their settled flags (1 = settled), e.g. from
/// SettleTracker::update. Particles whose centre lies outside the columns are ignored and
/// counted in a diagnostic. Throws std::invalid_argument on mismatched lengths or bad options.
Sandbank compute_sandbank(const ParticleView& particles, std::span<const std::uint8_t> settled,
                          const ColumnGrid& grid, const SandbankOptions& options = {});

/// @brief Settled particle volume over injected particle volume, 0 when nothing was injected.
double placed_fraction(double settled_volume_m3, double injected_volume_m3);

}  // namespace fracopt::metrics
