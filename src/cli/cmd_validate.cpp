// `fracopt validate`: check design files and list every problem. Reads only; writes nothing.
#include <iostream>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_validate(int argc, char** argv) {
  cxxopts::Options opts(argv[0],
                        "Check design files (fracopt.design/1); list every error with its JSON "
                        "pointer. Design files are plain JSON: comments are not accepted. Nothing "
                        "is written.");
  // clang-format off
  opts.add_options()
    ("designs", "design files (JSON)", cxxopts::value<std::vector<std::string>>())
    ("describe", "print every design key with its default, unit and meaning")
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_command(opts, argc, argv, "designs", "DESIGN.json [DESIGN.json ...]");
  if (!parsed) return kOk;
  const auto& args = *parsed;
  if (args.count("describe")) {
    std::cout << design::describe_keys();
    return kOk;
  }
  if (!args.count("designs")) {
    std::cerr << argv[0] << ": give one or more design files (or --describe)\n";
    return kBadInput;
  }
  int status = kOk;
  for (const auto& file : args["designs"].as<std::vector<std::string>>()) {
    try {
      design::load_design_file(file);
      std::cout << file << ": ok\n";
    } catch (const InputError& e) {
      for (const auto& m : e.messages()) std::cerr << m << '\n';
      status = kBadInput;
    }
  }
  return status;
}

}  // namespace fracopt::cli
