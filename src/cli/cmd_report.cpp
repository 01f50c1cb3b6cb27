#include <iostream>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/report/report.hpp"
#include "fracopt/report/sweep_report.hpp"

#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"

namespace fracopt::cli {

int cmd_report(int argc, char** argv) {
  cxxopts::Options opts(
      argv[0],
      "Write the stage-design report (Markdown and HTML) from a results file, or a "
      "sweep's report (CSVs, shape tests, charts) from a sweep results file.");
  // clang-format off
  opts.add_options()
    ("results", "results file (HDF5) of fracopt simulate, optimize or sweep", cxxopts::value<std::string>())
    ("out", "output folder (created; report.md, report.html, charts/; for a sweep: sweep.csv, points.csv, shape.csv, charts)", cxxopts::value<std::string>())
    ("gnuplot", "gnuplot executable", cxxopts::value<std::string>()->default_value("gnuplot"))
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_command(opts, argc, argv, "results", "RESULTS.h5 --out DIR");
  if (!parsed) return kOk;
  const auto& args = *parsed;
  if (!args.count("results")) throw InputError(std::string(argv[0]) + ": missing RESULTS.h5");
  if (!args.count("out")) throw InputError(std::string(argv[0]) + ": missing --out DIR");
  const std::string results = args["results"].as<std::string>();
  if (report::is_sweep_results(results)) {
    // The same report `fracopt sweep --report` writes, rebuilt from the file alone.
    const auto rep = report::write_sweep_report(results, args["out"].as<std::string>());
    for (const auto& w : rep.warnings) std::cerr << "fracopt report: warning: " << w << '\n';
    for (const auto& f : rep.written) std::cout << f.string() << '\n';
    return kOk;
  }
  report::ReportOptions options;
  options.gnuplot = args["gnuplot"].as<std::string>();
  const auto out = report::write_report(results, args["out"].as<std::string>(), options);
  for (const auto& w : out.warnings) std::cerr << "fracopt report: warning: " << w << '\n';
  std::cout << out.html.string() << '\n' << out.markdown.string() << '\n';
  return kOk;
}

}  // namespace fracopt::cli
