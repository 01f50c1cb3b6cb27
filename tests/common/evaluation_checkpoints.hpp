#pragma once
// The per-evaluation checkpoints an optimize or sweep run leaves in a folder
// (`<out>.journal.eval-<hash>.checkpoint`, docs/robustness.md).
#include <filesystem>
#include <string>
#include <vector>

namespace fracopt::testing {

inline std::vector<std::filesystem::path> evaluation_checkpoints(const std::filesystem::path& dir) {
  const std::string suffix = ".checkpoint";
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name.find(".eval-") != std::string::npos && name.size() > suffix.size() &&
        name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
      out.push_back(e.path());
  }
  return out;
}

}  // namespace fracopt::testing
