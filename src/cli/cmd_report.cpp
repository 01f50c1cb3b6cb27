#include <iostream>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/report/report.hpp"

#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_report(int argc, char** argv) {
  cxxopts::Options opts(argv[0],
                        "Write the stage-design report (Markdown and HTML) from a results file.");
  // clang-format off
  opts.add_options()
    ("results", "results file (HDF5) of fracopt simulate or optimize", cxxopts::value<std::string>())
    ("out", "output folder (created; report.md, report.html, charts/)", cxxopts::value<std::string>())
    ("gnuplot", "gnuplot executable", cxxopts::value<std::string>()->default_value("gnuplot"))
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_command(opts, argc, argv, "results", "RESULTS.h5 --out DIR");
  if (!parsed) return kOk;
  const auto& args = *parsed;
  if (!args.count("results")) throw InputError(std::string(argv[0]) + ": missing RESULTS.h5");
  if (!args.count("out")) throw InputError(std::string(argv[0]) + ": missing --out DIR");
  report::ReportOptions options;
  options.gnuplot = args["gnuplot"].as<std::string>();
  const auto out = report::write_report(args["results"].as<std::string>(),
                                        args["out"].as<std::string>(), options);
  for (const auto& w : out.warnings) std::cerr << "fracopt report: warning: " << w << '\n';
  std::cout << out.html.string() << '\n' << out.markdown.string() << '\n';
  return kOk;
}

}  // namespace fracopt::cli
