#pragma once
/// @file
/// @brief Two-tier multi-fidelity Gaussian process: autoregressive co-kriging (Kennedy &
/// O'Hagan, Biometrika 87, 2000; Forrester, Sóbester & Keane, Proc. R. Soc. A 463, 2007).
///
///   f_lo(x) ~ GP(m_lo, k_lo),   f_hi(x) = rho f_lo(x) + delta(x),   delta ~ GP(m_d, k_d),
///   y_t = f_t(x) + eps_t,  eps_t ~ N(0, sn2_t)  (each tier its own noise),
///
/// k_lo and k_d both ARD kernels of the same family as GaussianProcess (Matérn 5/2 or squared
/// exponential), each with its own length scales and variance. The joint covariance of the
/// observations is
///   cov(y_lo, y_lo') = k_lo + sn2_lo [same point],  cov(y_lo, y_hi') = rho k_lo,
///   cov(y_hi, y_hi') = rho^2 k_lo + k_d + sn2_hi [same point].
/// Targets of both tiers are standardised with the pooled mean and std-dev (an affine map of
/// both tiers leaves rho unchanged). The constant means (m_lo, m_d) are the generalised
/// least-squares estimate for each hyper-parameter vector (the likelihood is concentrated on
/// them; prediction uses them as plug-in values). Hyper-parameters
///   theta = (log l_lo[d], log s2_lo, log l_d[d], log s2_d, rho, log sn2_lo, log sn2_hi)
/// maximise the log marginal likelihood with NLopt LN_BOBYQA in three stages, deterministic:
/// (1) the low tier alone by GaussianProcess (its fixed starts); (2) with the low part held,
/// the discrepancy, rho (started at the slope of the high values on the low model's mean) and
/// the high noise, from fixed starts; (3) all jointly from each stage-2 result (and, on
/// refit(), from the previous optimum). Cholesky by Eigen::LLT.

#include <Eigen/Dense>

#include "fracopt/optimize/gaussian_process.hpp"

namespace fracopt::optimize {

/// @brief The posterior at one point: both tiers' latent values and their covariance.
struct MultiFidelityPrediction {
  GpPrediction high;        ///< latent f_hi: mean and std-dev, units of y
  GpPrediction low;         ///< latent f_lo
  double covariance = 0.0;  ///< posterior cov(f_hi(x), f_lo(x)), units of y^2
};

class MultiFidelityGp {
 public:
  /// @brief Fit to low-tier rows `x_lo` (n_lo x d, normalised) with targets `y_lo` and
  /// high-tier rows `x_hi` (n_hi x d) with `y_hi`. Repeated rows (replicas) are allowed.
  /// Throws std::invalid_argument for n_lo < 2, n_hi < 2, or mismatched sizes.
  void fit(const Eigen::MatrixXd& x_lo, const Eigen::VectorXd& y_lo, const Eigen::MatrixXd& x_hi,
           const Eigen::VectorXd& y_hi, Kernel kernel);

  /// @brief Refit to new data of the same dimension with the previous optimum as one more
  /// start (fewer likelihood evaluations than fit()); a plain fit() when there is none.
  void refit(const Eigen::MatrixXd& x_lo, const Eigen::VectorXd& y_lo, const Eigen::MatrixXd& x_hi,
             const Eigen::VectorXd& y_hi, Kernel kernel);

  /// @brief Posterior of the high tier's latent function at `x` (d, normalised).
  GpPrediction predict(const Eigen::VectorXd& x) const { return predict_both(x).high; }
  /// @brief Posterior of both tiers at `x`, with their covariance.
  MultiFidelityPrediction predict_both(const Eigen::VectorXd& x) const;

  /// @brief Variance of f_hi(x) removed by one more observation of tier `tier` (0 low, 1 high)
  /// at x: cov(f_hi(x), y_t(x))^2 / var(y_t(x)), units of y^2.
  double variance_reduction(const Eigen::VectorXd& x, int tier) const;

  /// @brief Add one observation `y` of tier `tier` (0 low, 1 high) at `x` with theta, the
  /// standardisation and the constant means (beta) kept: conditioning without a refit, for the
  /// batch proposals' kriging believer. With y = that tier's posterior mean at x the posterior
  /// means stay as they are and the variances near x shrink.
  void condition(const Eigen::VectorXd& x, double y, int tier);

  /// @brief Concentrated log marginal likelihood of the standardised targets at `theta`;
  /// -1e300 where the covariance is not positive definite.
  double log_marginal_likelihood(const Eigen::VectorXd& theta) const;

  const Eigen::VectorXd& theta() const { return theta_; }
  int dimension() const { return static_cast<int>(xt_.rows()); }
  /// @brief Fitted scale factor rho between the tiers (dimensionless).
  double rho() const;
  /// @brief Fitted noise std-dev of tier `tier` (0 low, 1 high), units of y.
  double noise_std_dev(int tier) const;

 private:
  struct Parts {
    Eigen::MatrixXd k;  // joint covariance, noise on the diagonal
    Eigen::MatrixXd h;  // n x 2 mean basis
  };
  Parts build(const Eigen::VectorXd& theta) const;
  double kern(const double* a, const double* b, const double* inv_len, double s2) const;
  void optimise(bool warm);
  void set_data(const Eigen::MatrixXd& x_lo, const Eigen::VectorXd& y_lo,
                const Eigen::MatrixXd& x_hi, const Eigen::VectorXd& y_hi, Kernel kernel);

  Kernel kernel_ = Kernel::kMatern52;
  Eigen::MatrixXd xt_;  // d x n: low points' columns first, then high ones
  Eigen::VectorXd y_;   // standardised
  int n_lo_ = 0;
  double y_mean_ = 0.0, y_scale_ = 1.0;
  Eigen::VectorXd theta_;
  Eigen::Vector2d beta_ = Eigen::Vector2d::Zero();
  // Factorised (empty) from the start: a default LLT leaves its info member unset, and copying an
  // unfitted model (the believer's copy of a search's unused constraint model) read it (UBSan).
  Eigen::LLT<Eigen::MatrixXd> llt_{Eigen::MatrixXd()};
  Eigen::VectorXd alpha_;
};

}  // namespace fracopt::optimize
