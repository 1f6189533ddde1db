// The Gaussian process (its hyperparameter search, which calls Ceres Solver, is in gp_ceres.cpp).
#include "dmptk/generalize/gp.hpp"

#include "dmptk/core/error.hpp"

#include "ceres_module.hpp"

#include <Eigen/Cholesky>

#include <cmath>
#include <limits>

namespace dmptk {

namespace {

Eigen::MatrixXd kernel_matrix(const Eigen::MatrixXd& x, const GpHyperparameters& h) {
  const Eigen::Index m = x.rows();
  Eigen::MatrixXd k(m, m);
  for (Eigen::Index a = 0; a < m; ++a)
    for (Eigen::Index b = 0; b <= a; ++b) {
      const double r2 =
          ((x.row(a) - x.row(b)).transpose().array() / h.length.array()).square().sum();
      k(a, b) = k(b, a) = h.signal_variance * std::exp(-0.5 * r2);
    }
  return k;
}

// For libdmptk_ceres.so's search (ceres_module.hpp): no exception into Ceres' frames.
double log_marginal_likelihood_or_nan(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                      const GpHyperparameters& hyper, double jitter,
                                      Eigen::VectorXd* gradient) noexcept {
  try {
    return GaussianProcess::log_marginal_likelihood(x, y, hyper, jitter, gradient);
  } catch (...) {
    return std::numeric_limits<double>::quiet_NaN();
  }
}

}  // namespace

double GaussianProcess::log_marginal_likelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                                const GpHyperparameters& h, double jitter,
                                                Eigen::VectorXd* gradient) {
  const Eigen::Index m = x.rows(), dims = x.cols();
  const Eigen::MatrixXd kf = kernel_matrix(x, h);
  Eigen::MatrixXd k = kf;
  k.diagonal().array() += h.noise_variance + jitter * h.signal_variance;
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success) return -INFINITY;
  const Eigen::VectorXd alpha = llt.solve(y);
  const Eigen::MatrixXd l = llt.matrixL();
  // Eq. (2.30): -1/2 y^T K^-1 y - 1/2 log|K| - m/2 log 2 pi.
  const double ll = -0.5 * y.dot(alpha) - l.diagonal().array().log().sum() -
                    0.5 * static_cast<double>(m) * std::log(2 * M_PI);
  if (gradient) {
    // Eq. (5.9): d/dtheta = 1/2 tr((alpha alpha^T - K^-1) dK/dtheta).
    const Eigen::MatrixXd inner =
        alpha * alpha.transpose() - llt.solve(Eigen::MatrixXd::Identity(m, m));
    gradient->resize(dims + 2);
    for (Eigen::Index i = 0; i < dims; ++i) {
      Eigen::MatrixXd dk(m, m);
      for (Eigen::Index a = 0; a < m; ++a)
        for (Eigen::Index b = 0; b < m; ++b) {
          const double d = (x(a, i) - x(b, i)) / h.length[i];
          dk(a, b) = kf(a, b) * d * d;  // d k / d log l_i
        }
      (*gradient)[i] = 0.5 * (inner.cwiseProduct(dk)).sum();
    }
    Eigen::MatrixXd dsignal = kf;  // d K / d log s_f^2 (the jitter follows the signal variance)
    dsignal.diagonal().array() += jitter * h.signal_variance;
    (*gradient)[dims] = 0.5 * (inner.cwiseProduct(dsignal)).sum();
    (*gradient)[dims + 1] = 0.5 * h.noise_variance * inner.trace();
  }
  return ll;
}

GaussianProcess::GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                 const GpOptions& options, const GpHyperparameters* start)
    : x_(x), options_(options) {
  const Eigen::Index m = x.rows(), dims = x.cols();
  if (m < 1 || y.size() != m) throw_data("", "internal: a GP needs one target per example");
  offset_ = y.mean();
  const double var = m > 1 ? (y.array() - offset_).square().sum() / static_cast<double>(m - 1) : 0;
  scale_ = std::sqrt(var);
  constant_ = !(scale_ > 1e-12 * std::max(1.0, std::abs(offset_)));
  if (constant_) scale_ = 1;
  y_ = (y.array() - offset_) / scale_;
  if (start) {
    hyper_ = *start;
  } else {
    hyper_.length.resize(dims);
    for (Eigen::Index i = 0; i < dims; ++i) {
      const double range = x.col(i).maxCoeff() - x.col(i).minCoeff();
      hyper_.length[i] = range > 0 ? range : 1;
    }
  }
  if (constant_) return;
  if (options.optimise && m > 1) {
    auto logs = [&](const GpHyperparameters& h) {
      Eigen::VectorXd p(dims + 2);
      for (Eigen::Index i = 0; i < dims; ++i) p[i] = std::log(h.length[i]);
      p[dims] = std::log(h.signal_variance);
      p[dims + 1] = std::log(h.noise_variance);
      return p;
    };
    const Eigen::VectorXd centre = logs(hyper_);
    detail::GpSearch search;
    detail::ceres_function<detail::OptimiseGp>(detail::optimise_gp_name)(
        x_, y_, options_, centre, hyper_.noise_variance, log_marginal_likelihood_or_nan, search);
    if (!search.error.empty())
      throw_data("", "the GP's hyperparameter search failed: " + search.error);
    const double best = search.best;
    if (std::isfinite(best)) {
      converged_ = search.converged;
      message_ = search.message;
      start_ = search.logs;
    }
    if (!std::isfinite(best)) {
      converged_ = false;
      message_ = "no start of the hyperparameter optimisation gave a usable solution";
    } else {
      hyper_ = detail::gp_from_logs(start_.data(), dims);
    }
  }
  factorise();
}

void GaussianProcess::factorise() {
  Eigen::MatrixXd k = kernel_matrix(x_, hyper_);
  k.diagonal().array() += hyper_.noise_variance + options_.jitter * hyper_.signal_variance;
  const Eigen::LLT<Eigen::MatrixXd> llt(k);
  if (llt.info() != Eigen::Success)
    throw_data("", "the GP's kernel matrix is not positive definite");
  chol_ = llt.matrixL();
  alpha_ = llt.solve(y_);
  log_likelihood_ = log_marginal_likelihood(x_, y_, hyper_, options_.jitter, nullptr);
}

double GaussianProcess::mean(const Eigen::VectorXd& q) const {
  if (constant_) return offset_;
  double s = 0;
  for (Eigen::Index a = 0; a < x_.rows(); ++a) {
    const double r2 = ((x_.row(a).transpose() - q).array() / hyper_.length.array()).square().sum();
    s += hyper_.signal_variance * std::exp(-0.5 * r2) * alpha_[a];
  }
  return offset_ + scale_ * s;
}

double GaussianProcess::variance(const Eigen::VectorXd& q) const {
  if (constant_) return 0;
  Eigen::VectorXd k(x_.rows());
  for (Eigen::Index a = 0; a < x_.rows(); ++a) {
    const double r2 = ((x_.row(a).transpose() - q).array() / hyper_.length.array()).square().sum();
    k[a] = hyper_.signal_variance * std::exp(-0.5 * r2);
  }
  const Eigen::VectorXd v = chol_.triangularView<Eigen::Lower>().solve(k);
  return scale_ * scale_ * std::max(0.0, hyper_.signal_variance - v.squaredNorm());
}

}  // namespace dmptk
