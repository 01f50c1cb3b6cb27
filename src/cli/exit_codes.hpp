#pragma once

namespace fracopt::cli {

/// Exit codes of DESIGN.md §6: automation depends on them.
enum ExitCode : int {
  kOk = 0,
  kOtherError = 1,
  kBadInput = 2,
  kSimulationFailed = 3,
  /// An output could not be written (fracopt::OutputError): disk full, file too large, locked.
  kOutputFailed = 4,
  /// SIGINT / SIGTERM ended the run: 128 + the signal, as a shell reports a process the signal
  /// killed, so scripts that already test for that see the same code.
  kInterruptedBySigint = 130,
  kInterruptedBySigterm = 143,
};

}  // namespace fracopt::cli
