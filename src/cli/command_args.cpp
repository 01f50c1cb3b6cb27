#include "command_args.hpp"

#include <cmath>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <utility>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"

namespace fracopt::cli {

std::optional<cxxopts::ParseResult> parse_command(cxxopts::Options& opts, int argc, char** argv,
                                                  const std::string& positional,
                                                  const std::string& positional_help) {
  opts.parse_positional({positional});
  opts.positional_help(positional_help);
  auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return std::nullopt;
  }
  return args;
}

std::optional<DesignCommand> parse_design_command(cxxopts::Options& opts, int argc, char** argv) {
  auto args = parse_command(opts, argc, argv, "design", "DESIGN.json");
  if (!args) return std::nullopt;
  if (!args->count("design"))
    throw InputError(std::string(argv[0]) + ": a design file is required");
  design::Design d = design::load_design_file((*args)["design"].as<std::string>());
  return DesignCommand{std::move(*args), std::move(d)};
}

void check_output_folder(const std::string& option, const std::string& path) {
  const auto parent = std::filesystem::absolute(path).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw InputError("--" + option + " " + path + ": folder " + parent.string() +
                     " does not exist");
  }
}

RunPaths run_paths(const cxxopts::ParseResult& args, const std::string& in_report,
                   const std::string& fallback) {
  RunPaths p;
  p.report_dir = args.count("report") ? args["report"].as<std::string>() : "";
  p.out = args.count("out")       ? args["out"].as<std::string>()
          : !p.report_dir.empty() ? p.report_dir + "/" + in_report
                                  : fallback;
  if (!p.report_dir.empty()) std::filesystem::create_directories(p.report_dir);
  check_output_folder("out", p.out);
  return p;
}

optimize::RunFiles run_files(const cxxopts::ParseResult& args, const std::string& out) {
  optimize::RunFiles files{optimize::journal_path_for(out), args.count("resume") > 0};
  if (files.resume && !std::filesystem::exists(files.journal_path)) {
    throw InputError("--resume: no journal " + files.journal_path + " to resume from");
  }
  return files;
}

optimize::EvaluationCheckpoints evaluation_checkpoints(const cxxopts::ParseResult& args,
                                                       const optimize::RunFiles& files) {
  optimize::EvaluationCheckpoints c{files.journal_path, files.resume, std::nullopt};
  if (args.count("checkpoint-every")) {
    const double every = args["checkpoint-every"].as<double>();
    if (!(every >= 0) || !std::isfinite(every))
      throw InputError("--checkpoint-every: must be a number of model seconds >= 0, got " +
                       std::to_string(every));
    c.every_model_s = every;
  }
  return c;
}

double eval_timeout(const cxxopts::ParseResult& args) {
  const double timeout = args["eval-timeout"].as<double>();
  if (!(timeout >= 0)) {
    throw InputError("--eval-timeout: must be >= 0 s, got " + std::to_string(timeout));
  }
  return timeout;
}

std::string describe_point(const std::vector<std::string>& names, const std::vector<double>& x) {
  std::ostringstream s;
  s.precision(4);
  for (std::size_t k = 0; k < names.size() && k < x.size(); ++k) {
    s << (k ? "  " : "") << names[k] << "=" << x[k];
  }
  return s.str();
}

}  // namespace fracopt::cli
