#include <cmath>
#include <cstdio>
#include <iostream>

#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/optimize/evaluation_pool.hpp"
#include "fracopt/optimize/parallel.hpp"
#include "fracopt/optimize/simulation_objective.hpp"
#include "fracopt/optimize/sweep_plan.hpp"
#include "fracopt/optimize/sweep_run.hpp"
#include "fracopt/report/sweep_report.hpp"

#include "command_args.hpp"
#include "commands.hpp"
#include "exit_codes.hpp"
#include "rank0_pool.hpp"

namespace fracopt::cli {

int cmd_sweep(int argc, char** argv) {
  cxxopts::Options opts(argv[0],
                        "Run a parametric study: every point of the design's sweep block (or of "
                        "--vary) with every seed.\nEach evaluation is journalled to OUT.journal as "
                        "it finishes; --resume re-uses them and repeats none.");
  // clang-format off
  opts.add_options()
    ("design", "design file (JSON)", cxxopts::value<std::string>())
    ("vary", "NAME=LO:HI:N, N values from LO to HI; repeatable (full factorial); replaces the "
             "design's sweep/vary", cxxopts::value<std::vector<std::string>>())
    ("out", "results file (HDF5); default DIR/sweep.h5 with --report, else NAME.sweep.h5", cxxopts::value<std::string>())
    ("fidelity", "screening | standard | reference (default: the design's numerics.fidelity)", cxxopts::value<std::string>())
    ("seeds", "replica seeds, e.g. 1,2 (default: the design's sweep/seeds, else 1,2)", cxxopts::value<std::string>())
    ("threads", "OpenMP threads per evaluation, 0 = all cores", cxxopts::value<int>()->default_value("0"))
    ("resume", "continue a killed sweep from its journal")
    ("checkpoint-every", "each evaluation writes OUT.journal.eval-<key>.checkpoint each time model time passes a multiple of S seconds; 0: none (default: one every 10 wall minutes, and on SIGINT/SIGTERM); --resume continues it", cxxopts::value<double>(), "S")
    ("eval-timeout", "seconds after which a running evaluation is recorded as failed and not waited for (0 = none; docs/mpi.md)", cxxopts::value<double>()->default_value("0"))
    ("report", "write sweep.csv, points.csv and charts into this folder", cxxopts::value<std::string>())
    ("plan", "print the points and seeds the sweep would run, and exit (nothing is run or written)")
    ("quiet", "no progress lines")
    ("h,help", "show this help");
  // clang-format on
  const auto parsed = parse_design_command(opts, argc, argv);
  if (!parsed) return kOk;
  const auto& [args, d] = *parsed;

  optimize::SweepOverrides over;
  if (args.count("vary")) {
    std::vector<std::string> problems;
    for (const auto& v : args["vary"].as<std::vector<std::string>>()) {
      try {
        over.vary.push_back(optimize::parse_vary(v));
      } catch (const InputError& e) {
        problems.insert(problems.end(), e.messages().begin(), e.messages().end());
      }
    }
    if (!problems.empty()) throw InputError(problems);
  }
  if (args.count("seeds")) over.seeds = optimize::parse_seeds(args["seeds"].as<std::string>());
  if (args.count("fidelity")) over.fidelity = args["fidelity"].as<std::string>();
  const optimize::SweepPlan plan = optimize::make_sweep_plan(d, over);
  if (args.count("plan")) {
    const auto points = plan.points();
    std::cout << "sweep plan: " << points.size() << " points x " << plan.seeds.size()
              << " seeds = " << points.size() * plan.seeds.size() << " evaluations at "
              << plan.fidelity << "\n";
    for (const auto& x : points)
      std::cout << "  " << describe_point(plan.variable_names(), x) << '\n';
    return kOk;
  }
  const int threads = args["threads"].as<int>();
  if (threads < 0) throw InputError("--threads: must be >= 0, got " + std::to_string(threads));

  const RunPaths paths = run_paths(args, "sweep.h5", d.name + ".sweep.h5");
  const std::string& out = paths.out;
  const std::string& report_dir = paths.report_dir;
  const optimize::RunFiles files = run_files(args, out);
  const double timeout = eval_timeout(args);

  // Under mpirun every rank has parsed and checked the same input; from here rank 0 runs the
  // sweep and the others evaluate what it sends them.
  optimize::parallel::World world;
  const auto names = plan.variable_names();
  const auto simulate =
      optimize::make_simulation_evaluator(d, names, threads, evaluation_checkpoints(args, files));
  if (world.rank() != 0) {
    serve_worker(world, simulate);
    return world.finish(stop_requested() ? interrupted_exit_code() : kOk);
  }
  const auto pool = make_rank0_pool(world, simulate, timeout);
  const bool quiet = args.count("quiet") > 0;
  if (!quiet) {
    std::fprintf(stderr, "fracopt sweep: %zu points x %zu seeds at %s, %d at a time\n",
                 plan.points().size(), plan.seeds.size(), plan.fidelity.c_str(), pool->slots());
  }
  const auto outcome =
      optimize::run_sweep(plan, *pool, files, [&](const optimize::SweepProgress& p) {
        if (quiet || !p.last) return;
        const auto& r = *p.last;
        std::fprintf(stderr, "[sweep %3d/%d] %s  seed %llu  →  C = %.4f  (%.1f s%s)\n", p.done,
                     p.total, describe_point(names, r.x).c_str(),
                     static_cast<unsigned long long>(r.seed), r.pore_volume_ratio, r.wall_time_s,
                     p.from_journal ? ", from the journal"
                     : r.ok         ? ""
                                    : ", FAILED");
      });
  if (!outcome.completed) {
    std::cerr << "fracopt sweep: " << outcome.termination << "; the journal " << files.journal_path
              << " keeps every finished evaluation: rerun with --resume\n";
    return world.finish(stop_requested() ? interrupted_exit_code() : kOtherError);
  }
  optimize::write_sweep_results(out, d, plan, outcome);
  std::cout << "sweep: " << outcome.points.size()
            << " points, evaluations: " << outcome.evaluations_new << " new, "
            << outcome.evaluations_from_journal << " from the journal, "
            << outcome.evaluations_failed << " failed\n";
  for (const auto& p : outcome.points) {
    std::printf("  %s  C = %.4f ± %.4f  (n = %d/%d)\n", describe_point(names, p.x).c_str(), p.mean,
                std::isfinite(p.std_dev) ? p.std_dev : 0.0, p.n_ok, p.n);
  }
  for (const auto& t : optimize::trend_shapes(plan, outcome.points))
    std::cout << "  shape: " << t.describe() << '\n';
  std::cout << "results: " << out << '\n';
  if (!report_dir.empty()) {
    const auto rep = report::write_sweep_report(out, report_dir);
    for (const auto& w : rep.warnings) std::cerr << "fracopt sweep: report: " << w << '\n';
    std::cout << "report: " << report_dir << " (" << rep.written.size() << " files)\n";
  }
  return world.finish(kOk);
}

}  // namespace fracopt::cli
