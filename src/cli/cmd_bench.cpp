#include <cxxopts.hpp>

#include <iostream>

#include "fracopt/design/errors.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_bench(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Benchmark an engine and print one JSON line.");
  // clang-format off
  opts.add_options()
    ("engine", "dem | cfd", cxxopts::value<std::string>())
    ("scenario", "upper | dense", cxxopts::value<std::string>())
    ("particles", "number of particles", cxxopts::value<int>())
    ("threads", "OpenMP threads", cxxopts::value<int>())
    ("h,help", "show this help");
  // clang-format on
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  throw NotImplemented("the bench engine arrives with its issue");
}

}  // namespace fracopt::cli
