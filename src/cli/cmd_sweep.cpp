#include <iostream>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"

#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_sweep(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Run a parametric study.");
  // clang-format off
  opts.add_options()
    ("design", "design file (JSON)", cxxopts::value<std::string>())
    ("vary", "NAME=LO:HI:N, repeatable", cxxopts::value<std::vector<std::string>>())
    ("out", "results file (HDF5)", cxxopts::value<std::string>())
    ("quiet", "no progress line")
    ("h,help", "show this help");
  // clang-format on
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  throw NotImplemented("the sweep engine arrives with its issue");
}

}  // namespace fracopt::cli
