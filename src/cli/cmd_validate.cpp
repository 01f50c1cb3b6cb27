#include <cxxopts.hpp>

#include <iostream>

#include "fracopt/design/errors.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_validate(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Check design files; list every error with its JSON pointer.");
  // clang-format off
  opts.add_options()
    ("designs", "design files (JSON)", cxxopts::value<std::vector<std::string>>())
    ("describe", "print every design key with its default, unit and meaning")
    ("h,help", "show this help");
  // clang-format on
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  throw NotImplemented("the validate engine arrives with its issue");
}

}  // namespace fracopt::cli
