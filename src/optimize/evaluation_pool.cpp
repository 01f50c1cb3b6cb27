#include "fracopt/optimize/evaluation_pool.hpp"

#include <chrono>
#include <cmath>
#include <exception>
#include <string>

#include <nlopt.hpp>

#include "fracopt/design/errors.hpp"

namespace fracopt::optimize {

EvaluationResult evaluate_guarded(const Evaluator& evaluate, const EvaluationRequest& request) {
  EvaluationResult res;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    res = evaluate(request);
  } catch (const StopRun&) {
    throw;
  } catch (const nlopt::forced_stop&) {
    throw StopRun("the evaluator forced a stop");
  } catch (const InputError&) {
    throw;
  } catch (const std::exception& e) {
    res.status = EvaluationResult::Status::kFailed;
    res.diagnostic = std::string("evaluator threw: ") + e.what();
  } catch (...) {
    res.status = EvaluationResult::Status::kFailed;
    res.diagnostic = "evaluator threw a non-standard exception";
  }
  const double elapsed =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (!(res.wall_time_s > 0)) res.wall_time_s = elapsed;
  if (res.status == EvaluationResult::Status::kOk &&
      (!std::isfinite(res.pore_volume_ratio) || !std::isfinite(res.placed_fraction))) {
    res.status = EvaluationResult::Status::kFailed;
    res.diagnostic = "non-finite result: pore_volume_ratio " +
                     std::to_string(res.pore_volume_ratio) + ", placed_fraction " +
                     std::to_string(res.placed_fraction) +
                     (res.diagnostic.empty() ? "" : "; " + res.diagnostic);
  }
  return res;
}

std::vector<EvaluationResult> SerialPool::evaluate(const std::vector<EvaluationRequest>& requests,
                                                   const OnDone& on_done) {
  std::vector<EvaluationResult> out;
  out.reserve(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    out.push_back(evaluate_guarded(evaluate_, requests[i]));
    if (on_done) on_done(i, out.back());
  }
  return out;
}

}  // namespace fracopt::optimize
