#include "dmptk/learn/subspace_model.hpp"

#include "dmptk/core/error.hpp"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <algorithm>
#include <cmath>

namespace dmptk {

SubspaceModel::SubspaceModel(Eigen::VectorXd theta, Eigen::VectorXd sigma,
                             Eigen::VectorXd residual, ModelOptions options, std::uint64_t seed)
    : options_(options),
      theta0_(theta),
      sigma_(std::move(sigma)),
      theta_c_(std::move(theta)),
      r_c_(std::move(residual)),
      radius_(options.radius),
      probe_(options.probe),
      rng_(seed) {
  const auto n = theta0_.size();
  if (n < 1 || sigma_.size() != n || !(sigma_.array() > 0).all())
    throw_usage("the model: theta and sigma differ in size, or a sigma is not positive");
  if (r_c_.size() < 1 || !r_c_.allFinite())
    throw_usage("the model: the start's residual is empty or not finite");
  if (options_.directions < 1)
    throw_usage(parameter("directions", "the subspace's directions") + " must be at least 1");
  if (!(options_.probe > 0) || !(options_.radius > 0) || !std::isfinite(options_.probe) ||
      !std::isfinite(options_.radius))
    throw_usage("the model's probe and radius must be positive");
  if (!(options_.shrink > 0 && options_.shrink <= 1))
    throw_usage(parameter("shrink", "the model's shrink floor") + " must be in (0, 1]");
  if (options_.stall < 1)
    throw_usage(parameter("stall", "the model's failed steps") + " must be at least 1");
  u_c_ = Eigen::VectorXd::Zero(n);
  step_u_ = Eigen::VectorXd::Zero(n);
  us_.push_back(u_c_);
  rs_.push_back(r_c_);
  b_.resize(n, 0);
  size_ = static_cast<int>(std::min<Eigen::Index>(options_.directions, n));
  grow(size_);
  probe_all();
}

double SubspaceModel::scale() const {
  if (options_.shrink >= 1) return 1;
  const double e0 = rs_.front().norm();
  return e0 > 0 ? std::clamp(r_c_.norm() / e0, options_.shrink, 1.0) : 1.0;
}

Eigen::VectorXd SubspaceModel::to_u(const Eigen::VectorXd& theta) const {
  return (theta - theta0_).cwiseQuotient(sigma_);
}

Eigen::VectorXd SubspaceModel::to_theta(const Eigen::VectorXd& u) const {
  return theta0_ + sigma_.cwiseProduct(u);
}

void SubspaceModel::add_direction(Eigen::VectorXd v) {
  for (int pass = 0; pass < 2; ++pass) v -= b_ * (b_.transpose() * v);  // Gram-Schmidt
  b_.conservativeResize(b_.rows(), b_.cols() + 1);
  b_.col(b_.cols() - 1) = v.normalized();
}

void SubspaceModel::grow(int count) {
  const auto n = theta0_.size();
  const auto add = std::min<Eigen::Index>(count, n - b_.cols());
  for (Eigen::Index a = 0; a < add; ++a) {
    Eigen::VectorXd v(n), w(n);
    double norm = 0;
    while (!(norm > 1e-6)) {  // a draw (almost) inside B: draw again
      for (Eigen::Index i = 0; i < n; ++i) v[i] = rng_.normal();
      w = v - b_ * (b_.transpose() * v);
      norm = w.norm() / v.norm();
    }
    add_direction(std::move(v));
  }
}

void SubspaceModel::rebase() {
  // Keep what the model learned: the gradients of the residual's entries within B (the rows of
  // J, lifted to u: B J^T) and the last step taken, orthonormalized, up to size - 1 of them;
  // fill up with new random directions.
  const auto n = theta0_.size();
  if (size_ == n) {  // the whole space: nothing to choose, only to complete
    grow(size_ - static_cast<int>(b_.cols()));
    return;
  }
  Eigen::MatrixXd kept(n, j_.rows() + 1);
  kept.leftCols(j_.rows()) = b_ * j_.transpose();
  kept.col(j_.rows()) = step_u_;
  b_.resize(n, 0);
  for (Eigen::Index c = 0; c < kept.cols() && b_.cols() < size_ - 1; ++c) {
    const Eigen::VectorXd v = kept.col(c);
    if (!(v.norm() > 0)) continue;
    if ((v - b_ * (b_.transpose() * v)).norm() > 1e-9 * v.norm()) add_direction(v);
  }
  grow(size_ - static_cast<int>(b_.cols()));
}

void SubspaceModel::widen() {
  const auto n = theta0_.size();
  if (size_ == n) {  // probed again at the same centre the same basis would repeat itself
    b_.resize(n, 0);
    grow(size_);
  } else {
    size_ = static_cast<int>(std::min<Eigen::Index>(n, size_ + options_.directions));
    rebase();
  }
  radius_ = options_.radius * scale();
  probe_all();
}

void SubspaceModel::probe_all() {
  probing_ = true;
  failures_ = 0;
  proposal_.clear();
  probe_ = options_.probe * scale();
  for (Eigen::Index j = 0; j < b_.cols(); ++j)
    proposal_.push_back(to_theta(u_c_ + probe_ * b_.col(j)));
}

void SubspaceModel::propose_step() {
  // The minimum-norm (least-squares) Gauss-Newton step of the linear model r_c + J dz.
  const Eigen::VectorXd& r = a_;
  Eigen::VectorXd dz = -j_.completeOrthogonalDecomposition().solve(r);
  const double length = dz.norm();
  if (!(length > 1e-9)) {  // the model sees nothing better in the subspace: widen it
    widen();
    return;
  }
  if (length > radius_) dz = trust_step(j_, r, radius_);
  proposal_.assign(1, to_theta(u_c_ + b_ * dz));
}

Eigen::VectorXd SubspaceModel::trust_step(const Eigen::MatrixXd& j, const Eigen::VectorXd& r,
                                          double radius) {
  // The minimum of |r + J dz| over |dz| <= radius, on the boundary (the Gauss-Newton step is
  // longer): dz(l) = -J^T (J J^T + l I)^-1 r with l > 0 such that |dz(l)| = radius
  // (Levenberg-Marquardt); |dz(l)| falls with l, so bisect on log l.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(j * j.transpose());
  const Eigen::VectorXd s2 = eigen.eigenvalues().cwiseMax(0.0);
  const Eigen::VectorXd c = eigen.eigenvectors().transpose() * r;
  auto step = [&](double l) -> Eigen::VectorXd {
    return -j.transpose() * (eigen.eigenvectors() * (c.array() / (s2.array() + l)).matrix());
  };
  double low = 0, high = std::max(1.0, s2.maxCoeff());
  while (step(high).norm() > radius) high *= 4;
  for (int k = 0; k < 400 && high > low * (1 + 1e-12) && high > 1e-280; ++k) {
    const double mid = low > 0 ? std::sqrt(low * high) : high * 1e-3;
    (step(mid).norm() > radius ? low : high) = mid;
  }
  Eigen::VectorXd dz = step(high);
  return dz * std::min(1.0, radius / dz.norm());
}

Eigen::MatrixXd SubspaceModel::broyden_update(const Eigen::MatrixXd& j, const Eigen::VectorXd& dz,
                                              const Eigen::VectorXd& dr) {
  return j + (dr - j * dz) * dz.transpose() / dz.squaredNorm();
}

void SubspaceModel::fit() {
  // The local linear model r ~ a + J z over every roll-out told, z = B^T (u - u_c), weighted by
  // exp(-|u - u_c|^2 / (2 rho^2)) with rho the larger of the radius and twice the probe: a
  // least-squares fit that averages the outcome's small-scale roughness instead of
  // interpolating it. Its a replaces r_c in the step.
  const auto k = b_.cols();
  const auto count = static_cast<Eigen::Index>(us_.size());
  const double rho = std::max(radius_, 2 * probe_);
  // A roll-out of more than 3 times the centre's error is a cliff, not local, unless too few
  // are left to fit.
  Eigen::Index local = 0;
  for (const Eigen::VectorXd& r : rs_) local += r.norm() <= 3 * r_c_.norm();
  const bool all = local < k + 1;
  Eigen::MatrixXd x(count, k + 1), y(count, r_c_.size());
  for (Eigen::Index i = 0; i < count; ++i) {
    const Eigen::VectorXd d = us_[static_cast<std::size_t>(i)] - u_c_;
    double w = std::sqrt(std::exp(-0.5 * d.squaredNorm() / (rho * rho)));
    if (!all && rs_[static_cast<std::size_t>(i)].norm() > 3 * r_c_.norm()) w = 0;
    x(i, 0) = w;
    x.row(i).tail(k) = w * (b_.transpose() * d).transpose();
    y.row(i) = w * rs_[static_cast<std::size_t>(i)].transpose();
  }
  const Eigen::MatrixXd coef = x.completeOrthogonalDecomposition().solve(y);  // (k+1) x m
  a_ = coef.row(0).transpose();
  j_ = coef.bottomRows(k).transpose();
}

void SubspaceModel::move_centre(const Eigen::VectorXd& theta, const Eigen::VectorXd& residual) {
  theta_c_ = theta;
  u_c_ = to_u(theta);
  r_c_ = residual;
}

void SubspaceModel::tell(const std::vector<Eigen::VectorXd>& thetas,
                         const std::vector<Eigen::VectorXd>& residuals) {
  if (thetas.size() != residuals.size())
    throw_usage("the model: tell() needs a residual per theta");
  for (const Eigen::VectorXd& r : residuals)
    if (r.size() != r_c_.size() || !r.allFinite())
      throw_data("the model", "a residual of another size, or not finite");
  if (thetas.size() < proposal_.size()) return;  // the run is over
  ++updates_;
  for (std::size_t i = 0; i < thetas.size(); ++i) {
    us_.push_back(to_u(thetas[i]));
    rs_.push_back(residuals[i]);
  }
  if (probing_) {
    std::size_t best = thetas.size();
    double best_error = r_c_.norm();
    for (std::size_t i = 0; i < thetas.size(); ++i)
      if (residuals[i].norm() < best_error) best_error = residuals[best = i].norm();
    if (best < thetas.size()) move_centre(thetas[best], residuals[best]);
    fit();
    if (options_.broyden) a_ = r_c_;
    probing_ = false;
    propose_step();
    return;
  }
  // A step: taken when the error fell (the radius doubles when the step was at it), else the
  // radius halves; the model is fitted again either way.
  const Eigen::VectorXd dz = b_.transpose() * (to_u(thetas[0]) - u_c_);
  const double length = dz.norm();
  if (options_.broyden && length > 0) j_ = broyden_update(j_, dz, residuals[0] - r_c_);
  if (residuals[0].norm() < r_c_.norm()) {
    if (length >= 0.99 * radius_) radius_ *= 2;
    failures_ = 0;
    step_u_ = to_u(thetas[0]) - u_c_;
    move_centre(thetas[0], residuals[0]);
  } else {
    radius_ = 0.5 * std::min(radius_, length);
    if (++failures_ >= options_.stall) {
      widen();
      return;
    }
  }
  if (options_.broyden)
    a_ = r_c_;
  else
    fit();
  propose_step();
}

}  // namespace dmptk
