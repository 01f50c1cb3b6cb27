#pragma once
// One self-overwriting progress line on stderr: model time, particles, wall time and time left.

#include <cstdio>

#include "fracopt/sim/simulation.hpp"

namespace fracopt::cli {

class ProgressLine {
 public:
  explicit ProgressLine(bool enabled) : enabled_(enabled) {}
  void show(const sim::Progress& p) {
    if (!enabled_) return;
    std::fprintf(stderr,
                 "\r  t = %6.3f / %.3f s   %8zu particles   %6.0f s elapsed   ~%.0f s left   ",
                 p.time_s, p.duration_s, p.particles, p.wall_s, p.eta_s);
    std::fflush(stderr);
    shown_ = true;
  }
  void clear() {
    if (shown_) std::fprintf(stderr, "\n");
    shown_ = false;
  }

 private:
  bool enabled_;
  bool shown_ = false;
};

}  // namespace fracopt::cli
