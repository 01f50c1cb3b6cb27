// libFuzzer target: any bytes as an optimize/sweep journal (JSON lines), read from a file as
// `--resume` reads it. Only fracopt::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/journal_file.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/fracopt-fuzz-journal-" + std::to_string(::getpid());
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    (void)fracopt::io::read_journal(path);
  } catch (const fracopt::InputError&) {
  }
  std::remove(path.c_str());
  return 0;
}
