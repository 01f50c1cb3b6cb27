#include "acquisition_peak.hpp"

#include <algorithm>
#include <exception>

#include <nlopt.hpp>

#include "fracopt/optimize/latin_hypercube.hpp"

namespace fracopt::optimize::detail {
namespace {

using Acquisition = std::function<double(const std::vector<double>&)>;

double call(const std::vector<double>& u, std::vector<double>&, void* data) {
  return (*static_cast<const Acquisition*>(data))(u);
}

}  // namespace

AcquisitionPeak maximise_acquisition(int d, const Acquisition& acquisition,
                                     const Acquisition& distance_to_evaluated,
                                     const OptimizerOptions& o, int iteration) {
  auto* data = const_cast<Acquisition*>(&acquisition);
  std::vector<double> u(d, 0.5);
  double f = 0;
  {
    nlopt::opt global(nlopt::GN_DIRECT_L, d);
    global.set_lower_bounds(std::vector<double>(d, 0.0));
    global.set_upper_bounds(std::vector<double>(d, 1.0));
    global.set_max_objective(call, data);
    global.set_maxeval(o.acquisition_evaluations);
    try {
      global.optimize(u, f);
    } catch (const std::exception&) {
      // DIRECT-L's best-so-far stays in u; a failed search is no reason to stop the run.
    }
  }
  {
    nlopt::opt polish(nlopt::LN_BOBYQA, d);
    polish.set_lower_bounds(std::vector<double>(d, 0.0));
    polish.set_upper_bounds(std::vector<double>(d, 1.0));
    polish.set_max_objective(call, data);
    polish.set_maxeval(40 * d);
    polish.set_xtol_rel(1e-6);
    polish.set_initial_step(0.02);
    std::vector<double> v = u;
    double g = f;
    try {
      polish.optimize(v, g);
      if (g >= f) u = v, f = g;
    } catch (const std::exception&) {
    }
  }
  if (distance_to_evaluated(u) >= kDuplicateDistance) return {u, f};
  const auto cands = latin_hypercube(256, d, o.seed + 7919u * static_cast<unsigned>(iteration));
  double best = -1;
  std::vector<double> pick = cands.front();
  for (const auto& c : cands) {
    if (distance_to_evaluated(c) < kDuplicateDistance) continue;
    const double a = acquisition(c);
    if (a > best) best = a, pick = c;
  }
  return {pick, std::max(best, 0.0)};
}

int initial_design_size(const OptimizerOptions& o, int d) {
  if (o.initial_points > 0) return o.initial_points;
  return std::max(2, std::min(std::max(2 * d + 2, 8), o.max_evaluations / (2 * o.screen_replicas)));
}

}  // namespace fracopt::optimize::detail
