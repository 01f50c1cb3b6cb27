#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <optional>
#include <unistd.h>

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
#include "stop_signal.hpp"

namespace fracopt::cli {

namespace {

// Refuse an output path whose folder does not exist, or refuses a new file, before any work is
// done: a file is created there and removed (access() would say yes to root on a read-only
// mount).
void check_output_path(const std::string& option, const std::string& path) {
  check_output_folder(option, path);
  const auto parent = std::filesystem::absolute(path).parent_path();
  std::string probe = (parent / ".fracopt-write-test-XXXXXX").string();
  const int fd = ::mkstemp(probe.data());
  if (fd < 0) {
    throw InputError("--" + option + " " + path + ": folder " + parent.string() +
                     " is not writable (" + std::strerror(errno) + ")");
  }
  ::close(fd);
  ::unlink(probe.c_str());
}

}  // namespace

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
    ("sleeping", "grains at rest in the bank sleep (docs/dem.md; not with --fidelity reference)")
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
  if (args.count("out")) check_output_path("out", *(out = args["out"].as<std::string>()));
  if (args.count("summary")) {
    check_output_path("summary", *(summary_path = args["summary"].as<std::string>()));
  }

  sim::Fidelity fidelity = sim::make_fidelity(d, preset);
  if (args.count("sleeping")) {
    if (preset == design::FidelityPreset::kReference)
      throw InputError("--sleeping: the reference preset never sleeps");
    fidelity.sleeping = true;
  }
  const sim::Scene scene = sim::make_scene(d, fidelity, seed, threads);
  std::optional<io::ResultsObserver> results;
  if (out) results.emplace(*out, d);
  install_stop_handler();  // the run ends at its next step; what it reached is written below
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
  if (r.interrupted) {
    std::cerr << "fracopt simulate: interrupted at t = " << r.end_time_s << " s of "
              << scene.duration_s << " s; the summary" << (out ? " and results file" : "")
              << " hold what was reached (status \"interrupted\")\n";
    return interrupted_exit_code();
  }
  return kOk;
}

}  // namespace fracopt::cli
