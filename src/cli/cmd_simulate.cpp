#include <cerrno>
#include <cmath>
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
#include "fracopt/design/variables.hpp"
#include "fracopt/io/checkpoint_file.hpp"
#include "fracopt/io/checkpoint_policy.hpp"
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
    ("checkpoint-every", "write <out>.checkpoint each time model time passes a multiple of S seconds; 0: no checkpoints (default: one every 10 wall minutes, and on SIGINT/SIGTERM)", cxxopts::value<double>(), "S")
    ("resume", "continue from <out>.checkpoint (from t = 0 if there is none)")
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

  const bool resume = args.count("resume") > 0;
  std::optional<double> every;
  if (args.count("checkpoint-every")) {
    every = args["checkpoint-every"].as<double>();
    if (!(*every >= 0) || !std::isfinite(*every))
      throw InputError("--checkpoint-every: must be a number of model seconds >= 0, got " +
                       std::to_string(*every));
    if (!out)
      throw InputError("--checkpoint-every: needs --out (the checkpoint is <out>.checkpoint)");
  }
  if (resume && !out) throw InputError("--resume: needs --out (it continues <out>.checkpoint)");

  sim::Fidelity fidelity = sim::make_fidelity(d, preset);
  if (args.count("sleeping")) {
    if (preset == design::FidelityPreset::kReference)
      throw InputError("--sleeping: the reference preset never sleeps");
    fidelity.sleeping = true;
  }
  const sim::Scene scene = sim::make_scene(d, fidelity, seed, threads);
  std::optional<io::ResultsObserver> results;
  if (out) results.emplace(*out, d);

  // Checkpoints (docs/robustness.md): by default one every 10 wall minutes and one when a
  // signal ends the run; --checkpoint-every S by model time instead; 0 none at all.
  sim::Checkpointing checkpointing;
  std::optional<io::CheckpointReader> from;
  std::filesystem::path checkpoint;
  if (out) {
    checkpoint = io::checkpoint_path(*out);
    const io::CheckpointIdentity identity =
        io::run_identity(scene, d, std::string(design::to_string(preset)), seed);
    checkpointing = io::checkpoint_policy(checkpoint, identity, every);
    std::error_code ec;
    if (resume && std::filesystem::exists(checkpoint, ec)) {
      from.emplace(checkpoint);
      from->check(identity);
      checkpointing.resume = &from->reader();
    } else if (resume) {
      std::cerr << "fracopt simulate: no checkpoint " << checkpoint.string()
                << "; starting from t = 0\n";
    }
  }
  install_stop_handler();  // the run ends at its next step; what it reached is written below
  ProgressLine line(args.count("quiet") == 0);
  const sim::RunResult r = sim::run_simulation(
      scene, results ? &*results : nullptr, [&](const sim::Progress& p) { line.show(p); },
      &checkpointing);
  line.clear();
  if (from) {
    std::cerr << "fracopt simulate: continued from " << checkpoint.string()
              << " at t = " << r.resumed_from_s << " s\n";
  }

  const io::Summary summary = io::make_summary(scene, r);
  if (results) results->finish(summary);
  if (summary_path) io::write_summary_file(*summary_path, summary);
  std::cout << io::to_json(summary).dump(2) << '\n';
  // A run that reached its end (or failed) needs its checkpoint no more; an interrupted one
  // keeps it for --resume.
  if (out && !r.interrupted) {
    std::error_code ec;
    std::filesystem::remove(checkpoint, ec);
  }
  if (!r.ok) {
    std::cerr << "fracopt simulate: simulation failed: " << r.failure << '\n';
    return kSimulationFailed;
  }
  if (r.interrupted) {
    std::cerr << "fracopt simulate: interrupted at t = " << r.end_time_s << " s of "
              << scene.duration_s << " s; the summary" << (out ? " and results file" : "")
              << " hold what was reached (status \"interrupted\")"
              << (r.checkpoints > 0 && out ? "; --resume continues it from " + checkpoint.string()
                                           : std::string())
              << "\n";
    return interrupted_exit_code();
  }
  return kOk;
}

}  // namespace fracopt::cli
