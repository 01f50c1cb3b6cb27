// libFuzzer target: any bytes as a summary JSON file (`fracopt report`, sweep and optimize
// journals embed them). Only fracopt::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/json_text.hpp"
#include "fracopt/io/summary.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  try {
    const auto s = fracopt::io::summary_from_json(
        fracopt::design::parse_ordered_json_text(text, "fuzz.json"), "fuzz.json");
    // What was read must write back: the reader accepts nothing the writer cannot represent.
    (void)fracopt::io::to_json(s);
  } catch (const fracopt::InputError&) {
  }
  return 0;
}
