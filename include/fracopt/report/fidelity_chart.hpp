#pragma once
/// @file
/// @brief The speed-vs-accuracy chart of the fidelity study (DESIGN.md §3): each variant's
/// error against `reference` over its wall time.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "fracopt/report/gnuplot.hpp"

namespace fracopt::report {

/// @brief One variant as measured.
struct FidelityPoint {
  std::string name;          ///< variant name, [a-z0-9_+]+
  double wall_time_s = 0.0;  ///< its wall time [s]
  double abs_dC = 0.0;       ///< |C − C_reference| [-]
  double abs_dexited = 0.0;  ///< |exited/injected − reference's| [-]
  double abs_dplaced = 0.0;  ///< |placed fraction − reference's| [-]
  std::uint64_t seed = 0;    ///< its seed, shown in the label; 0: a one-seed study, no label
};

/// @brief Log-scale wall time against each error, one labelled point per variant. The three
/// errors are drawn side by side because C alone is 0 for every variant of a scene that forms
/// no bank; the transport fractions still show what the knobs change. `seed_scatter_dC`, when
/// given, is the reference's own seed-to-seed |ΔC|, drawn as the noise floor.
ChartSpec fidelity_chart(const std::vector<FidelityPoint>& points, const std::string& scene,
                         std::optional<double> seed_scatter_dC = std::nullopt);

}  // namespace fracopt::report
