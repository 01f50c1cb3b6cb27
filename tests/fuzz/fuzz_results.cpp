// libFuzzer target: any bytes as a results file (HDF5), written to a temporary file and read
// as `fracopt report` reads simulate and optimize/sweep results. Only fracopt::InputError may
// come out. HDF5 itself is not instrumented: coverage guides through our readers only.
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <string>
#include <unistd.h>

#include "fracopt/design/errors.hpp"
#include "fracopt/io/optimize_results_reader.hpp"
#include "fracopt/io/results_reader.hpp"

namespace {

template <class F>
void expect_input_error_only(F&& f) {
  try {
    f();
  } catch (const fracopt::InputError&) {
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "/tmp/fracopt-fuzz-results-" + std::to_string(::getpid()) + ".h5";
  std::FILE* f = std::fopen(path.c_str(), "wb");
  if (!f) __builtin_trap();
  std::fwrite(data, 1, size, f);
  std::fclose(f);
  expect_input_error_only([&] {
    const fracopt::io::ResultsReader r(path);
    expect_input_error_only([&] { (void)r.read_design_json(); });
    expect_input_error_only([&] { (void)r.read_summary(); });
    expect_input_error_only([&] { (void)r.read_series(); });
    expect_input_error_only([&] { (void)r.read_grid(); });
    expect_input_error_only([&] {
      if (r.snapshot_count() > 0) (void)r.read_snapshot(0);
    });
  });
  expect_input_error_only([&] { (void)fracopt::io::read_optimize_results(path); });
  std::remove(path.c_str());
  return 0;
}
