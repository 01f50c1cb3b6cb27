#include <cxxopts.hpp>

#include <iostream>

#include "fracopt/design/errors.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_simulate(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Run the coupled CFD-DEM evaluator on one design.");
  // clang-format off
  opts.add_options()
    ("design", "design file (JSON)", cxxopts::value<std::string>())
    ("fidelity", "screening | standard | reference", cxxopts::value<std::string>())
    ("seed", "random seed (overrides the design)", cxxopts::value<unsigned>())
    ("threads", "OpenMP threads, 0 = all cores", cxxopts::value<int>())
    ("out", "results file (HDF5)", cxxopts::value<std::string>())
    ("summary", "summary JSON file", cxxopts::value<std::string>())
    ("quiet", "no progress line")
    ("h,help", "show this help");
  // clang-format on
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  throw NotImplemented("the simulate engine arrives with its issue");
}

}  // namespace fracopt::cli
