// The Gaussian process against independent computations: a finite-difference
// gradient, the posterior mean and likelihood by explicit inverses and
// determinants (LU, not the Cholesky factor the code uses), and the noise of
// a function with known noise.
#include "dmptk/generalize/gp.hpp"
#include "dmptk/core/rng.hpp"

#include <gtest/gtest.h>

#include <Eigen/LU>

#include <cmath>

using namespace dmptk;

namespace {

// Explicit formulas of Rasmussen and Williams (eqs. 2.25, 2.30), by LU.
Eigen::MatrixXd explicit_k(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b,
                           const GpHyperparameters& h) {
  Eigen::MatrixXd k(a.rows(), b.rows());
  for (Eigen::Index i = 0; i < a.rows(); ++i)
    for (Eigen::Index j = 0; j < b.rows(); ++j) {
      double r2 = 0;
      for (Eigen::Index d = 0; d < a.cols(); ++d)
        r2 += std::pow((a(i, d) - b(j, d)) / h.length[d], 2);
      k(i, j) = h.signal_variance * std::exp(-r2 / 2);
    }
  return k;
}

double explicit_log_likelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                               const GpHyperparameters& h, double jitter) {
  Eigen::MatrixXd k = explicit_k(x, x, h);
  k.diagonal().array() += h.noise_variance + jitter * h.signal_variance;
  const Eigen::FullPivLU<Eigen::MatrixXd> lu(k);
  // log|K| from the LU factors' diagonal (the determinant itself underflows for 200 samples).
  const double log_det = lu.matrixLU().diagonal().cwiseAbs().array().log().sum();
  return -0.5 * y.dot(lu.inverse() * y) - 0.5 * log_det - 0.5 * y.size() * std::log(2 * M_PI);
}

struct Noisy {
  Eigen::MatrixXd x;
  Eigen::VectorXd y;
};

Noisy noisy_sine(int n, double noise, std::uint64_t seed) {
  Rng rng(seed);
  Noisy d{Eigen::MatrixXd(n, 1), Eigen::VectorXd(n)};
  for (int i = 0; i < n; ++i) {
    d.x(i, 0) = 10.0 * i / (n - 1);
    d.y[i] = std::sin(d.x(i, 0)) + 0.5 + noise * rng.normal();
  }
  return d;
}

}  // namespace

TEST(Gp, GradientMatchesFiniteDifferences) {
  const Noisy d = noisy_sine(15, 0.1, 3);
  Eigen::MatrixXd x2(15, 2);
  x2.col(0) = d.x.col(0);
  x2.col(1) = d.x.col(0).array().cos();
  GpHyperparameters h;
  h.length = Eigen::Vector2d(1.3, 0.7);
  h.signal_variance = 0.8;
  h.noise_variance = 0.05;
  Eigen::VectorXd g;
  GaussianProcess::log_marginal_likelihood(x2, d.y, h, 1e-8, &g);
  const double e = 1e-6;
  for (int i = 0; i < 4; ++i) {
    auto shifted = [&](double s) {
      GpHyperparameters k = h;
      if (i < 2) k.length[i] *= std::exp(s);
      if (i == 2) k.signal_variance *= std::exp(s);
      if (i == 3) k.noise_variance *= std::exp(s);
      return GaussianProcess::log_marginal_likelihood(x2, d.y, k, 1e-8, nullptr);
    };
    EXPECT_NEAR(g[i], (shifted(e) - shifted(-e)) / (2 * e), 1e-5 * std::max(1.0, std::abs(g[i])))
        << "parameter " << i;
  }
  EXPECT_NEAR(GaussianProcess::log_marginal_likelihood(x2, d.y, h, 1e-8, nullptr),
              explicit_log_likelihood(x2, d.y, h, 1e-8), 1e-9);
}

TEST(Gp, FitsTheKnownNoiseAndPredictsTheExplicitPosteriorMean) {
  const double noise = 0.1;
  const Noisy d = noisy_sine(120, noise, 17);
  GpOptions o;
  o.prior = false;  // the plain maximum of the marginal likelihood
  const GaussianProcess gp(d.x, d.y, o);
  ASSERT_TRUE(gp.converged()) << gp.message();
  // Noise variance in the original units: the standardised one times the targets' variance.
  const double scale2 = (d.y.array() - d.y.mean()).square().sum() / (d.y.size() - 1);
  const double fitted_noise = gp.hyperparameters().noise_variance * scale2;
  EXPECT_NEAR(std::sqrt(fitted_noise), noise, 0.02);  // 120 samples: ~7 % standard error of a sigma
  // A maximum: the explicit likelihood is lower at each hyperparameter moved by 10 %.
  const Eigen::VectorXd ys = (d.y.array() - d.y.mean()) / std::sqrt(scale2);
  const GpHyperparameters& h = gp.hyperparameters();
  const double best = explicit_log_likelihood(d.x, ys, h, 1e-8);
  for (int i = 0; i < 3; ++i)
    for (double f : {0.9, 1.1}) {
      GpHyperparameters k = h;
      if (i == 0) k.length[0] *= f;
      if (i == 1) k.signal_variance *= f;
      if (i == 2) k.noise_variance *= f;
      EXPECT_LT(explicit_log_likelihood(d.x, ys, k, 1e-8), best) << "parameter " << i << " x" << f;
    }
  // Posterior mean (eq. 2.25) by an explicit inverse, at points between the samples.
  Eigen::MatrixXd k = explicit_k(d.x, d.x, h);
  k.diagonal().array() += h.noise_variance + 1e-8 * h.signal_variance;
  const Eigen::VectorXd weights = k.fullPivLu().inverse() * ys;
  for (double q : {0.37, 2.5, 5.01, 9.9}) {
    Eigen::MatrixXd at(1, 1);
    at(0, 0) = q;
    const double expected =
        d.y.mean() + std::sqrt(scale2) * (explicit_k(at, d.x, h) * weights)(0, 0);
    EXPECT_NEAR(gp.mean(Eigen::VectorXd::Constant(1, q)), expected, 1e-9);
    EXPECT_NEAR(gp.mean(Eigen::VectorXd::Constant(1, q)), std::sin(q) + 0.5,
                0.06);  // and near the truth
  }
}

TEST(Gp, ConstantTargetsGiveTheirValueAndFourExamplesInterpolate) {
  Eigen::MatrixXd x(4, 2);
  x << 2.0, 0, 1.5, 0.5, 3.5, 0, 3.3, 0.5;
  const GaussianProcess constant(x, Eigen::VectorXd::Constant(4, 0.5), GpOptions{});
  EXPECT_EQ(constant.mean(Eigen::Vector2d(2.5, 0.2)), 0.5);
  const Eigen::Vector4d y(1.0, 0.8, 2.1, 1.9);
  const GaussianProcess gp(x, y, GpOptions{});
  EXPECT_TRUE(gp.converged()) << gp.message();
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(gp.mean(x.row(i).transpose()), y[i], 0.02 * 1.3);
}
