#include "fracopt/optimize/multi_fidelity_gp.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <nlopt.hpp>

namespace fracopt::optimize {
namespace {

// Bounds of the log hyper-parameters, as GaussianProcess's (targets standardised, inputs in
// [0, 1]): length scales 1/100..10 box widths, variances 0.01..100 (the discrepancy's down to
// 1e-4: a high tier that is exactly rho times the low one), noise variances 1e-8..1.
constexpr double kLogLenLo = -4.605170185988091, kLogLenHi = 2.302585092994046;
constexpr double kLogS2Lo = -4.605170185988091, kLogS2Hi = 4.605170185988091;
constexpr double kLogS2DeltaLo = -4.605170185988091;
constexpr double kLogSn2Lo = -18.420680743952367, kLogSn2Hi = 0.0;
constexpr double kRhoLo = -5.0, kRhoHi = 5.0;

}  // namespace

double MultiFidelityGp::kern(const double* a, const double* b, const double* inv_len,
                             double s2) const {
  const int d = static_cast<int>(xt_.rows());
  double r2 = 0;
  for (int k = 0; k < d; ++k) {
    const double t = (a[k] - b[k]) * inv_len[k];
    r2 += t * t;
  }
  if (kernel_ == Kernel::kSquaredExponential) return s2 * std::exp(-0.5 * r2);
  const double r = std::sqrt(5.0 * r2);
  return s2 * (1.0 + r + r * r / 3.0) * std::exp(-r);
}

MultiFidelityGp::Parts MultiFidelityGp::build(const Eigen::VectorXd& t) const {
  const int n = static_cast<int>(xt_.cols()), d = static_cast<int>(xt_.rows());
  const Eigen::VectorXd il_lo = (-t.head(d).array()).exp();
  const double s2_lo = std::exp(t[d]);
  const Eigen::VectorXd il_d = (-t.segment(d + 1, d).array()).exp();
  const double s2_d = std::exp(t[2 * d + 1]), rho = t[2 * d + 2];
  const double sn2_lo = std::exp(t[2 * d + 3]), sn2_hi = std::exp(t[2 * d + 4]);
  Parts p{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, 2)};
  for (int i = 0; i < n; ++i) {
    const bool hi_i = i >= n_lo_;
    p.h(i, 0) = hi_i ? rho : 1.0;
    p.h(i, 1) = hi_i ? 1.0 : 0.0;
    const double* a = xt_.col(i).data();
    for (int j = 0; j <= i; ++j) {
      const bool hi_j = j >= n_lo_;
      const double* b = xt_.col(j).data();
      double v = kern(a, b, il_lo.data(), s2_lo);
      if (hi_i && hi_j)
        v = rho * rho * v + kern(a, b, il_d.data(), s2_d);
      else if (hi_i || hi_j)
        v *= rho;
      p.k(i, j) = v;
      p.k(j, i) = v;
    }
    // Noise of the tier, plus jitter that keeps LLT alive for replicas and near-duplicates.
    p.k(i, i) += (hi_i ? sn2_hi : sn2_lo) + 1e-10 * (s2_lo + s2_d);
  }
  return p;
}

double MultiFidelityGp::log_marginal_likelihood(const Eigen::VectorXd& theta) const {
  const Parts p = build(theta);
  Eigen::LLT<Eigen::MatrixXd> llt(p.k);
  if (llt.info() != Eigen::Success) return -1e300;
  // Generalised least squares for the two constant means, then the concentrated likelihood.
  const Eigen::MatrixXd kih = llt.solve(p.h);
  const Eigen::Matrix2d a = p.h.transpose() * kih;
  const Eigen::Vector2d beta = a.ldlt().solve(kih.transpose() * y_);
  if (!beta.allFinite()) return -1e300;
  const Eigen::VectorXd r = y_ - p.h * beta;
  const double log_det_half = llt.matrixLLT().diagonal().array().log().sum();
  const double n = static_cast<double>(y_.size());
  const double ll =
      -0.5 * r.dot(llt.solve(r)) - log_det_half - 0.5 * n * std::log(2.0 * std::numbers::pi);
  return std::isfinite(ll) ? ll : -1e300;
}

