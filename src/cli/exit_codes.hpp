#pragma once

namespace fracopt::cli {

/// Exit codes of DESIGN.md §6: automation depends on them.
enum ExitCode : int {
  kOk = 0,
  kOtherError = 1,
  kBadInput = 2,
  kSimulationFailed = 3,
};

}  // namespace fracopt::cli
