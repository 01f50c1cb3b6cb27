// fracopt: the command-line front end. The only place that parses argv or prints to the terminal.
#include <cstdlib>
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"

#include "commands.hpp"
#include "exit_codes.hpp"
#include "stop_signal.hpp"

namespace {

struct Subcommand {
  const char* name;
  const char* summary;
  int (*run)(int, char**);
};

constexpr Subcommand kSubcommands[] = {
    {"validate", "check design files; list every error with its JSON pointer",
     fracopt::cli::cmd_validate},
    {"simulate", "run the CFD-DEM evaluator on a design; write results and a summary",
     fracopt::cli::cmd_simulate},
    {"optimize", "search the design variables for the highest pore volume ratio",
     fracopt::cli::cmd_optimize},
    {"sweep", "run a parametric study (the design's sweep block, or --vary)",
     fracopt::cli::cmd_sweep},
    {"report", "write the stage-design report from a results file", fracopt::cli::cmd_report},
    {"bench", "benchmark an engine (dem | cfd) and print one JSON line", fracopt::cli::cmd_bench},
};

void print_usage(std::ostream& os) {
  os << "fracopt " << FRACOPT_VERSION
     << " — coated-proppant fracturing design optimization (CFD-DEM + NLopt)\n\n"
        "usage: fracopt <command> [options]    fracopt <command> --help\n\ncommands:\n";
  for (const auto& s : kSubcommands) {
    os << "  " << s.name << std::string(10 - std::strlen(s.name), ' ') << s.summary << '\n';
  }
  os << "\nexit codes: 0 success, 1 other error, 2 bad input, 3 simulation failed, 130/143 "
        "interrupted by SIGINT/SIGTERM\n";
}

}  // namespace

int main(int argc, char** argv) {
  using namespace fracopt::cli;
  if (argc < 2) {
    print_usage(std::cerr);
    return kBadInput;
  }
  const std::string first = argv[1];
  if (first == "--help" || first == "-h" || first == "help") {
    print_usage(std::cout);
    return kOk;
  }
  if (first == "--version" || first == "-V") {
    std::cout << "fracopt " << FRACOPT_VERSION << '\n';
    return kOk;
  }
  for (const auto& s : kSubcommands) {
    if (first != s.name) continue;
    std::string prog = std::string("fracopt ") + s.name;
    argv[1] = prog.data();
    try {
      return s.run(argc - 1, argv + 1);
    } catch (const fracopt::InputError& e) {
      for (const auto& m : e.messages()) std::cerr << m << '\n';
      return kBadInput;
    } catch (const cxxopts::exceptions::exception& e) {
      std::cerr << prog << ": " << e.what() << '\n';
      return kBadInput;
    } catch (const fracopt::OutputError& e) {
      std::cerr << prog << ": cannot write: " << e.what() << '\n';
      // After a failed write HDF5 keeps objects it could not close, and its exit handler
      // (H5close) crashes on them, which would turn this exit code into a SIGSEGV: leave
      // without running exit handlers. Every output of ours is closed or removed by now.
      std::cout.flush();
      std::cerr.flush();
      std::_Exit(kOutputFailed);
    } catch (const fracopt::NotImplemented& e) {
      std::cerr << prog << ": not built yet: " << e.what() << '\n';
      return kOtherError;
    } catch (const std::exception& e) {
      std::cerr << prog << ": error: " << e.what() << '\n';
      // A signal may surface as any error from a run cut short; its exit code says so.
      return stop_requested() ? interrupted_exit_code() : kOtherError;
    }
  }
  std::cerr << "fracopt: unknown command '" << first << "'\n\n";
  print_usage(std::cerr);
  return kBadInput;
}
