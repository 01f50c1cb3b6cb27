#pragma once
/// @file
/// @brief What a fitted surrogate says about a run, for the report: the surrogate refitted from
/// a run's records, each variable's partial dependence with an uncertainty band, and warnings
/// for an optimum that sits on a bound of the search box.
///
/// Partial dependence (Friedman, Ann. Stat. 29, 2001) of variable i at value v:
///   PD_i(v) = (1/M) sum_m mu(u with u_i = v, the others = s_m)
/// over a fixed quasi-random (Halton) sample s_1..s_M of the other variables in the box; the band
/// is the averaged posterior std-dev (1/M) sum_m sigma(...). By the triangle inequality that is an
/// upper bound on the posterior std-dev of PD_i(v) itself (equal where the posterior errors at
/// the M points are perfectly correlated), so the band is conservative.

#include <functional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "fracopt/io/evaluation_record.hpp"
#include "fracopt/optimize/gaussian_process.hpp"
#include "fracopt/optimize/variable.hpp"

namespace fracopt::optimize {

/// @brief A surrogate's posterior at normalised u (the box mapped to [0, 1] per variable):
/// GaussianProcess::predict, MultiFidelityGp::predict (high tier), or any model alike.
using Predictor = std::function<GpPrediction(const Eigen::VectorXd& u)>;

/// @brief A surrogate refitted from a run's records.
struct RunSurrogate {
  Predictor predict;        ///< objective's posterior (the top modelled tier), normalised u
  std::string description;  ///< in words: model, tiers and point counts, e.g. for a caption
};

/// @brief Fit the surrogate of a run: co-kriging (MultiFidelityGp) of the records at ladder[0]
/// and ladder[1] when the ladder has two levels and ladder[1] has >= 3 distinct points (the
/// confirmations count), else a GaussianProcess on the records at ladder[0]. Every record is one
/// row (replicas are rows of their own; failed ones carry their penalty, as in the search).
/// Throws std::invalid_argument when ladder[0] has fewer than 2 records.
RunSurrogate fit_run_surrogate(const std::vector<Variable>& variables,
                               const std::vector<io::EvaluationRecord>& records,
                               const std::vector<std::string>& ladder,
                               Kernel kernel = Kernel::kMatern52);

/// @brief One variable's partial dependence on a grid.
struct PartialDependence {
  std::string variable;
  std::vector<double> x;     ///< grid, model units (lo..hi)
  std::vector<double> mean;  ///< PD_i at each grid value, units of the objective
  std::vector<double> band;  ///< averaged posterior std-dev there (a conservative 1-sigma band)
};

struct PartialDependenceOptions {
  int grid_points = 21;  ///< grid values per variable, lo to hi inclusive; >= 2
  int samples = 256;     ///< Halton points over the other variables; >= 1
};

/// @brief Partial dependence of every variable, in the variables' order.
/// Throws std::invalid_argument for grid_points < 2 or samples < 1.
std::vector<PartialDependence> partial_dependence(const Predictor& predict,
                                                  const std::vector<Variable>& variables,
                                                  const PartialDependenceOptions& options = {});

/// @brief An optimum coordinate on (within a tolerance of) a bound of the search box.
struct BoundWarning {
  std::size_t variable = 0;  ///< index in the variables
  std::string name;
  bool upper = false;     ///< true: the upper bound, false: the lower one
  double bound = 0.0;     ///< the bound, model units
  double distance = 0.0;  ///< |optimum - bound|, fraction of the range
  /// Posterior-mean slope towards the outside, objective per range width: one-sided difference
  /// from `step` inside to the optimum (> 0: the surrogate still rises at the bound).
  double outward_slope = 0.0;
  double gain_estimate = 0.0;  ///< first order: outward_slope * widen (objective units)
  double std_dev = 0.0;        ///< posterior std-dev at the optimum (objective units)
  /// outward_slope > 0 and gain_estimate > std_dev: widening the bound could beat the model's
  /// own uncertainty at the optimum.
  bool may_matter = false;
  std::string message;  ///< one sentence for the report
};

struct BoundWarningOptions {
  double tolerance = 0.02;  ///< "on a bound": within this fraction of the range; >= 0
  double widen = 0.1;       ///< the widening the gain estimate assumes, fraction of the range
  double step = 0.02;       ///< finite-difference step, fraction of the range; > 0
};

/// @brief Every coordinate of `optimum_x` (model units) on a bound, lower before upper, in the
/// variables' order; empty when the optimum is inside the box.
std::vector<BoundWarning> bound_warnings(const Predictor& predict,
                                         const std::vector<Variable>& variables,
                                         const std::vector<double>& optimum_x,
                                         const BoundWarningOptions& options = {});

}  // namespace fracopt::optimize
