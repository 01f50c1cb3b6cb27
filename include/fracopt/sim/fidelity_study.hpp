#pragma once
/// @file
/// @brief The variants of the speed-vs-accuracy study (DESIGN.md §3, issue 6): the three
/// presets and each of `standard`'s and `screening`'s knobs applied alone to `reference`, so
/// the chart shows what every knob costs in accuracy and buys in time.

#include <string>
#include <vector>

#include "fracopt/design/design.hpp"
#include "fracopt/sim/fidelity.hpp"

namespace fracopt::sim {

/// @brief One point of the study.
struct FidelityVariant {
  std::string name;         ///< [a-z0-9_+]+, e.g. "reference+soft_contacts"
  std::string description;  ///< what differs from reference, in words
  Fidelity fidelity;
};

/// @brief `reference` first (the baseline the others are measured against), then `standard`,
/// `screening`, and the single knobs on `reference`: the DEM step of `standard`, the fluid
/// steps of `standard` and `screening`, the softened contacts of `screening`, the 3-D fluid.
/// The design's numerics overrides apply to every variant as make_fidelity applies them.
std::vector<FidelityVariant> fidelity_variants(const design::Design& design);

}  // namespace fracopt::sim
