#include <cstdio>
#include <filesystem>
#include <iostream>
#include <sstream>

#include <H5Cpp.h>
#include <cxxopts.hpp>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/load.hpp"
#include "fracopt/io/hdf5_util.hpp"
#include "fracopt/optimize/evaluation.hpp"
#include "fracopt/optimize/optimizer.hpp"
#include "fracopt/optimize/parallel.hpp"
#include "fracopt/optimize/simulation_objective.hpp"

#include "commands.hpp"
#include "exit_codes.hpp"
#include "rank0_pool.hpp"
#include "results_extras.hpp"

namespace fracopt::cli {

namespace {

std::string describe_point(const std::vector<optimize::Variable>& vars,
                           const std::vector<double>& x) {
  std::ostringstream s;
  s.precision(4);
  for (std::size_t k = 0; k < vars.size() && k < x.size(); ++k) {
    s << (k ? "  " : "") << vars[k].name << "=" << x[k];
  }
  return s.str();
}

}  // namespace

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
    ("report", "write the stage-design report into this folder", cxxopts::value<std::string>())
    ("eval-timeout", "seconds after which a running evaluation is recorded as failed and not waited for (0 = none; docs/mpi.md)", cxxopts::value<double>()->default_value("0"))
    ("quiet", "no progress lines")
    ("h,help", "show this help");
  // clang-format on
  opts.parse_positional({"design"});
  opts.positional_help("DESIGN.json");
  const auto args = opts.parse(argc, argv);
  if (args.count("help")) {
    std::cout << opts.help() << '\n';
    return kOk;
  }
  if (!args.count("design")) throw InputError("fracopt optimize: a design file is required");
  const design::Design d = design::load_design_file(args["design"].as<std::string>());
  std::vector<std::string> notes;
  const auto vars = optimize::design_variables(d, &notes);
  auto options = optimize::options_from_design(d);
  if (args.count("max-evals")) options.max_evaluations = args["max-evals"].as<int>();
  if (args.count("confirm-candidates"))
    options.confirm_candidates = args["confirm-candidates"].as<int>();
  if (args.count("confirm-replicas")) options.confirm_replicas = args["confirm-replicas"].as<int>();
  const int threads = args["threads"].as<int>();

  std::string report_dir = args.count("report") ? args["report"].as<std::string>() : "";
  std::string out = args.count("out")     ? args["out"].as<std::string>()
                    : !report_dir.empty() ? report_dir + "/optimize.h5"
                                          : d.name + ".opt.h5";
  if (!report_dir.empty()) std::filesystem::create_directories(report_dir);
  const auto parent = std::filesystem::absolute(out).parent_path();
  if (!std::filesystem::is_directory(parent)) {
    throw InputError("--out " + out + ": folder " + parent.string() + " does not exist");
  }
  const bool resume = args.count("resume") > 0;
  const std::string journal = optimize::journal_path_for(out);
  if (resume && !std::filesystem::exists(journal)) {
    throw InputError("--resume: no journal " + journal + " to resume from");
  }

  optimize::Optimizer optimizer(vars, options);  // validates: InputError lists every problem
  const double timeout = args["eval-timeout"].as<double>();
  if (!(timeout >= 0))
    throw InputError("--eval-timeout: must be >= 0 s, got " + std::to_string(timeout));
  std::vector<std::string> names;
  for (const auto& v : vars) names.push_back(v.name);
  const auto simulate = optimize::make_simulation_evaluator(d, names, threads);
  // Under mpirun every rank has checked the same input; rank 0 runs the optimizer, the others
  // evaluate what it sends them.
  optimize::parallel::World world;
  if (world.rank() != 0) {
    optimize::parallel::serve(world, simulate);
    return world.finish(kOk);
  }
  const auto pool = make_rank0_pool(world, simulate, timeout);
  const bool quiet = args.count("quiet") > 0;
  for (const auto& n : notes) std::cerr << "fracopt optimize: " << n << '\n';
  const auto summary = optimizer.run(*pool, {journal, resume}, [&](const optimize::Progress& p) {
    if (quiet || !p.last) return;
    std::fprintf(stderr, "[%s %3d/%d] %s  →  C = %.4f  (%s, seed %llu, %.1f s%s)  best %.4f\n",
                 p.phase.c_str(), p.evaluations, p.budget, describe_point(vars, p.last->x).c_str(),
                 p.last->objective, p.last->fidelity.c_str(),
                 static_cast<unsigned long long>(p.last->seed), p.last->wall_time_s,
                 p.last->ok ? "" : ", FAILED", p.best_value);
  });
  if (!summary.completed) {
    std::cerr << "fracopt optimize: stopped before the end (" << summary.termination
              << "); the journal " << journal << " keeps every finished evaluation: rerun with "
              << "--resume\n";
    return world.finish(stop_requested() ? interrupted_exit_code() : kOtherError);
  }
  // The optimum's replica again, with its series and snapshots, for the report's sandbank and
  // C(t): one more evaluation at the confirming fidelity, deterministic, so it reproduces the
  // journalled one (checked).
  const std::filesystem::path optimum_run = out + ".optimum-run.h5";
  bool have_optimum_run = false;
  if (const auto* rec = optimum_record(summary)) {
    if (!quiet)
      std::cerr << "fracopt optimize: re-running the optimum for its series and snapshots\n";
    const auto again = optimize::evaluate_with_results_file(
        d, names, {rec->x, rec->fidelity, rec->seed}, threads, optimum_run);
    have_optimum_run = std::filesystem::exists(optimum_run);
    if (again.pore_volume_ratio != rec->pore_volume_ratio) {
      std::cerr << "fracopt optimize: warning: the optimum's re-run gave C = "
                << again.pore_volume_ratio << ", the journal " << rec->pore_volume_ratio << '\n';
    }
  }
  optimize::write_results(out, summary, [&](H5::H5File& file) {
    write_design_and_stage(file, d, summary);
    if (have_optimum_run) copy_simulation_groups(optimum_run, file);
  });
  if (have_optimum_run) {
    std::filesystem::remove(optimum_run);
    std::filesystem::remove(std::filesystem::path(optimum_run).replace_extension(".xmf"));
  }
  std::cout << summary.brief_report() << "results: " << out << '\n';
  if (!report_dir.empty()) {
    write_report_if_available(out, report_dir);
  }
  return world.finish(kOk);
}

}  // namespace fracopt::cli
