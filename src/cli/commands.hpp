#pragma once
/// @file
/// @brief One function per subcommand. Each receives its own argv (argv[0] is "fracopt <name>"),
/// parses it with cxxopts, and returns an exit code; errors may propagate as typed exceptions and
/// are mapped to exit codes in main.cpp.

namespace fracopt::cli {

int cmd_validate(int argc, char** argv);
int cmd_simulate(int argc, char** argv);
int cmd_optimize(int argc, char** argv);
int cmd_sweep(int argc, char** argv);
int cmd_report(int argc, char** argv);
int cmd_bench(int argc, char** argv);

}  // namespace fracopt::cli
