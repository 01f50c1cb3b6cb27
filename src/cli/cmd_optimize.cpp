#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>

#include <H5Cpp.h>
#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/io/results_extras.hpp"
#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/parallel.hpp"
#include "fracopt/optimize/simulation_objective.hpp"
#include "fracopt/report/report.hpp"

#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "rank0_pool.hpp"

namespace fracopt::cli {

int cmd_optimize(int argc, char** argv) {
  cxxopts::Options opts(argv[0],
                        "Search pump rate, viscosity, concentration and pulse gap for the highest "
                        "pore volume ratio.\nEvery evaluation is journalled to OUT.journal as it "
                        "finishes; --resume re-uses them and repeats none.");
  // clang-format off
  opts.add_options()
    ("design", "design file (JSON) with an optimization block", cxxopts::value<std::string>())
    ("out", "results file (HDF5); default DIR/optimize.h5 with --report, else NAME.opt.h5", cxxopts::value<std::string>())
    ("resume", "continue a killed run from its journal")
    ("max-evals", "screening budget (overrides the design)", cxxopts::value<int>())
    ("confirm-candidates", "distinct best points confirmed at the ladder's next level (default 3)", cxxopts::value<int>())
    ("confirm-replicas", "seeds per confirmed point (default: the design's replicas, at least 3)", cxxopts::value<int>())
    ("threads", "OpenMP threads per evaluation, 0 = all cores", cxxopts::value<int>()->default_value("0"))
    ("checkpoint-every", "each evaluation writes OUT.journal.eval-<key>.checkpoint each time model time passes a multiple of S seconds; 0: none (default: one every 10 wall minutes, and on SIGINT/SIGTERM); --resume continues it", cxxopts::value<double>(), "S")
    ("report", "write the stage-design report into this folder", cxxopts::value<std::string>())
    ("eval-timeout", "seconds after which a running evaluation is recorded as failed and not waited for (0 = none; docs/mpi.md)", cxxopts::value<double>()->default_value("0"))
    ("quiet", "no progress lines")
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_design_command(opts, argc, argv);
  if (!parsed) return kOk;
  const auto& [args, d] = *parsed;
  std::vector<std::string> notes;
  const auto vars = optimize::design_variables(d, &notes);
  auto options = optimize::options_from_design(d);
  if (args.count("max-evals")) options.max_evaluations = args["max-evals"].as<int>();
  if (args.count("confirm-candidates"))
    options.confirm_candidates = args["confirm-candidates"].as<int>();
  if (args.count("confirm-replicas")) options.confirm_replicas = args["confirm-replicas"].as<int>();
  const int threads = args["threads"].as<int>();

  const RunPaths paths = run_paths(args, "optimize.h5", d.name + ".opt.h5");
  const std::string& out = paths.out;
  const std::string& report_dir = paths.report_dir;
  const optimize::RunFiles files = run_files(args, out);

  optimize::Optimizer optimizer(vars, options);  // validates: InputError lists every problem
  const double timeout = eval_timeout(args);
  std::vector<std::string> names;
  for (const auto& v : vars) names.push_back(v.name);
  const auto simulate =
      optimize::make_simulation_evaluator(d, names, threads, evaluation_checkpoints(args, files));
  // Under mpirun every rank has checked the same input; rank 0 runs the optimizer, the others
  // evaluate what it sends them.
  optimize::parallel::World world;
  if (world.rank() != 0) {
    serve_worker(world, simulate);
    return world.finish(stop_requested() ? interrupted_exit_code() : kOk);
  }
  const auto pool = make_rank0_pool(world, simulate, timeout);
  const bool quiet = args.count("quiet") > 0;
  for (const auto& n : notes) std::cerr << "fracopt optimize: " << n << '\n';
  // The line names what is maximised: C (eq. 15) or the pore score S (docs/metrics.md).
  const char* maximised = d.optimization->objective == design::Objective::kMaxPoreScore ? "S" : "C";
  const auto summary = optimizer.run(*pool, files, [&](const optimize::Progress& p) {
    if (quiet || !p.last) return;
    std::fprintf(stderr, "[%s %3d/%d] %s  →  %s = %.4f  (%s, seed %llu, %.1f s%s)  best %.4f\n",
                 p.phase.c_str(), p.evaluations, p.budget, describe_point(names, p.last->x).c_str(),
                 maximised, p.last->objective, p.last->fidelity.c_str(),
                 static_cast<unsigned long long>(p.last->seed), p.last->wall_time_s,
                 p.last->ok ? "" : ", FAILED", p.best_value);
  });
  if (!summary.completed) {
    std::cerr << "fracopt optimize: stopped before the end (" << summary.termination
              << "); the journal " << files.journal_path
              << " keeps every finished evaluation: rerun with "
              << "--resume\n";
    return world.finish(stop_requested() ? interrupted_exit_code() : kOtherError);
  }
  // The optimum's replica again, with its series and snapshots, for the report's sandbank and
  // C(t): one more evaluation at the confirming fidelity, deterministic, so it reproduces the
  // journalled one (checked).
  const std::filesystem::path optimum_run = out + ".optimum-run.h5";
  bool have_optimum_run = false;
  const io::EvaluationRecord* rec = summary.optimum_record();
  if (rec) {
    const int rerun_threads = optimize::parallel::threads_after_pool(
        threads, world.node_size(), static_cast<int>(std::thread::hardware_concurrency()));
    if (!quiet)
      std::cerr << "fracopt optimize: re-running the optimum for its series and snapshots ("
                << (rerun_threads > 0 ? std::to_string(rerun_threads) : std::string("all"))
                << " threads)\n";
    const auto again = optimize::evaluate_with_results_file(
        d, names, {rec->x, rec->fidelity, rec->seed}, rerun_threads, optimum_run);
    have_optimum_run = std::filesystem::exists(optimum_run);
    if (again.pore_volume_ratio != rec->pore_volume_ratio) {
      std::cerr << "fracopt optimize: warning: the optimum's re-run gave C = "
                << again.pore_volume_ratio << ", the journal " << rec->pore_volume_ratio << '\n';
    }
  }
  optimize::write_results(out, summary, [&](H5::H5File& file) {
    io::write_design_echo(file, d);
    io::write_optimum_groups(file, d, summary.to_json().at("x"),
                             rec ? &rec->summary_json : nullptr);
    if (have_optimum_run) io::copy_simulation_groups(optimum_run, file);
  });
  if (have_optimum_run) {
    std::filesystem::remove(optimum_run);
    std::filesystem::remove(std::filesystem::path(optimum_run).replace_extension(".xmf"));
  }
  std::cout << summary.brief_report() << "results: " << out << '\n';
  if (!report_dir.empty()) {
    const auto written = report::write_report(out, report_dir);
    for (const auto& w : written.warnings) std::cerr << "fracopt report: " << w << '\n';
    std::cout << "report: " << written.html.string() << '\n';
  }
  return world.finish(kOk);
}

}  // namespace fracopt::cli
