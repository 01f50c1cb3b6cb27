#pragma once
// Small designs for the simulation tests, built from JSON text so that they pass through the same
// parser and validator as a user's file.

#include <string>

#include "fracopt/design/load.hpp"

namespace fracopt::sim::testing {

/// A 30 × 20 × 2 mm slot; `body` adds or overrides top-level blocks (JSON members, no braces).
inline design::Design small_design(const std::string& body) {
  const std::string text = R"({
    "schema": "fracopt.design/1", "name": "test-scene",
    "slot": {"length_mm": 30, "height_mm": 20, "width_mm": 2},
    "output": {"snapshot_interval_s": 0.05, "series_interval_s": 0.01},
    )" + body + "}";
  return design::parse_design(text, "test-scene.json");
}

}  // namespace fracopt::sim::testing