void MultiFidelityGp::set_data(const Eigen::MatrixXd& x_lo, const Eigen::VectorXd& y_lo,
                               const Eigen::MatrixXd& x_hi, const Eigen::VectorXd& y_hi,
                               Kernel kernel) {
  if (x_lo.rows() < 2 || x_hi.rows() < 2 || x_lo.rows() != y_lo.size() ||
      x_hi.rows() != y_hi.size() || x_lo.cols() != x_hi.cols())
    throw std::invalid_argument(
        "MultiFidelityGp::fit: need >= 2 points per tier, one target each, the same dimension");
  kernel_ = kernel;
  n_lo_ = static_cast<int>(x_lo.rows());
  const int n = n_lo_ + static_cast<int>(x_hi.rows());
  xt_.resize(x_lo.cols(), n);
  xt_ << x_lo.transpose(), x_hi.transpose();
  Eigen::VectorXd y(n);
  y << y_lo, y_hi;
  y_mean_ = y.mean();
  const double var = (y.array() - y_mean_).square().sum() / static_cast<double>(n);
  y_scale_ = var > 0 ? std::sqrt(var) : 1.0;
  y_ = (y.array() - y_mean_) / y_scale_;
}

void MultiFidelityGp::fit(const Eigen::MatrixXd& x_lo, const Eigen::VectorXd& y_lo,
                          const Eigen::MatrixXd& x_hi, const Eigen::VectorXd& y_hi, Kernel kernel) {
  set_data(x_lo, y_lo, x_hi, y_hi, kernel);
  optimise(false);
}

void MultiFidelityGp::refit(const Eigen::MatrixXd& x_lo, const Eigen::VectorXd& y_lo,
                            const Eigen::MatrixXd& x_hi, const Eigen::VectorXd& y_hi,
                            Kernel kernel) {
  const bool warm = theta_.size() == 2 * x_lo.cols() + 5;
  set_data(x_lo, y_lo, x_hi, y_hi, kernel);
  optimise(warm);
}

namespace {

// BOBYQA on the entries `free` of theta (the others held), from theta itself; returns the
// likelihood reached and leaves the optimum in theta.
double maximise(const MultiFidelityGp& gp, std::vector<double>& theta, const std::vector<int>& free,
                const std::vector<double>& lo, const std::vector<double>& hi, int max_evaluations) {
  struct Data {
    const MultiFidelityGp* gp;
    std::vector<double>* theta;
    const std::vector<int>* free;
  } data{&gp, &theta, &free};
  auto objective = [](const std::vector<double>& v, std::vector<double>&, void* p) {
    const auto* d = static_cast<const Data*>(p);
    std::vector<double> t = *d->theta;
    for (std::size_t i = 0; i < d->free->size(); ++i) t[(*d->free)[i]] = v[i];
    return d->gp->log_marginal_likelihood(Eigen::Map<const Eigen::VectorXd>(t.data(), t.size()));
  };
  const auto m = free.size();
  std::vector<double> v(m), l(m), h(m);
  for (std::size_t i = 0; i < m; ++i) {
    l[i] = lo[free[i]], h[i] = hi[free[i]];
    v[i] = std::clamp(theta[free[i]], l[i], h[i]);
  }
  nlopt::opt opt(nlopt::LN_BOBYQA, static_cast<unsigned>(m));
  opt.set_lower_bounds(l);
  opt.set_upper_bounds(h);
  opt.set_max_objective(objective, &data);
  opt.set_maxeval(max_evaluations);
  opt.set_xtol_rel(1e-4);
  opt.set_initial_step(0.5);
  double f = -1e300;
  try {
    opt.optimize(v, f);
  } catch (const std::exception&) {
  }
  for (std::size_t i = 0; i < m; ++i) theta[free[i]] = v[i];
  return gp.log_marginal_likelihood(Eigen::Map<const Eigen::VectorXd>(theta.data(), theta.size()));
}

}  // namespace

