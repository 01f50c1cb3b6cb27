#pragma once
/// @file
/// @brief The four transport stages of coated proppant (Du et al. 2025, §3.1 and conclusion 2):
/// contact softening, bank growth along the height, placement along the length, equilibrium.
///
/// Detection (docs/metrics.md "Transport stages"): the bank-height series H(t) is fitted by a
/// continuous three-piece linear function with free knots τ1 < τ2 (least squares, knots on the
/// sample times). Softening starts at the first sample; height growth at τ1 (or at the first
/// sample when the bank rises from the start); length placement at τ2 when the third piece is a
/// plateau (slope ≤ plateau_slope_ratio × rise slope); equilibrium at the first sample after τ2
/// from which both H and the bank length L stay within steady_tolerance of their final values for
/// at least min_steady_s.

#include <cstddef>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace fracopt::metrics {

/// @brief The stages in the order they occur; names as in the summary JSON (DESIGN.md §6).
enum class TransportStage { kSoftening, kHeightGrowth, kLengthPlacement, kEquilibrium };

/// @brief "softening", "height_growth", "length_placement" or "equilibrium".
std::string_view to_string(TransportStage stage);
/// @brief Inverse of to_string; std::nullopt for any other text.
std::optional<TransportStage> transport_stage_from_string(std::string_view name);

/// @brief Thresholds of the detector.
struct StageOptions {
  double min_rise_m = 2e-3;  ///< the growth piece must gain at least this height [m]
  double rise_share = 0.5;   ///< ... and at least this share of the fitted series' total gain
  double plateau_slope_ratio = 0.25;  ///< plateau: slope ≤ this × the growth slope
  double steady_tolerance = 0.05;     ///< relative band around the final H and L
  double min_steady_s = 0.2;          ///< equilibrium must last at least this long [s]
  std::size_t max_knots = 120;        ///< candidate knot times (the samples, thinned evenly)
};

/// @brief A detected stage and the model time it begins.
struct StageStart {
  TransportStage stage;
  double start_s;
};

/// @brief What the detector found; `stages` holds only the stages reached, in order.
struct StageDetection {
  std::vector<StageStart> stages;
  double knot1_s = 0.0, knot2_s = 0.0;              ///< fitted knots τ1, τ2 [s]
  double slope1 = 0.0, slope2 = 0.0, slope3 = 0.0;  ///< fitted slopes of the pieces [m/s]
  std::vector<std::string> diagnostics;             ///< why a stage was not reached
};

/// @brief Detect the stages from series sampled at increasing `time_s` [s]: the bank height H
/// (Sandbank::max_height_m) [m] and length L (Sandbank::length_m) [m]. Throws
/// std::invalid_argument on mismatched lengths or times that do not increase.
StageDetection detect_transport_stages(std::span<const double> time_s,
                                       std::span<const double> bank_height_m,
                                       std::span<const double> bank_length_m,
                                       const StageOptions& options = {});

}  // namespace fracopt::metrics
