#pragma once
/// @file
/// @brief When a run writes checkpoints and what they must match: one policy for `simulate` and
/// for every evaluation of `optimize` and `sweep` (docs/robustness.md "Checkpoints").

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

#include "fracopt/design/design.hpp"
#include "fracopt/io/checkpoint_file.hpp"
#include "fracopt/sim/simulation.hpp"

namespace fracopt::io {

/// @brief Without an interval from the user, a checkpoint every 10 wall minutes (and one when a
/// signal ends the run): a killed hour-long run loses at most that much.
inline constexpr double kDefaultCheckpointWallS = 600.0;

/// @brief What a checkpoint of `scene`, built from `design` (its variables set), at `fidelity`
/// and `seed` must match to be continued.
CheckpointIdentity run_identity(const sim::Scene& scene, const design::Design& design,
                                const std::string& fidelity, std::uint64_t seed);

/// @brief The checkpoints a run writes to `file`: `every_model_s` none, one every
/// kDefaultCheckpointWallS of wall time; S > 0, each S of model time; 0, none at all. Every
/// policy but 0 also writes one when a signal ends the run. `resume` is left to the caller.
sim::Checkpointing checkpoint_policy(const std::filesystem::path& file,
                                     const CheckpointIdentity& identity,
                                     std::optional<double> every_model_s);

}  // namespace fracopt::io
