#include <cxxopts.hpp>

#include <iostream>

#include "fracopt/design/errors.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_optimize(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Search pump rate, viscosity, concentration and pulse gap for the highest pore volume ratio.");
  // clang-format off
  opts.add_options()
    ("design", "design file (JSON)", cxxopts::value<std::string>())
    ("out", "results file (HDF5)", cxxopts::value<std::string>())
    ("resume", "continue a killed run from its results file")
    ("max-evals", "evaluation budget (overrides the design)", cxxopts::value<int>())
    ("report", "write the stage-design report into this folder", cxxopts::value<std::string>())
    ("quiet", "no progress line")
    ("h,help", "show this help");
  // clang-format on
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  throw NotImplemented("the optimize engine arrives with its issue");
}

}  // namespace fracopt::cli