void MultiFidelityGp::optimise(bool warm) {
  const int d = static_cast<int>(xt_.rows());
  const int p = 2 * d + 5;
  std::vector<double> lo(p), hi(p);
  for (int i = 0; i < d; ++i) {
    lo[i] = lo[d + 1 + i] = kLogLenLo;
    hi[i] = hi[d + 1 + i] = kLogLenHi;
  }
  lo[d] = kLogS2Lo, hi[d] = kLogS2Hi;
  lo[2 * d + 1] = kLogS2DeltaLo, hi[2 * d + 1] = kLogS2Hi;
  lo[2 * d + 2] = kRhoLo, hi[2 * d + 2] = kRhoHi;
  lo[2 * d + 3] = lo[2 * d + 4] = kLogSn2Lo;
  hi[2 * d + 3] = hi[2 * d + 4] = kLogSn2Hi;

  // Stage 1 (the recursive scheme of Le Gratiet & Garnier 2014 as a start): the low tier alone,
  // by GaussianProcess, its hyper-parameters moved to the pooled standardisation.
  const Eigen::MatrixXd x_lo = xt_.leftCols(n_lo_).transpose();
  const Eigen::VectorXd y_lo = y_.head(n_lo_);
  GaussianProcess lo_gp;
  lo_gp.fit(x_lo, y_lo, kernel_);
  const double lo_mean = y_lo.mean();
  const double lo_var = (y_lo.array() - lo_mean).square().mean();
  const double log_scale2 = std::log(lo_var > 0 ? lo_var : 1.0);
  std::vector<double> base(p, 0.0);
  for (int i = 0; i < d; ++i) base[i] = lo_gp.theta()[i];
  base[d] = std::clamp(lo_gp.theta()[d] + log_scale2, lo[d], hi[d]);
  base[2 * d + 3] = std::clamp(lo_gp.theta()[d + 1] + log_scale2, lo[2 * d + 3], hi[2 * d + 3]);
  // rho's start: the slope of the high values on the low model's mean there.
  const int n_hi = static_cast<int>(xt_.cols()) - n_lo_;
  Eigen::VectorXd m_lo(n_hi);
  for (int i = 0; i < n_hi; ++i) m_lo[i] = lo_gp.predict(xt_.col(n_lo_ + i)).mean;
  const Eigen::VectorXd y_hi = y_.tail(n_hi);
  const double cov = ((m_lo.array() - m_lo.mean()) * (y_hi.array() - y_hi.mean())).sum();
  const double vn = (m_lo.array() - m_lo.mean()).square().sum();
  const double rho0 = vn > 1e-12 ? std::clamp(cov / vn, kRhoLo + 0.1, kRhoHi - 0.1) : 1.0;

  // Stage 2: the discrepancy, rho and the high noise with the low tier held, from fixed starts
  // (a smooth discrepancy first: the usual belief about a model error); stage 3: everything.
  std::vector<int> stage2;
  for (int i = d + 1; i <= 2 * d + 2; ++i) stage2.push_back(i);
  stage2.push_back(2 * d + 4);
  std::vector<int> all(p);
  for (int i = 0; i < p; ++i) all[i] = i;
  struct Start {
    double len, s2, sn2;
  };
  const std::vector<Start> starts =
      warm ? std::vector<Start>{{1.0, 0.1, 1e-3}}
           : std::vector<Start>{{1.0, 0.1, 1e-3}, {0.3, 0.1, 1e-2}, {3.0, 1.0, 1e-4}};
  std::vector<std::vector<double>> cands;
  for (const auto& st : starts) {
    std::vector<double> t = base;
    for (int i = 0; i < d; ++i) t[d + 1 + i] = std::log(st.len);
    t[2 * d + 1] = std::log(st.s2);
    t[2 * d + 2] = rho0;
    t[2 * d + 4] = std::log(st.sn2);
    maximise(*this, t, stage2, lo, hi, 20 * static_cast<int>(stage2.size()));
    cands.push_back(t);
  }
  if (warm) {
    // Refit: the previous optimum, clamped into the bounds, competes.
    std::vector<double> t(theta_.data(), theta_.data() + p);
    for (int i = 0; i < p; ++i) t[i] = std::clamp(t[i], lo[i], hi[i]);
    cands.push_back(t);
  }
  double best = -std::numeric_limits<double>::infinity();
  std::vector<double> best_t;
  for (auto& t : cands) {
    const double f = maximise(*this, t, all, lo, hi, (warm ? 10 : 20) * p);
    if (f > best || best_t.empty()) best = f, best_t = t;
  }
  theta_ = Eigen::Map<const Eigen::VectorXd>(best_t.data(), p);
  const Parts parts = build(theta_);
  llt_.compute(parts.k);
  const Eigen::MatrixXd kih = llt_.solve(parts.h);
  beta_ = (parts.h.transpose() * kih).ldlt().solve(kih.transpose() * y_);
  if (!beta_.allFinite()) beta_.setZero();
  alpha_ = llt_.solve(y_ - parts.h * beta_);
}

