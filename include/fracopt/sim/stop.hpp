#pragma once
/// @file
/// @brief Asking a running simulation to stop: set from a SIGINT/SIGTERM handler (cli), read by
/// run_simulation once per fluid step. A process-wide flag because a signal handler can reach
/// nothing else, and every run in the process (simulate, or an optimizer's evaluation) must end.

#include <atomic>

namespace fracopt::sim {

/// @brief The number of the signal that asked the runs of this process to stop; 0 while none
/// has. Lock-free, so a signal handler may store to it.
inline std::atomic<int>& stop_signal() {
  static std::atomic<int> signal{0};
  static_assert(std::atomic<int>::is_always_lock_free);
  return signal;
}

}  // namespace fracopt::sim
