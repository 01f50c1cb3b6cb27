#pragma once
/// @file
/// @brief The run summary, the automation contract of DESIGN.md §6 (`fracopt.summary/1`),
/// written by `simulate --summary` and stored as /summary in the results file.

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include <nlohmann/json.hpp>

namespace fracopt::io {

/// @brief The summary schema this code writes and the only one it reads.
inline constexpr std::string_view kSummarySchema = "fracopt.summary/1";

/// @brief "ok"; "failed" (exit code 3, the diagnostics say why); "interrupted" (SIGINT or
/// SIGTERM ended the run early: exit code 130 or 143, the summary describes what was reached).
enum class RunStatus { kOk, kFailed, kInterrupted };

/// @brief The sandbank block. Edges and equilibrium height are null in the JSON when there is
/// no bank (docs/results-file.md).
struct BankSummary {
  std::optional<double> left_m;                ///< left face of column g_L [m]
  std::optional<double> right_m;               ///< right face of column g_R [m]
  std::optional<double> equilibrium_height_m;  ///< [m]
  double volume_m3 = 0.0;                      ///< V_t [m³]
  double particle_volume_m3 = 0.0;             ///< V_p [m³]
  std::vector<double> columns_x_m;             ///< column centres [m]
  std::vector<double> height_m;                ///< H_j [m], same length as columns_x_m
};

/// @brief Particle counts at the end of the run.
struct ParticleCounts {
  std::uint64_t injected = 0, settled = 0, exited = 0, in_flight = 0;
  std::uint64_t clusters = 0;  ///< adhesive clusters of two or more particles
};

/// @brief A transport stage and its start [s]; name is one of "softening", "height_growth",
/// "length_placement", "equilibrium".
struct StageEntry {
  std::string name;
  double start_s = 0.0;
  bool operator==(const StageEntry&) const = default;
};

/// @brief Time steps taken.
struct StepCounts {
  std::uint64_t dem = 0, cfd = 0;
};

/// @brief Wall seconds of the run by phase (sim::PhaseTimes, docs/profile.md): the optional
/// "timing" object, last in the JSON; summaries written before it existed have none.
struct TimingSummary {
  double dem_neighbour_s = 0.0;  ///< neighbour-list builds and re-sorts [s]
  double dem_forces_s = 0.0;     ///< DEM forces and integration [s]
  double dem_other_s = 0.0;      ///< outlet removal, injection, softening refresh [s]
  double fluid_s = 0.0;          ///< fluid step [s]
  double coupling_s = 0.0;       ///< void fraction, fluid at particles, exchange fields [s]
  double observers_s = 0.0;      ///< series, snapshots, bank and cluster metrics, writes [s]
  double other_s = 0.0;          ///< health checks, steady test, progress [s]
  bool operator==(const TimingSummary&) const = default;
};

/// @brief The continuous objective and the time averages (issue 16): the optional "objective"
/// object, before "timing"; summaries written before it existed have none (docs/results-file.md).
struct ObjectiveSummary {
  double pore_score = 0.0;                          ///< S = V_h / (V_t + V_ref) at the end
  double pore_volume_m3 = 0.0;                      ///< V_h = V_t − V_p/φ_pack at the end [m³]
  double reference_volume_m3 = 0.0;                 ///< V_ref [m³]
  double end_time_s = 0.0;                          ///< model time the run ended [s]
  double window_start_s = 0.0, window_end_s = 0.0;  ///< planned averaging window [s]
  std::uint64_t samples = 0;                        ///< instants averaged
  double pore_volume_ratio_mean = 0.0, pore_volume_ratio_std = 0.0;
  double pore_score_mean = 0.0, pore_score_std = 0.0;
  /// What was computed: {"outline", "reference_height_m", "average_window", "settle_rule", ...,
  /// "stop_rule", ...}; must be an object holding a string "outline".
  nlohmann::ordered_json formulation = nlohmann::ordered_json::object();
  bool operator==(const ObjectiveSummary&) const = default;
};

/// @brief Every field of the summary JSON.
struct Summary {
  std::string design;  ///< the design's name
  RunStatus status = RunStatus::kOk;
  double pore_volume_ratio = 0.0;  ///< C, eqs (15)–(16)
  BankSummary bank;
  ParticleCounts particles;
  std::vector<StageEntry> stages;  ///< the stages reached, in order
  /// {"preset": "...", every knob ...}; must be an object holding a string "preset".
  nlohmann::ordered_json fidelity = nlohmann::ordered_json::object();
  double wall_time_s = 0.0;
  StepCounts steps;
  std::vector<std::string> diagnostics;
  std::optional<ObjectiveSummary> objective;  ///< written only when set
  std::optional<TimingSummary> timing;        ///< written only when set
};

/// @brief "ok" / "failed" / "interrupted".
std::string_view to_string(RunStatus status);

/// @brief The summary as JSON, keys in the order of DESIGN.md §6. Throws std::invalid_argument
/// if a value cannot be represented (non-finite number, bad stage name, fidelity without preset,
/// columns and heights of different length).
nlohmann::ordered_json to_json(const Summary& summary);

/// @brief Parse and check a summary. Throws fracopt::InputError listing every problem as
/// `<source>: <JSON pointer>: <what>`, including another schema version and unknown keys.
Summary summary_from_json(const nlohmann::ordered_json& json, const std::string& source);

/// @brief Write the summary JSON (indented, trailing newline) via `<path>.partial` and rename.
void write_summary_file(const std::filesystem::path& path, const Summary& summary);

/// @brief Read a summary JSON file; fracopt::InputError if missing, not JSON or not valid.
Summary read_summary_file(const std::filesystem::path& path);

}  // namespace fracopt::io