void MultiFidelityGp::condition(const Eigen::VectorXd& x, double y, int tier) {
  // Low columns come first (build() tells the tiers apart by n_lo_): a low point is inserted
  // after the last low one.
  const int n = static_cast<int>(xt_.cols()), d = static_cast<int>(xt_.rows());
  const int at = tier == 0 ? n_lo_ : n;
  Eigen::MatrixXd xt(d, n + 1);
  xt << xt_.leftCols(at), x, xt_.rightCols(n - at);
  xt_ = std::move(xt);
  Eigen::VectorXd yv(n + 1);
  yv << y_.head(at), (y - y_mean_) / y_scale_, y_.tail(n - at);
  y_ = std::move(yv);
  if (tier == 0) ++n_lo_;
  const Parts parts = build(theta_);
  llt_.compute(parts.k);
  alpha_ = llt_.solve(y_ - parts.h * beta_);
}

MultiFidelityPrediction MultiFidelityGp::predict_both(const Eigen::VectorXd& x) const {
  const int n = static_cast<int>(xt_.cols()), d = static_cast<int>(xt_.rows());
  const Eigen::VectorXd& t = theta_;
  const Eigen::VectorXd il_lo = (-t.head(d).array()).exp();
  const double s2_lo = std::exp(t[d]);
  const Eigen::VectorXd il_d = (-t.segment(d + 1, d).array()).exp();
  const double s2_d = std::exp(t[2 * d + 1]), rho = t[2 * d + 2];
  // Covariances of f_hi(x) and f_lo(x) with every observation.
  Eigen::VectorXd kh(n), kl(n);
  for (int i = 0; i < n; ++i) {
    const double* xi = xt_.col(i).data();
    const double c = kern(xi, x.data(), il_lo.data(), s2_lo);
    if (i >= n_lo_) {
      kh[i] = rho * rho * c + kern(xi, x.data(), il_d.data(), s2_d);
      kl[i] = rho * c;
    } else {
      kh[i] = rho * c;
      kl[i] = c;
    }
  }
  const Eigen::VectorXd vh = llt_.matrixL().solve(kh), vl = llt_.matrixL().solve(kl);
  const double var_h = std::max(0.0, rho * rho * s2_lo + s2_d - vh.squaredNorm());
  const double var_l = std::max(0.0, s2_lo - vl.squaredNorm());
  MultiFidelityPrediction out;
  out.high = {y_mean_ + y_scale_ * (rho * beta_[0] + beta_[1] + kh.dot(alpha_)),
              y_scale_ * std::sqrt(var_h)};
  out.low = {y_mean_ + y_scale_ * (beta_[0] + kl.dot(alpha_)), y_scale_ * std::sqrt(var_l)};
  out.covariance = y_scale_ * y_scale_ * (rho * s2_lo - vh.dot(vl));
  return out;
}

double MultiFidelityGp::variance_reduction(const Eigen::VectorXd& x, int tier) const {
  const MultiFidelityPrediction p = predict_both(x);
  const double sn = noise_std_dev(tier);
  if (tier == 1) {
    const double v = p.high.std_dev * p.high.std_dev;
    return v * v / (v + sn * sn);
  }
  const double v = p.low.std_dev * p.low.std_dev;
  return p.covariance * p.covariance / (v + sn * sn);
}

double MultiFidelityGp::rho() const {
  return theta_[theta_.size() - 3];
}

double MultiFidelityGp::noise_std_dev(int tier) const {
  return y_scale_ * std::exp(0.5 * theta_[theta_.size() - (tier == 1 ? 1 : 2)]);
}

}  // namespace fracopt::optimize
