// libFuzzer target: any bytes as a simulate checkpoint (`--resume` reads it), read from a file.
// Each input is read twice: as it is (the envelope's checks: magic, version, length, checksum),
// and with its length field and checksum made to fit, so that the fuzzer gets past the checksum
// into the records (names, types, value sizes, counts against the bytes left). Only
// fracopt::InputError may come out.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <string>
#include <unistd.h>
#include <vector>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/state_archive.hpp"
#include "fracopt/io/checkpoint_file.hpp"

namespace {

void read_as_checkpoint(const std::string& path, const std::uint8_t* data, std::size_t size) {
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  try {
    fracopt::io::scan_checkpoint(path);
  } catch (const fracopt::InputError&) {
  }
  try {
    fracopt::io::CheckpointReader r(path);
    r.check({"fuzz", 1, "screening", 1, 1});
  } catch (const fracopt::InputError&) {
  }
  std::remove(path.c_str());
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/fracopt-fuzz-checkpoint-" + std::to_string(::getpid());
  read_as_checkpoint(path, data, size);
  constexpr std::size_t kHeader = 32, kTrailer = 8;
  if (size >= kHeader + kTrailer) {
    std::vector<std::uint8_t> fixed(data, data + size);
    const std::uint64_t length = size - kHeader - kTrailer;
    std::memcpy(fixed.data() + 24, &length, 8);
    fracopt::state::Checksum sum;
    sum.add(fixed.data() + kHeader, length);
    const std::uint64_t v = sum.value();
    std::memcpy(fixed.data() + size - kTrailer, &v, 8);
    read_as_checkpoint(path, fixed.data(), fixed.size());
  }
  return 0;
}
