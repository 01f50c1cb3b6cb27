#pragma once
/// @file
/// @brief `fidelity.csv` of the speed-vs-accuracy study (`fracopt bench fidelity`): one row per
/// variant and seed, each with its knobs, what it measured and its errors against the reference
/// of its seed; read back to append to it or to redraw its chart.

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "fracopt/sim/fidelity_study.hpp"

namespace fracopt::io {

/// The header line of fidelity.csv.
extern const char* const kFidelityCsvHeader;

/// @brief The row of `m`, its errors against `ref` (NaN without a successful reference), on
/// `scene` (scene_fingerprint).
std::string fidelity_csv_line(const sim::FidelityMeasurement& m,
                              const sim::FidelityMeasurement* ref, const std::string& scene);

/// @brief The file's text: the header, then `lines` as they are.
std::string fidelity_csv_text(const std::vector<std::string>& lines);

/// @brief A fidelity.csv read back: the header and the rows, each as many cells as the header.
struct FidelityCsv {
  std::filesystem::path file;
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;

  /// @throws fracopt::InputError when there is no such column.
  std::size_t column(const std::string& name) const;
  /// @brief The cell as a number. @throws fracopt::InputError naming the line and column.
  double number(std::size_t row, std::size_t col) const;
};

/// @throws fracopt::InputError for a file that cannot be read or a row of the wrong width.
FidelityCsv read_fidelity_csv(const std::filesystem::path& file);

/// @brief Which scene a row was measured on: FNV-1a (64 bit) of the design file's bytes. Any edit
/// of the file, even one that changes nothing, makes its rows another scene's: --append then
/// refuses rather than put two scenes' errors on one chart.
std::string scene_fingerprint(const std::string& design_path);

/// @brief The rows kept from an earlier fidelity.csv, and which of them measured what.
struct KeptRows {
  FidelityCsv csv;
  bool present = false;

  /// @brief The row measuring `v` with `seed` on this scene, if the file has one that ran to the
  /// end with the knobs `v` asks for.
  std::optional<std::size_t> find(const sim::FidelityVariant& v, std::uint64_t seed) const;
  /// @brief What row `r` measured, as the measurement of `v` with `seed`.
  sim::FidelityMeasurement measurement(std::size_t r, const sim::FidelityVariant& v,
                                       std::uint64_t seed) const;
  /// @brief The rows in this version's columns (kFidelityCsvHeader), to be written back: a
  /// column an older file lacks is filled in (adhesive_steps_per_contact 0 and baseline
  /// reference, which is what those rows ran with; cpu_s and bank_height_m "nan", not recorded).
  std::vector<std::string> lines() const;
};

/// @brief The rows of `file` to append to (none when it does not exist).
/// @throws fracopt::InputError for a row of another scene or knob columns out of order.
KeptRows keep_rows(const std::filesystem::path& file, const std::string& scene);

/// @brief One successful row, as the chart draws it.
struct FidelityCsvPoint {
  std::string variant;
  std::uint64_t seed = 0;
  double wall_s = 0.0, abs_dc = 0.0, abs_dexited = 0.0, abs_dplaced = 0.0;
  double c = 0.0;  ///< the reference's C; NaN on the other rows (not read)
};
/// @brief Every row whose status is ok, in file order.
std::vector<FidelityCsvPoint> ok_points(const FidelityCsv& csv);

}  // namespace fracopt::io
