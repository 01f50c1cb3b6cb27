#pragma once
/// @file
/// @brief Gaussian-process regression with an ARD kernel and a noise term (Rasmussen &
/// Williams, *Gaussian Processes for Machine Learning*, MIT Press 2006, ch. 2 and 5).
///
/// Kernels, with r^2 = sum_i ((x_i - x'_i) / l_i)^2:
///   Matérn 5/2:          k = s2 (1 + sqrt(5) r + 5 r^2 / 3) exp(-sqrt(5) r)     (R&W eq. 4.17)
///   squared exponential: k = s2 exp(-r^2 / 2)
/// plus sn2 on the diagonal (observation noise). Targets are standardised (zero mean, unit
/// variance) before the fit. Hyper-parameters (log l_i, log s2, log sn2) maximise the log
/// marginal likelihood  log p(y|X) = -y^T a / 2 - sum log L_ii - n/2 log 2 pi,  a = K^-1 y,
/// K = L L^T (Eigen::LLT), with NLopt LN_BOBYQA from fixed starts (deterministic).
/// Expected improvement (Jones, Schonlau & Welch, J. Global Optim. 13, 1998):
///   EI = (mu - f+ - xi) Phi(z) + s phi(z),  z = (mu - f+ - xi) / s.

#include <Eigen/Dense>

#include "fracopt/optimize/algorithm.hpp"

namespace fracopt::optimize {

/// @brief Posterior of the latent function at one point.
struct GpPrediction {
  double mean = 0.0;
  double std_dev = 0.0;  ///< latent (noise-free) std-dev
};

class GaussianProcess {
 public:
  /// @brief Fit to rows of `x` (n x d, normalised coordinates in [0, 1]) and targets `y` (n).
  /// Throws std::invalid_argument for n < 2 or mismatched sizes.
  void fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, Kernel kernel);

  /// @brief Posterior mean and latent std-dev at `x` (d), in the units of y.
  GpPrediction predict(const Eigen::VectorXd& x) const;

  /// @brief Add one observation `y` (units of y) at `x` (d) with the fitted hyper-parameters and
  /// standardisation kept: the conditioning of a refit without the refit. The batch proposals'
  /// "kriging believer" (Ginsbourger, Le Riche & Carraro 2010) adds y = predict(x).mean, which
  /// leaves the mean unchanged and shrinks the std-dev near x to the noise level or below.
  void condition(const Eigen::VectorXd& x, double y);

  /// @brief Log marginal likelihood of the standardised targets at log hyper-parameters
  /// `theta` = (log l_1..d, log s2, log sn2); -1e300 where K is not positive definite.
  double log_marginal_likelihood(const Eigen::VectorXd& theta) const;

  const Eigen::VectorXd& theta() const { return theta_; }
  /// @brief Fitted noise std-dev in the units of y.
  double noise_std_dev() const;

 private:
  double kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b, const Eigen::VectorXd& inv_len,
                double s2) const;
  Eigen::MatrixXd gram(const Eigen::VectorXd& theta) const;

  Kernel kernel_ = Kernel::kMatern52;
  Eigen::MatrixXd x_;
  Eigen::VectorXd y_;  // standardised
  double y_mean_ = 0.0, y_scale_ = 1.0;
  Eigen::VectorXd theta_;
  // Factorised (empty) from the start: a default LLT leaves its info member unset, and copying an
  // unfitted model (the believer's copy of a search's unused constraint model) read it (UBSan).
  Eigen::LLT<Eigen::MatrixXd> llt_{Eigen::MatrixXd()};
  Eigen::VectorXd alpha_;
};

/// @brief Expected improvement over `best` (maximisation) with margin `xi`; 0 where std_dev is 0
/// and the mean does not exceed best + xi.
double expected_improvement(const GpPrediction& p, double best, double xi);

}  // namespace fracopt::optimize
