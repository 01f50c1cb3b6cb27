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
#include "fracopt/io/xdmf.hpp"

namespace fracopt::io {

/// @brief The root attribute "schema" of a results file.
inline constexpr std::string_view kResultsSchema = "fracopt.results/1";

/// @brief The sidecar's path: the results path with its extension replaced by ".xmf".
std::filesystem::path xdmf_path_for(const std::filesystem::path& results_path);

/// @brief What a writer keeps beside the file: restored with the file from a checkpoint.
struct ResultsWriterState {
  std::uint64_t rows = 0;
  double last_time_s = 0.0;
  std::vector<XdmfSnapshot> written;
  GridInfo grid;
  bool has_summary = false;
};

/// @brief Its members for checkpoints (design/state_archive.hpp).
template <class Ar>
void checkpoint_fields(Ar& ar, ResultsWriterState& s) {
  ar("rows", s.rows);
  ar("last_time_s", s.last_time_s);
  ar("written", s.written);
  ar("grid", s.grid);
  ar("has_summary", s.has_summary);
}

/// @brief An open results file. Not copyable; one writer per file.
class ResultsWriter {
 public:
  /// @brief Create `<path>.partial` with /design (attributes "json" = design_json, "schema" =
  /// design_schema) and /grid. Throws std::runtime_error if it cannot be created.
  ResultsWriter(std::filesystem::path path, const std::string& design_json,
                const std::string& design_schema, const GridInfo& grid);
  /// @brief Continue `<path>.partial` (restored from a checkpoint): open it for writing, with
  /// the counters it had. Throws std::runtime_error if it cannot be opened or lacks a dataset.
  ResultsWriter(std::filesystem::path path, const ResultsWriterState& state);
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

  /// @brief Write everything HDF5 holds in memory to `<path>.partial`, so that a copy of the
  /// file's bytes now is a complete HDF5 file (a checkpoint copies it).
  void flush();
  /// @brief The counters beside the file (for a checkpoint).
  ResultsWriterState state() const;
  /// @brief Throws std::runtime_error if another process holds `<path>.partial`'s lock.
  static void refuse_if_locked(const std::filesystem::path& path);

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
