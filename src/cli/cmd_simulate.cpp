#include <cstdio>
#include <iostream>
#include <optional>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/io/simulation_output.hpp"
#include "fracopt/sim/fidelity.hpp"
#include "fracopt/sim/scene.hpp"
#include "fracopt/sim/simulation.hpp"

#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "progress_line.hpp"

namespace fracopt::cli {

int cmd_simulate(int argc, char** argv) {
  cxxopts::Options opts(argv[0], "Run the coupled CFD-DEM evaluator on one design.");
  // clang-format off
  opts.add_options()
    ("design", "design file (JSON)", cxxopts::value<std::string>())
    ("fidelity", "screening | standard | reference (default: the design's)", cxxopts::value<std::string>())
    ("seed", "random seed (default: the design's)", cxxopts::value<std::uint64_t>())
    ("threads", "OpenMP threads, 0 = all cores (default: the design's)", cxxopts::value<int>())
    ("out", "results file (HDF5, with an .xmf sidecar for ParaView)", cxxopts::value<std::string>())
    ("summary", "write the summary JSON to this file as well as to stdout", cxxopts::value<std::string>())
    ("quiet", "no progress line")
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_design_command(opts, argc, argv);
  if (!parsed) return kOk;
  const auto& [args, d] = *parsed;
  auto preset = d.numerics.fidelity;
  if (args.count("fidelity")) {
    const auto name = args["fidelity"].as<std::string>();
    const auto p = design::from_string<design::FidelityPreset>(name);
    if (!p) {
      throw InputError("--fidelity: must be one of screening, standard, reference, got " + name);
    }
    preset = *p;
  }
  const std::uint64_t seed =
      args.count("seed") ? args["seed"].as<std::uint64_t>() : d.numerics.seed;
  const int threads = args.count("threads") ? args["threads"].as<int>() : 0;
  if (threads < 0) throw InputError("--threads: must be >= 0, got " + std::to_string(threads));
  std::optional<std::string> out, summary_path;
  if (args.count("out")) check_output_folder("out", *(out = args["out"].as<std::string>()));
  if (args.count("summary")) {
    check_output_folder("summary", *(summary_path = args["summary"].as<std::string>()));
  }

  const sim::Scene scene = sim::make_scene(d, sim::make_fidelity(d, preset), seed, threads);
  std::optional<io::ResultsObserver> results;
  if (out) results.emplace(*out, d);
  ProgressLine line(args.count("quiet") == 0);
  const sim::RunResult r = sim::run_simulation(scene, results ? &*results : nullptr,
                                               [&](const sim::Progress& p) { line.show(p); });
  line.clear();

  const io::Summary summary = io::make_summary(scene, r);
  if (results) results->finish(summary);
  if (summary_path) io::write_summary_file(*summary_path, summary);
  std::cout << io::to_json(summary).dump(2) << '\n';
  if (!r.ok) {
    std::cerr << "fracopt simulate: simulation failed: " << r.failure << '\n';
    return kSimulationFailed;
  }
  return kOk;
}

}  // namespace fracopt::cli
