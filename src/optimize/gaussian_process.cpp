#include "fracopt/optimize/gaussian_process.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

namespace fracopt::optimize {
namespace {

// Bounds of the log hyper-parameters, targets standardised and inputs in [0, 1]:
// length scales from 1/100 to 10 box widths, signal variance 0.01..100, noise variance from
// 1e-8 (interpolation of a deterministic function) to 1 (all noise).
constexpr double kLogLenLo = -4.605170185988091, kLogLenHi = 2.302585092994046;
constexpr double kLogS2Lo = -4.605170185988091, kLogS2Hi = 4.605170185988091;
constexpr double kLogSn2Lo = -18.420680743952367, kLogSn2Hi = 0.0;

}  // namespace

double GaussianProcess::kernel(const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                               const Eigen::VectorXd& inv_len, double s2) const {
  const double r2 = (a - b).cwiseProduct(inv_len).squaredNorm();
  if (kernel_ == Kernel::kSquaredExponential) return s2 * std::exp(-0.5 * r2);
  const double r = std::sqrt(5.0 * r2);
  return s2 * (1.0 + r + r * r / 3.0) * std::exp(-r);
}

Eigen::MatrixXd GaussianProcess::gram(const Eigen::VectorXd& theta) const {
  const int n = static_cast<int>(x_.rows()), d = static_cast<int>(x_.cols());
  const Eigen::VectorXd inv_len = (-theta.head(d).array()).exp();
  const double s2 = std::exp(theta[d]), sn2 = std::exp(theta[d + 1]);
  Eigen::MatrixXd k(n, n);
  for (int i = 0; i < n; ++i) {
    for (int j = 0; j <= i; ++j) {
      const double v = kernel(x_.row(i).transpose(), x_.row(j).transpose(), inv_len, s2);
      k(i, j) = v;
      k(j, i) = v;
    }
    k(i, i) += sn2 + 1e-10 * s2;  // jitter: keeps LLT alive for near-duplicate points
  }
  return k;
}

double GaussianProcess::log_marginal_likelihood(const Eigen::VectorXd& theta) const {
  Eigen::LLT<Eigen::MatrixXd> llt(gram(theta));
  if (llt.info() != Eigen::Success) return -1e300;
  const Eigen::VectorXd a = llt.solve(y_);
  const double log_det_half = llt.matrixLLT().diagonal().array().log().sum();
  const double n = static_cast<double>(y_.size());
  return -0.5 * y_.dot(a) - log_det_half - 0.5 * n * std::log(2.0 * std::numbers::pi);
}

void GaussianProcess::fit(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, Kernel kernel) {
  if (x.rows() < 2 || x.rows() != y.size())
    throw std::invalid_argument("GaussianProcess::fit: need >= 2 points and one target each");
  kernel_ = kernel;
  x_ = x;
  y_mean_ = y.mean();
  const double var = (y.array() - y_mean_).square().sum() / static_cast<double>(y.size());
  y_scale_ = var > 0 ? std::sqrt(var) : 1.0;
  y_ = (y.array() - y_mean_) / y_scale_;

  const int d = static_cast<int>(x.cols());
  const int p = d + 2;
  std::vector<double> lo(p), hi(p);
  for (int i = 0; i < d; ++i) lo[i] = kLogLenLo, hi[i] = kLogLenHi;
  lo[d] = kLogS2Lo, hi[d] = kLogS2Hi, lo[d + 1] = kLogSn2Lo, hi[d + 1] = kLogSn2Hi;

  auto objective = [](const std::vector<double>& t, std::vector<double>&, void* data) {
    const auto* self = static_cast<const GaussianProcess*>(data);
    return self->log_marginal_likelihood(Eigen::Map<const Eigen::VectorXd>(t.data(), t.size()));
  };
  // Fixed starts (smooth-and-quiet, short-and-noisy, long-and-noisy): deterministic, and three
  // basins are enough for 4-6 hyper-parameters on tens of points.
  const double starts[3][3] = {{std::log(0.5), 0.0, std::log(1e-4)},
                               {std::log(0.2), 0.0, std::log(1e-1)},
                               {std::log(1.0), 0.0, std::log(1e-2)}};
  double best = -1e300;
  std::vector<double> best_t;
  for (const auto& s : starts) {
    std::vector<double> t(p, s[0]);
    t[d] = s[1];
    t[d + 1] = s[2];
    nlopt::opt opt(nlopt::LN_BOBYQA, p);
    opt.set_lower_bounds(lo);
    opt.set_upper_bounds(hi);
    opt.set_max_objective(objective, this);
    opt.set_maxeval(150 * p / 6 + 50);
    opt.set_xtol_rel(1e-4);
    opt.set_initial_step(0.5);
    double f = -1e300;
    try {
      opt.optimize(t, f);
    } catch (const std::exception&) {
      f = log_marginal_likelihood(Eigen::Map<const Eigen::VectorXd>(t.data(), p));
    }
    if (f > best || best_t.empty()) best = f, best_t = t;
  }
  theta_ = Eigen::Map<const Eigen::VectorXd>(best_t.data(), p);
  llt_.compute(gram(theta_));
  alpha_ = llt_.solve(y_);
}

GpPrediction GaussianProcess::predict(const Eigen::VectorXd& x) const {
  const int n = static_cast<int>(x_.rows()), d = static_cast<int>(x_.cols());
  const Eigen::VectorXd inv_len = (-theta_.head(d).array()).exp();
  const double s2 = std::exp(theta_[d]);
  Eigen::VectorXd ks(n);
  for (int i = 0; i < n; ++i) ks[i] = kernel(x_.row(i).transpose(), x, inv_len, s2);
  const Eigen::VectorXd v = llt_.matrixL().solve(ks);
  const double var = std::max(0.0, s2 - v.squaredNorm());
  return {y_mean_ + y_scale_ * ks.dot(alpha_), y_scale_ * std::sqrt(var)};
}

void GaussianProcess::condition(const Eigen::VectorXd& x, double y) {
  const auto n = x_.rows();
  x_.conservativeResize(n + 1, Eigen::NoChange);
  x_.row(n) = x.transpose();
  y_.conservativeResize(n + 1);
  y_[n] = (y - y_mean_) / y_scale_;
  llt_.compute(gram(theta_));
  alpha_ = llt_.solve(y_);
}

double GaussianProcess::noise_std_dev() const {
  return y_scale_ * std::exp(0.5 * theta_[theta_.size() - 1]);
}

double expected_improvement(const GpPrediction& p, double best, double xi) {
  const double gain = p.mean - best - xi;
  if (p.std_dev <= 0) return std::max(0.0, gain);
  const double z = gain / p.std_dev;
  const double cdf = 0.5 * std::erfc(-z / std::numbers::sqrt2);
  const double pdf = std::exp(-0.5 * z * z) / std::sqrt(2.0 * std::numbers::pi);
  return gain * cdf + p.std_dev * pdf;
}

}  // namespace fracopt::optimize
