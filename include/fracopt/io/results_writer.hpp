#pragma once
/// @file
/// @brief Writes the `simulate` results file (HDF5) and its XDMF 3 sidecar (DESIGN.md §6).
///
/// Everything goes to `<out>.partial` while the run lasts; close() writes /summary, the sidecar
/// `<out stem>.xmf`, and renames both into place. A run that fails (status "failed") still ends
/// with close(), so what it wrote is kept; a crash or an exception that skips close() leaves only
/// `<out>.partial`, never a truncated file under the final name.

#include <filesystem>
#include <memory>
#include <string>

#include "fracopt/io/results_types.hpp"
#include "fracopt/io/summary.hpp"

namespace fracopt::io {

/// @brief The root attribute "schema" of a results file.
inline constexpr std::string_view kResultsSchema = "fracopt.results/1";

/// @brief The sidecar's path: the results path with its extension replaced by ".xmf".
std::filesystem::path xdmf_path_for(const std::filesystem::path& results_path);

/// @brief An open results file. Not copyable; one writer per file.
class ResultsWriter {
 public:
  /// @brief Create `<path>.partial` with /design (attributes "json" = design_json, "schema" =
  /// design_schema) and /grid. Throws std::runtime_error if it cannot be created.
  ResultsWriter(std::filesystem::path path, const std::string& design_json,
                const std::string& design_schema, const GridInfo& grid);
  ResultsWriter(const ResultsWriter&) = delete;
  ResultsWriter& operator=(const ResultsWriter&) = delete;
  /// @brief Without close(): closes the HDF5 file and leaves it as `<path>.partial`.
  ~ResultsWriter();

  /// @brief Append one row to every /series dataset. Times must increase.
  void append_series(const SeriesRow& row);

  /// @brief Write /snapshots/<k> (k = 0, 1, ...) at model time `time_s` [s]; `fluid` null for
  /// a run without fluid fields. Throws std::invalid_argument on spans of the wrong length.
  void write_snapshot(double time_s, const ParticleSnapshotView& particles,
                      const FluidSnapshotView* fluid = nullptr);

  /// @brief Store the summary as /summary (attribute "json"); the last call wins.
  void write_summary(const Summary& summary);

  /// @brief Write the sidecar and rename both files into place. Throws std::logic_error if no
  /// summary was written (a file under the final name always has one).
  void close();

  /// @brief Snapshots written so far.
  std::size_t snapshot_count() const;
  /// @brief The final path.
  const std::filesystem::path& path() const { return path_; }

 private:
  struct State;
  std::filesystem::path path_;
  std::unique_ptr<State> state_;
};

}  // namespace fracopt::io
