#pragma once
// One System's state written as a checkpoint writes it (System::checkpoint_fields,
// docs/robustness.md "Checkpoints") and read into another, through a temporary file.
#include <cstdint>
#include <cstdio>
#include <memory>
#include <stdexcept>
#include <string>

#include "fracopt/dem/system.hpp"
#include "fracopt/design/state_archive.hpp"

namespace fracopt::dem::testing {

/// @throws whatever `to` throws reading the state (a refused checkpoint); the file is closed
/// either way.
inline void checkpoint_round_trip(System& from, System& to,
                                  const std::string& kind = "dem-checkpoint") {
  const std::unique_ptr<std::FILE, int (*)(std::FILE*)> f(std::tmpfile(), &std::fclose);
  if (!f) throw std::runtime_error("checkpoint_round_trip: no temporary file");
  state::StateWriter w(f.get(), kind);
  from.checkpoint_fields(w);
  const long end = std::ftell(f.get());
  std::rewind(f.get());
  state::StateReader r(f.get(), kind, 0, static_cast<std::uint64_t>(end));
  to.checkpoint_fields(r);
  r.finish();
}

}  // namespace fracopt::dem::testing
