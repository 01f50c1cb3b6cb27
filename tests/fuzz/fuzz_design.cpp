// libFuzzer target: any bytes as a design file. Bad input must end in fracopt::InputError (exit
// code 2); any other exception, a crash or a sanitizer report is a bug.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    (void)fracopt::design::parse_design(text, "fuzz.json");
  } catch (const fracopt::InputError& e) {
    // Every message names the source it is about.
    for (const auto& m : e.messages()) {
      if (m.rfind("fuzz.json", 0) != 0) __builtin_trap();
    }
  }
  return 0;
}
