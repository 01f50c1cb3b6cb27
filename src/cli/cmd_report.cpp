#include <iostream>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"

#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_report(int argc, char** argv) {
  cxxopts::Options opts(argv[0],
                        "Write the stage-design report (Markdown and HTML) from a results file.");
  // clang-format off
  opts.add_options()
    ("results", "results file (HDF5)", cxxopts::value<std::string>())
    ("out", "output folder", cxxopts::value<std::string>())
    ("h,help", "show this help");
  // clang-format on
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  throw NotImplemented("the report engine arrives with its issue");
}

}  // namespace fracopt::cli
