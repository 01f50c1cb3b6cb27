#pragma once
/// @file
/// @brief One finished evaluation as the journal and the `/evaluations` table store it.
///
/// A plain value shared by `io` (which writes it) and `optimize` (which produces it): `io` comes
/// before `optimize` in the module order, so the record lives here.

#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace fracopt::io {

/// @brief One evaluation of the objective: where, at which fidelity and seed, and what came back.
struct EvaluationRecord {
  std::uint64_t index = 0;  ///< order of completion in the run, 0-based, new evaluations only
  std::string phase;        ///< "screen" or "confirm"
  std::vector<double> x;    ///< design variables in model units (same order as the run's)
  std::string fidelity;     ///< fidelity preset label, e.g. "screening"
  std::uint64_t seed = 0;   ///< random seed of the evaluation
  bool ok = false;          ///< false: failed (instability, NaN, exception); see diagnostic
  double pore_volume_ratio = 0.0;  ///< objective as measured (NaN when failed), dimensionless
  double placed_fraction = 0.0;    ///< settled / injected particle volume (NaN when failed)
  /// time-averaged pore score (NaN when failed, and in journals written before it existed)
  double pore_score = 0.0;
  double objective = 0.0;    ///< value the optimizer saw: measured, or the failure penalty
  double wall_time_s = 0.0;  ///< wall-clock time of the evaluation, s
  std::string diagnostic;    ///< why it failed, or empty
  std::string summary_json;  ///< the evaluator's summary JSON (DESIGN.md §6), may be empty
};

/// @brief JSON object of a record; x and all doubles keep round-trip precision, NaN as null.
nlohmann::json to_json(const EvaluationRecord& record);

/// @brief Record from its JSON object; throws nlohmann::json::exception on a malformed object.
EvaluationRecord evaluation_record_from_json(const nlohmann::json& j);

}  // namespace fracopt::io
