#pragma once
// Ctrl-C / SIGTERM during a long run: finish the evaluation in flight, keep the journal, stop.

#include <atomic>
#include <csignal>

namespace fracopt::cli {

inline std::atomic<bool>& stop_requested() {
  static std::atomic<bool> flag{false};
  return flag;
}

inline void install_stop_handler() {
  auto handler = [](int) { stop_requested() = true; };
  std::signal(SIGINT, handler);
  std::signal(SIGTERM, handler);
}

}  // namespace fracopt::cli
