#pragma once
/// @file
/// @brief Typed errors that cross module boundaries; the CLI maps each to an exit code.

#include <stdexcept>
#include <string>
#include <vector>

namespace fracopt {

/// @brief Bad input from the user: a design file, a results file or an argument (exit code 2).
/// `messages` holds every problem found, one line each, already prefixed with the file and JSON
/// pointer where one applies (`designs/x.json: /fluid/viscosity_mPa_s: must be > 0, got -3`).
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<std::string> messages)
      : std::runtime_error(join(messages)), messages_(std::move(messages)) {}
  explicit InputError(const std::string& message) : InputError(std::vector<std::string>{message}) {}
  const std::vector<std::string>& messages() const { return messages_; }

 private:
  static std::string join(const std::vector<std::string>& lines) {
    std::string out;
    for (const auto& l : lines) {
      if (!out.empty()) out += '\n';
      out += l;
    }
    return out;
  }
  std::vector<std::string> messages_;
};

/// @brief An output that could not be written (exit code 4): the folder refuses it, the disk is
/// full, the file is too large for the limits or locked by another process. The message names
/// the file and the reason; nothing incomplete is left under the final name.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// @brief A feature whose engine is not built yet (exit code 1). Never faked.
class NotImplemented : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace fracopt
