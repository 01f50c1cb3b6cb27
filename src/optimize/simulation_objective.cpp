#include "fracopt/optimize/simulation_objective.hpp"

#include <algorithm>
#include <cinttypes>
#include <cstdio>
#include <iostream>
#include <optional>
#include <sstream>
#include <system_error>

#include "fracopt/design/errors.hpp"
#include "fracopt/design/variables.hpp"
#include "fracopt/field/similarity.hpp"
#include "fracopt/io/checkpoint_file.hpp"
#include "fracopt/io/checkpoint_policy.hpp"
#include "fracopt/io/simulation_output.hpp"
#include "fracopt/io/summary.hpp"
#include "fracopt/sim/fidelity.hpp"
#include "fracopt/sim/scene.hpp"
#include "fracopt/sim/simulation.hpp"
#include "fracopt/sim/stop.hpp"

namespace fracopt::optimize {

std::vector<Variable> design_variables(const design::Design& d, std::vector<std::string>* notes) {
  if (!d.optimization) {
    throw InputError(d.source_name + ": /optimization: required to optimize, got nothing");
  }
  std::vector<Variable> vars;
  for (auto v : design::kAllVariables) {
    const auto& bounds = d.optimization->variables[v];
    if (!bounds) continue;
    Variable var{std::string(design::to_string(v)), (*bounds)[0], (*bounds)[1]};
    if (v == design::DesignVariable::kVelocity && d.stage) {
      const auto sim = field::Similarity::from_design(d);
      const double lo = sim.model_velocity_m_s(d.stage->pump_rate_limits_m3_s[0]);
      const double hi = sim.model_velocity_m_s(d.stage->pump_rate_limits_m3_s[1]);
      const double new_lo = std::max(var.lo, lo), new_hi = std::min(var.hi, hi);
      if (!(new_lo < new_hi)) {
        std::ostringstream s;
        s << d.source_name << ": /optimization/variables/velocity_m_s: must overlap the stage's"
          << " pump-rate limits mapped to " << lo << "–" << hi << " m/s, got [" << var.lo << ", "
          << var.hi << "]";
        throw InputError(s.str());
      }
      if (notes && (new_lo != var.lo || new_hi != var.hi)) {
        std::ostringstream s;
        s << "velocity bounds narrowed to [" << new_lo << ", " << new_hi
          << "] m/s by the stage's pump-rate limits";
        notes->push_back(s.str());
      }
      var.lo = new_lo;
      var.hi = new_hi;
    }
    vars.push_back(var);
  }
  return vars;
}

OptimizerOptions options_from_design(const design::Design& d) {
  OptimizerOptions o;
  const auto& opt = *d.optimization;
  const auto alg = algorithm_from_string(opt.algorithm);
  if (!alg) {
    throw InputError(d.source_name + ": /optimization/algorithm: unknown algorithm, got " +
                     opt.algorithm);
  }
  o.objective = objective_of(d);
  o.algorithm = *alg;
  o.max_evaluations = opt.max_evaluations;
  o.ladder.clear();
  for (auto p : opt.ladder) o.ladder.emplace_back(design::to_string(p));
  o.screen_replicas = 1;
  o.confirm_replicas = std::max(opt.replicas, 3);
  o.min_placed_fraction = opt.min_placed_fraction;
  if (opt.fidelity_costs) o.fidelity_costs = *opt.fidelity_costs;
  o.initial_high_points = opt.initial_high_points;
  o.stop_ei_noise = opt.stop_ei_noise;
  o.batch_size = opt.batch_size;
  o.seed = d.numerics.seed;
  return o;
}

std::filesystem::path evaluation_checkpoint_path(const std::string& journal_path,
                                                 const EvaluationRequest& request) {
  // The variables by their bits (%a is exact), then the fidelity and seed: the key is the
  // session's cache key, so two requests share a file only when they are the same evaluation.
  std::string text;
  char buf[64];
  for (double v : request.x) {
    std::snprintf(buf, sizeof buf, "%a,", v);
    text += buf;
  }
  text += "|" + request.fidelity + "|" + std::to_string(request.seed);
  std::snprintf(buf, sizeof buf, "%016" PRIx64, io::text_hash(text));
  return journal_path + ".eval-" + buf + ".checkpoint";
}

void remove_evaluation_checkpoint(const std::string& journal_path,
                                  const EvaluationRequest& request) {
  if (journal_path.empty()) return;
  std::error_code ec;
  std::filesystem::remove(evaluation_checkpoint_path(journal_path, request), ec);
}

namespace {

EvaluationResult run_one(const design::Design& design, const std::vector<std::string>& names,
                         const EvaluationRequest& req, int threads,
                         const std::filesystem::path* results_path,
                         const EvaluationCheckpoints* checkpoints = nullptr) {
  EvaluationResult out;
  design::Design d = design;
  try {
    for (std::size_t k = 0; k < names.size(); ++k) {
      design::set_design_variable(d, names[k], req.x[k]);
    }
  } catch (const InputError& e) {
    out.status = EvaluationResult::Status::kFailed;
    out.diagnostic = e.what();
    return out;
  }
  const auto preset = design::from_string<design::FidelityPreset>(req.fidelity);
  if (!preset) throw InputError("unknown fidelity preset '" + req.fidelity + "'");
  const sim::Scene scene = sim::make_scene(d, sim::make_fidelity(d, *preset), req.seed, threads);
  std::optional<io::ResultsObserver> observer;
  if (results_path) observer.emplace(*results_path, d);
  // Checkpoints (docs/robustness.md): as simulate's, one file per evaluation beside the journal;
  // its identity holds the design with this point's variables, the fidelity and the seed.
  sim::Checkpointing checkpointing;
  std::optional<io::CheckpointReader> from;
  std::filesystem::path checkpoint;
  const bool checkpointed = checkpoints && !checkpoints->journal_path.empty();
  if (checkpointed) {
    checkpoint = evaluation_checkpoint_path(checkpoints->journal_path, req);
    const io::CheckpointIdentity identity = io::run_identity(scene, d, req.fidelity, req.seed);
    checkpointing = io::checkpoint_policy(checkpoint, identity, checkpoints->every_model_s);
    std::error_code ec;
    if (std::filesystem::exists(checkpoint, ec)) {
      if (checkpoints->resume) {
        from.emplace(checkpoint);
        from->check(identity);  // another design under this journal: exit 2, the file kept
        checkpointing.resume = &from->reader();
      } else {
        std::filesystem::remove(checkpoint, ec);  // a run started afresh owes it nothing
      }
    }
  }
  const sim::RunResult r = sim::run_simulation(scene, observer ? &*observer : nullptr, {},
                                               checkpointed ? &checkpointing : nullptr);
  if (from) {
    std::cerr << "fracopt: evaluation (" << req.fidelity << ", seed " << req.seed
              << ") continued from " << checkpoint.string() << " at t = " << r.resumed_from_s
              << " s\n";
  }
  // A run a signal cut short is no evaluation of this point: the journal must not record it
  // (a resumed run continues it from its checkpoint, or evaluates the point again), and its
  // results file stays <path>.partial.
  if (r.interrupted) {
    throw StopRun("interrupted by signal " + std::to_string(sim::stop_signal().load()) +
                  " during an evaluation; that evaluation is not journalled" +
                  (r.checkpoints > 0 ? "; --resume continues it from " + checkpoint.string()
                                     : std::string()));
  }
  const io::Summary summary = io::make_summary(scene, r);
  if (observer) observer->finish(summary);
  out.status = r.ok ? EvaluationResult::Status::kOk : EvaluationResult::Status::kFailed;
  out.pore_volume_ratio = r.bank.pore_volume_ratio;
  out.placed_fraction = r.placed_fraction;
  out.pore_score = r.average.pore_score_mean;
  out.wall_time_s = r.wall_time_s;
  out.diagnostic = r.failure;
  out.summary_json = io::to_json(summary).dump();
  return out;
}

}  // namespace

Evaluator make_simulation_evaluator(const design::Design& design, std::vector<std::string> names,
                                    int threads, EvaluationCheckpoints checkpoints) {
  return [design, names = std::move(names), threads,
          checkpoints = std::move(checkpoints)](const EvaluationRequest& req) {
    return run_one(design, names, req, threads, nullptr, &checkpoints);
  };
}

EvaluationResult evaluate_with_results_file(const design::Design& design,
                                            const std::vector<std::string>& names,
                                            const EvaluationRequest& request, int threads,
                                            const std::filesystem::path& results_path) {
  return run_one(design, names, request, threads, &results_path);
}

}  // namespace fracopt::optimize
