#include "fracopt/io/checkpoint_policy.hpp"

#include "fracopt/design/variables.hpp"

namespace fracopt::io {

CheckpointIdentity run_identity(const sim::Scene& scene, const design::Design& design,
                                const std::string& fidelity, std::uint64_t seed) {
  return {scene.name, text_hash(design::design_json_with_variables(design).dump()), fidelity, seed,
          scene.dem.threads};
}

sim::Checkpointing checkpoint_policy(const std::filesystem::path& file,
                                     const CheckpointIdentity& identity,
                                     std::optional<double> every_model_s) {
  sim::Checkpointing c;
  if (every_model_s) {
    c.every_model_s = *every_model_s;
    c.on_signal = *every_model_s > 0;
  } else {
    c.every_wall_s = kDefaultCheckpointWallS;
  }
  if (c.every_model_s > 0 || c.every_wall_s > 0 || c.on_signal) {
    c.save = [file, identity](double t, const auto& fields) {
      write_checkpoint(file, identity, t, fields);
    };
  }
  return c;
}

}  // namespace fracopt::io
