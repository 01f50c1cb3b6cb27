#pragma once
/// @file
/// @brief The checkpoint file of `simulate` (docs/robustness.md "Checkpoints"): the whole state
/// of a run, beside its results file, written atomically.
///
/// Layout: 16 bytes of magic "FRACOPT CKPT\r\n\x1a\n", u32 format version, u32 zero, u64 payload
/// length, the payload (records, design/state_archive.hpp), u64 checksum of the payload. The
/// payload starts with the identity records (identity.*), then the run's (run.*).

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <memory>
#include <string>

#include "fracopt/design/state_archive.hpp"

namespace fracopt::io {

/// @brief The checkpoint format this fracopt writes and reads.
inline constexpr std::uint32_t kCheckpointVersion = 1;

/// @brief `<out>.checkpoint`.
std::filesystem::path checkpoint_path(const std::filesystem::path& results_path);

/// @brief What a checkpoint must match to be continued by a run.
struct CheckpointIdentity {
  std::string design_name;
  std::uint64_t design_hash = 0;  ///< of the design's JSON text, variables included
  std::string fidelity;           ///< preset name
  std::uint64_t seed = 0;
  std::int64_t threads = 0;  ///< recorded, not compared: the result does not depend on it
};

/// @brief The checksum design_hash uses (state::Checksum of the text).
std::uint64_t text_hash(std::string_view text);

/// @brief Write `<path>.partial` (the identity, then `fields`), fsync it and rename it onto
/// `path`. Throws OutputError naming the file and the reason; the partial file is removed then.
void write_checkpoint(const std::filesystem::path& path, const CheckpointIdentity& identity,
                      double time_s, const std::function<void(state::StateWriter&)>& fields);

/// @brief An open checkpoint whose envelope (magic, version, length, checksum) was checked and
/// whose identity and model time were read; reader() stands at the run's first record.
class CheckpointReader {
 public:
  /// @throws fracopt::InputError naming the file and what was expected: not a checkpoint,
  /// another format version, truncated, damaged (checksum).
  explicit CheckpointReader(const std::filesystem::path& path);
  /// @brief Throws InputError naming the file, both values and the remedy unless the checkpoint
  /// is of this design, fidelity, seed and thread count.
  void check(const CheckpointIdentity& expected) const;
  const CheckpointIdentity& identity() const { return identity_; }
  /// @brief Model time of the checkpoint [s].
  double time_s() const { return time_s_; }
  ~CheckpointReader();
  CheckpointReader(const CheckpointReader&) = delete;
  CheckpointReader& operator=(const CheckpointReader&) = delete;
  /// @brief The records after the identity; the run reads them and calls finish() on it.
  state::StateReader& reader() { return *reader_; }

 private:
  std::string name_;
  std::FILE* file_ = nullptr;
  std::unique_ptr<state::StateReader> reader_;
  CheckpointIdentity identity_;
  double time_s_ = 0.0;
};

/// @brief Check the envelope and walk every record's header without a run to read them into
/// (the fuzz target). Throws InputError on any defect.
void scan_checkpoint(const std::filesystem::path& path);

}  // namespace fracopt::io
