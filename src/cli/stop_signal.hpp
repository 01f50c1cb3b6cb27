#pragma once
// Ctrl-C / SIGTERM during a long run. The first signal asks every run in the process to end at
// its next step (sim::stop_signal): simulate finalises what exists, optimize and sweep journal
// what finished and drop the evaluation in flight. A second signal ends the process at once.

#include <csignal>

#include "fracopt/sim/stop.hpp"

#include "exit_codes.hpp"

namespace fracopt::cli {

inline bool stop_requested() {
  return sim::stop_signal().load() != 0;
}

/// The documented exit code of a run a signal stopped (exit_codes.hpp).
inline int interrupted_exit_code() {
  return 128 + (sim::stop_signal().load() == 0 ? SIGINT : sim::stop_signal().load());
}

inline void install_stop_handler() {
  auto handler = [](int sig) {
    int none = 0;
    if (!sim::stop_signal().compare_exchange_strong(none, sig)) {
      std::signal(sig, SIG_DFL);
      std::raise(sig);
    }
  };
  std::signal(SIGINT, handler);
  std::signal(SIGTERM, handler);
}

}  // namespace fracopt::cli
