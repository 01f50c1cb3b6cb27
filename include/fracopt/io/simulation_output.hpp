#pragma once
/// @file
/// @brief Turns a simulation into the two contracts of DESIGN.md §6: the summary JSON and the
/// results file (series and snapshots as the run goes).

#include <filesystem>
#include <memory>
#include <string>

#include "fracopt/design/design.hpp"
#include "fracopt/io/results_writer.hpp"
#include "fracopt/io/summary.hpp"
#include "fracopt/sim/simulation.hpp"

namespace fracopt::io {

/// @brief The summary of a finished (or failed) run.
Summary make_summary(const sim::Scene& scene, const sim::RunResult& result);

/// @brief The summary's "objective" object: the end's pore score, the time averages of C and the
/// score over the final window, and the formulation the run used (outline, V_ref, window,
/// settle rule, stop rule).
ObjectiveSummary make_objective_summary(const sim::Scene& scene, const sim::RunResult& result);

/// @brief The formulation object of make_objective_summary.
nlohmann::ordered_json formulation_json(const sim::Scene& scene);

/// @brief A sim::Observer that writes the results file: /design on start, /series rows and
/// /snapshots as they come; finish() adds /summary and renames the file into place.
class ResultsObserver : public sim::Observer {
 public:
  ResultsObserver(std::filesystem::path path, const design::Design& design);
  ~ResultsObserver() override;
  void on_start(const cfd::Grid* grid) override;
  void on_series(const sim::SeriesPoint& point) override;
  void on_snapshot(const sim::SnapshotView& snapshot) override;
  /// @brief The writer's counters and the bytes of `<out>.partial` as flushed now.
  void save_state(state::StateWriter& writer) override;
  /// @brief Restore `<out>.partial` from the checkpoint (what was written after it is gone) and
  /// continue it.
  void load_state(state::StateReader& reader) override;
  /// @brief Store the summary and move the file to its final name.
  void finish(const Summary& summary);

 private:
  std::filesystem::path path_;
  std::string design_json_;
  std::unique_ptr<ResultsWriter> writer_;
};

}  // namespace fracopt::io
