#pragma once
// What the subcommands do before their own work: parse argv (or print the help), load the
// design, check the paths a run writes and its journal; and how a point is named on a progress
// line. One place, so every command refuses the same input with the same words.

#include <optional>
#include <string>
#include <vector>

#include <cxxopts.hpp>

#include "fracopt/design/design.hpp"
#include "fracopt/optimize/evaluation_checkpoint.hpp"
#include "fracopt/optimize/optimizer.hpp"

namespace fracopt::cli {

/// Parses argv, `positional` naming the first bare argument; prints the help and returns nullopt
/// when it was asked for (the command then exits 0).
std::optional<cxxopts::ParseResult> parse_command(cxxopts::Options& opts, int argc, char** argv,
                                                  const std::string& positional,
                                                  const std::string& positional_help);

/// A command's arguments and the design file its "design" argument names.
struct DesignCommand {
  cxxopts::ParseResult args;
  design::Design design;
};
/// parse_command for a command run on one design (the positional argument), which it loads and
/// validates; nullopt after printing the help.
/// @throws fracopt::InputError "<command>: a design file is required" without one.
std::optional<DesignCommand> parse_design_command(cxxopts::Options& opts, int argc, char** argv);

/// Refuses an output path whose folder does not exist, before any work is done.
/// @throws fracopt::InputError naming the option, the path and the folder.
void check_output_folder(const std::string& option, const std::string& path);

/// Where an optimize or sweep run writes.
struct RunPaths {
  std::string out;         ///< the results file
  std::string report_dir;  ///< empty: no report
};
/// --out, else `in_report` inside --report, else `fallback`; the report folder is created and
/// the results file's folder checked.
RunPaths run_paths(const cxxopts::ParseResult& args, const std::string& in_report,
                   const std::string& fallback);

/// The journal beside `out`, and whether --resume re-uses it.
/// @throws fracopt::InputError for --resume without a journal.
optimize::RunFiles run_files(const cxxopts::ParseResult& args, const std::string& out);

/// Where and how often each evaluation checkpoints (beside the journal), from
/// --checkpoint-every and --resume. @throws fracopt::InputError for a negative interval.
optimize::EvaluationCheckpoints evaluation_checkpoints(const cxxopts::ParseResult& args,
                                                       const optimize::RunFiles& files);

/// --eval-timeout [s]. @throws fracopt::InputError when negative.
double eval_timeout(const cxxopts::ParseResult& args);

/// "velocity_m_s=0.27  gap_s=0.5": the variables of a point, for progress lines and plans.
std::string describe_point(const std::vector<std::string>& names, const std::vector<double>& x);

}  // namespace fracopt::cli
