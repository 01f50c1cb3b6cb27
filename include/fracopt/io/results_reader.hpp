#pragma once
/// @file
/// @brief Reads a `simulate` results file back (report, tests, scripts' reference).

#include <filesystem>
#include <memory>
#include <string>

#include "fracopt/io/hdf5_file.hpp"
#include "fracopt/io/results_types.hpp"
#include "fracopt/io/summary.hpp"

namespace fracopt::io {

/// @brief An open results file. Every failure is a fracopt::InputError (exit 2) naming the
/// file: missing, not HDF5, truncated or damaged, not a fracopt results file, another schema.
class ResultsReader {
 public:
  /// @brief Open and check the root schema attribute.
  explicit ResultsReader(const std::filesystem::path& path, OldFormat old = OldFormat::refuse);
  ~ResultsReader();
  ResultsReader(const ResultsReader&) = delete;
  ResultsReader& operator=(const ResultsReader&) = delete;

  /// @brief The design file text as given (attribute /design "json").
  std::string read_design_json() const;
  /// @brief The design's schema string (attribute /design "schema").
  std::string read_design_schema() const;
  /// @brief /summary, parsed and checked (another summary schema is an InputError).
  Summary read_summary() const;
  /// @brief Every /series dataset.
  Series read_series() const;
  /// @brief /grid.
  GridInfo read_grid() const;
  /// @brief Number of snapshots.
  std::size_t snapshot_count() const;
  /// @brief /snapshots/<k>; InputError if k ≥ snapshot_count().
  Snapshot read_snapshot(std::size_t k) const;

 private:
  struct State;
  std::string name_;
  std::unique_ptr<State> state_;
};

}  // namespace fracopt::io
