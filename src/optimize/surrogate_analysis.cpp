#include "fracopt/optimize/surrogate_analysis.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <set>
#include <stdexcept>

#include "fracopt/optimize/multi_fidelity_gp.hpp"

namespace fracopt::optimize {
namespace {

// Radical inverse of i in base b: the Halton sequence's coordinate (i >= 1 skips the origin).
double radical_inverse(int i, int base) {
  double f = 1.0, r = 0.0;
  while (i > 0) {
    f /= base;
    r += f * (i % base);
    i /= base;
  }
  return r;
}

constexpr int kPrimes[] = {2, 3, 5, 7, 11, 13, 17, 19};

struct Rows {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
  int distinct = 0;
};

Rows rows_at(const std::vector<Variable>& vars, const std::vector<io::EvaluationRecord>& records,
             const std::string& fidelity) {
  std::vector<const io::EvaluationRecord*> sel;
  std::set<std::vector<double>> xs;
  for (const auto& r : records)
    if (r.fidelity == fidelity && r.x.size() == vars.size()) sel.push_back(&r), xs.insert(r.x);
  Rows out{Eigen::MatrixXd(sel.size(), vars.size()), Eigen::VectorXd(sel.size()),
           static_cast<int>(xs.size())};
  for (std::size_t i = 0; i < sel.size(); ++i) {
    for (std::size_t j = 0; j < vars.size(); ++j)
      out.x(i, j) = (sel[i]->x[j] - vars[j].lo) / (vars[j].hi - vars[j].lo);
    out.y[i] = sel[i]->objective;
  }
  return out;
}

}  // namespace

RunSurrogate fit_run_surrogate(const std::vector<Variable>& variables,
                               const std::vector<io::EvaluationRecord>& records,
                               const std::vector<std::string>& ladder, Kernel kernel) {
  if (ladder.empty()) throw std::invalid_argument("fit_run_surrogate: empty ladder");
  const Rows lo = rows_at(variables, records, ladder[0]);
  if (lo.y.size() < 2)
    throw std::invalid_argument("fit_run_surrogate: fewer than 2 records at " + ladder[0]);
  char buf[256];
  if (ladder.size() >= 2 && ladder[1] != ladder[0]) {
    const Rows hi = rows_at(variables, records, ladder[1]);
    if (hi.distinct >= 3) {
      auto gp = std::make_shared<MultiFidelityGp>();
      gp->fit(lo.x, lo.y, hi.x, hi.y, kernel);
      std::snprintf(buf, sizeof buf,
                    "co-kriging of %s (%d points, %d evaluations) and %s (%d points, %d "
                    "evaluations), rho = %.3g",
                    ladder[0].c_str(), lo.distinct, static_cast<int>(lo.y.size()),
                    ladder[1].c_str(), hi.distinct, static_cast<int>(hi.y.size()), gp->rho());
      return {[gp](const Eigen::VectorXd& u) { return gp->predict(u); }, buf};
    }
  }
  auto gp = std::make_shared<GaussianProcess>();
  gp->fit(lo.x, lo.y, kernel);
  std::snprintf(buf, sizeof buf, "Gaussian process of %s (%d points, %d evaluations)",
                ladder[0].c_str(), lo.distinct, static_cast<int>(lo.y.size()));
  return {[gp](const Eigen::VectorXd& u) { return gp->predict(u); }, buf};
}

std::vector<PartialDependence> partial_dependence(const Predictor& predict,
                                                  const std::vector<Variable>& variables,
                                                  const PartialDependenceOptions& o) {
  if (o.grid_points < 2 || o.samples < 1)
    throw std::invalid_argument("partial_dependence: grid_points >= 2 and samples >= 1 needed");
  const int d = static_cast<int>(variables.size());
  std::vector<PartialDependence> out;
  for (int i = 0; i < d; ++i) {
    PartialDependence pd;
    pd.variable = variables[i].name;
    for (int g = 0; g < o.grid_points; ++g) {
      const double v = static_cast<double>(g) / (o.grid_points - 1);
      double mean = 0, band = 0;
      Eigen::VectorXd u(d);
      for (int m = 1; m <= o.samples; ++m) {
        // The other variables take the Halton point's coordinates in order (the same sample
        // for every grid value and every variable: PD curves are comparable).
        int k = 0;
        for (int j = 0; j < d; ++j) u[j] = j == i ? v : radical_inverse(m, kPrimes[k++ % 8]);
        const GpPrediction p = predict(u);
        mean += p.mean;
        band += p.std_dev;
      }
      pd.x.push_back(variables[i].lo + v * (variables[i].hi - variables[i].lo));
      pd.mean.push_back(mean / o.samples);
      pd.band.push_back(band / o.samples);
    }
    out.push_back(std::move(pd));
  }
  return out;
}

std::vector<BoundWarning> bound_warnings(const Predictor& predict,
                                         const std::vector<Variable>& variables,
                                         const std::vector<double>& optimum_x,
                                         const BoundWarningOptions& o) {
  if (optimum_x.size() != variables.size())
    throw std::invalid_argument("bound_warnings: one optimum coordinate per variable expected");
  if (!(o.step > 0) || !(o.tolerance >= 0))
    throw std::invalid_argument("bound_warnings: step > 0 and tolerance >= 0 needed");
  const int d = static_cast<int>(variables.size());
  Eigen::VectorXd u(d);
  for (int j = 0; j < d; ++j)
    u[j] = (optimum_x[j] - variables[j].lo) / (variables[j].hi - variables[j].lo);
  const GpPrediction at = predict(u);
  std::vector<BoundWarning> out;
  for (int j = 0; j < d; ++j) {
    for (const bool upper : {false, true}) {
      const double dist = upper ? 1.0 - u[j] : u[j];
      if (dist > o.tolerance) continue;
      BoundWarning w;
      w.variable = static_cast<std::size_t>(j);
      w.name = variables[j].name;
      w.upper = upper;
      w.bound = upper ? variables[j].hi : variables[j].lo;
      w.distance = std::max(0.0, dist);
      Eigen::VectorXd inside = u;
      inside[j] += upper ? -o.step : o.step;
      w.outward_slope = (at.mean - predict(inside).mean) / o.step;
      w.gain_estimate = std::max(0.0, w.outward_slope) * o.widen;
      w.std_dev = at.std_dev;
      w.may_matter = w.outward_slope > 0 && w.gain_estimate > w.std_dev;
      char buf[512];
      std::snprintf(buf, sizeof buf,
                    "%s sits at its %s bound %g (%.2g %% of the range away); the surrogate %s "
                    "outward at %.3g per range width, so widening the bound by %.0f %% could "
                    "gain about %.3g (posterior std-dev there %.3g): %s",
                    w.name.c_str(), upper ? "upper" : "lower", w.bound, 100.0 * w.distance,
                    w.outward_slope > 0 ? "still rises" : "falls or is flat", w.outward_slope,
                    100.0 * o.widen, w.gain_estimate, w.std_dev,
                    w.may_matter ? "worth widening" : "within the model's uncertainty");
      w.message = buf;
      out.push_back(std::move(w));
    }
  }
  return out;
}

}  // namespace fracopt::optimize
