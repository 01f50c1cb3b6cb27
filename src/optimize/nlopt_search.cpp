#include <algorithm>
#include <exception>
#include <memory>

#include <nlopt.hpp>

#include "searches.hpp"

namespace fracopt::optimize::detail {
namespace {

nlopt::algorithm nlopt_algorithm(Algorithm a) {
  switch (a) {
    case Algorithm::kGnDirectL:
      return nlopt::GN_DIRECT_L;
    case Algorithm::kGnCrs2Lm:
      return nlopt::GN_CRS2_LM;
    case Algorithm::kGnIsres:
      return nlopt::GN_ISRES;
    case Algorithm::kGMlslLds:
      return nlopt::G_MLSL_LDS;
    case Algorithm::kLnBobyqa:
      return nlopt::LN_BOBYQA;
    case Algorithm::kLnCobyla:
      return nlopt::LN_COBYLA;
    case Algorithm::kLnSbplx:
      return nlopt::LN_SBPLX;
    default:
      break;
  }
  throw std::logic_error("not an NLopt algorithm: " + to_string(a));
}

// Everything the NLopt callbacks need. NLopt asks the objective and then the constraint at the
// same point: the last point is memoised so the second ask is not counted as a cache hit.
struct Context {
  EvaluationSession* session = nullptr;
  double min_placed = 0.0;
  std::vector<double> last_u;
  PointValue last;
  bool budget_reached = false;

  const PointValue& value(const std::vector<double>& u) {
    if (u != last_u || last.replicas.empty()) {
      const int before = session->screen_evaluations();
      last = session->screen(u);
      last_u = u;
      if (session->screen_evaluations() > before && session->has_best())
        session->push_trace(session->best_screen_x());
    }
    return last;
  }
};

// Exceptions cannot cross NLopt's C core: the budget and every fatal error become a forced
// stop, and the cause is kept to be acted on once optimize() has returned.
template <typename F>
double guarded(Context* c, F&& f) {
  try {
    return f();
  } catch (const BudgetReached&) {
    c->budget_reached = true;
  } catch (...) {
    if (!c->session->fatal) c->session->fatal = std::current_exception();
  }
  throw nlopt::forced_stop();
}

double objective(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* c = static_cast<Context*>(data);
  return guarded(c, [&] { return c->value(u).objective; });
}

double placed_constraint(const std::vector<double>& u, std::vector<double>&, void* data) {
  auto* c = static_cast<Context*>(data);
  return guarded(c, [&] { return c->min_placed - c->value(u).placed_fraction; });
}

nlopt::opt make_opt(Algorithm a, int d, const OptimizerOptions& o) {
  nlopt::opt opt(nlopt_algorithm(a), d);
  opt.set_lower_bounds(std::vector<double>(d, 0.0));
  opt.set_upper_bounds(std::vector<double>(d, 1.0));
  if (o.xtol_rel > 0) opt.set_xtol_rel(o.xtol_rel);
  if (o.ftol_abs > 0) opt.set_ftol_abs(o.ftol_abs);
  opt.set_maxeval(o.max_evaluations);
  if (is_local(a)) opt.set_initial_step(o.initial_step);
  if (a == Algorithm::kGMlslLds) {
    // The local searches stop on their own tolerance; the driver's budget caps the total.
    nlopt::opt local(nlopt_algorithm(o.mlsl_local_algorithm), d);
    local.set_xtol_rel(std::max(o.xtol_rel, 1e-4));
    local.set_ftol_rel(1e-8);
    local.set_initial_step(0.1);
    opt.set_local_optimizer(local);
  }
  return opt;
}

std::string describe(nlopt::result r) {
  switch (r) {
    case nlopt::SUCCESS:
      return "converged";
    case nlopt::STOPVAL_REACHED:
      return "stop value reached";
    case nlopt::FTOL_REACHED:
      return "objective tolerance reached (ftol)";
    case nlopt::XTOL_REACHED:
      return "step tolerance reached (xtol_rel)";
    case nlopt::MAXEVAL_REACHED:
      return "NLopt maxeval reached";
    case nlopt::MAXTIME_REACHED:
      return "NLopt maxtime reached";
    case nlopt::ROUNDOFF_LIMITED:
      return "round-off limited";
    case nlopt::FORCED_STOP:
      return "forced stop";
    default:
      return "NLopt failure";
  }
}

}  // namespace

std::vector<Candidate> observed_ranking(const EvaluationSession& session) {
  std::vector<Candidate> out;
  for (const auto& s : session.screened())
    out.push_back({s.u, s.value.objective, s.value.feasible});
  std::stable_sort(out.begin(), out.end(), [](const Candidate& a, const Candidate& b) {
    if (a.feasible != b.feasible) return a.feasible;
    return a.value > b.value;
  });
  return out;
}

SearchOutcome run_nlopt_search(EvaluationSession& session, Algorithm a, const OptimizerOptions& o) {
  const int d = session.dimension();
  Context ctx;
  ctx.session = &session;
  ctx.min_placed = o.min_placed_fraction;

  nlopt::opt inner = make_opt(a, d, o);
  const bool constrained = session.constrained();
  const bool wrap = constrained && !supports_constraints(a);
  nlopt::opt outer = wrap ? nlopt::opt(nlopt::AUGLAG, d) : inner;
  if (wrap) {
    outer.set_lower_bounds(std::vector<double>(d, 0.0));
    outer.set_upper_bounds(std::vector<double>(d, 1.0));
    if (o.xtol_rel > 0) outer.set_xtol_rel(o.xtol_rel);
    outer.set_maxeval(o.max_evaluations);
    outer.set_local_optimizer(inner);
  }
  outer.set_max_objective(objective, &ctx);
  if (constrained) outer.add_inequality_constraint(placed_constraint, &ctx, o.constraint_tol);

  std::vector<double> u0(d, 0.5);
  if (!o.initial_point.empty()) u0 = session.to_unit(o.initial_point);
  double f = 0.0;
  nlopt::result r = nlopt::FAILURE;
  std::string failure;
  // Seeded per run: CRS2, ISRES and MLSL then ask the same points again on --resume.
  nlopt::srand(static_cast<unsigned long>(o.seed));
  try {
    r = outer.optimize(u0, f);
  } catch (const nlopt::forced_stop&) {
    r = nlopt::FORCED_STOP;
  } catch (const nlopt::roundoff_limited&) {
    r = nlopt::ROUNDOFF_LIMITED;
  } catch (const std::exception& e) {
    r = nlopt::FAILURE;
    failure = e.what();
  }
  if (session.fatal) std::rethrow_exception(session.fatal);

  SearchOutcome out;
  out.nlopt_result = nlopt_result_to_string(static_cast<nlopt_result>(r));
  if (wrap) out.nlopt_result = "AUGLAG(" + to_string(a) + "): " + out.nlopt_result;
  if (ctx.budget_reached || r == nlopt::MAXEVAL_REACHED)
    out.termination = "evaluation budget reached (" + std::to_string(o.max_evaluations) + ")";
  else
    out.termination = describe(r) + (failure.empty() ? "" : ": " + failure);
  out.ranking = observed_ranking(session);
  return out;
}

}  // namespace fracopt::optimize::detail
