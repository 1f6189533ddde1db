// Gaussian process regression (Rasmussen and Williams 2006, ch. 2 and 5), the
// paper's method for the goal g and the duration tau (section II, ref. [8]).
//
// Kernel: squared exponential with one length scale per query dimension,
//   k(a, b) = s_f^2 exp(-1/2 sum_i (a_i - b_i)^2 / l_i^2),
// plus noise s_n^2 (and a small jitter) on the diagonal. The targets are
// standardised (mean removed, divided by their standard deviation) before the
// fit; predictions are returned in the original units. Hyperparameters
// maximise the log marginal likelihood (eq. 5.8), optionally with a weak
// log-normal prior on each (a MAP estimate: with 4 examples the likelihood
// alone is often flat or unbounded), by Ceres' L-BFGS on their logarithms.
#pragma once

#include <Eigen/Core>

#include <string>

namespace dmptk {

struct GpHyperparameters {
  Eigen::VectorXd length;        // per query dimension
  double signal_variance = 1;    // of the standardised targets
  double noise_variance = 1e-4;  // of the standardised targets
};

struct GpOptions {
  bool optimise = true;
  bool prior =
      true;  // log-normal priors: centred on the start values, sd prior_width (natural log)
  double prior_width = 1.5;
  double jitter = 1e-8;  // added to the diagonal, times the signal variance
  int max_iterations = 200;
};

class GaussianProcess {
 public:
  // x: examples x dimensions, y: one target per example. Start values: length
  // scales the range of each dimension (1 where it is 0), signal variance 1,
  // noise variance 1e-4 (standardised units), unless `start` is given.
  GaussianProcess(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const GpOptions& options,
                  const GpHyperparameters* start = nullptr);

  double mean(const Eigen::VectorXd& query) const;
  double variance(const Eigen::VectorXd& query) const;  // of the latent function, original units

  const GpHyperparameters& hyperparameters() const { return hyper_; }
  // False when the optimiser failed or did not converge; message says how.
  bool converged() const { return converged_; }
  const std::string& message() const { return message_; }
  double log_likelihood() const {
    return log_likelihood_;
  }  // at the hyperparameters, standardised targets

  // Log marginal likelihood of standardised targets (eq. 5.8) and, if gradient
  // is given, its gradient with respect to [log l_i..., log s_f^2, log s_n^2].
  static double log_marginal_likelihood(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                        const GpHyperparameters& hyper, double jitter,
                                        Eigen::VectorXd* gradient);

 private:
  void factorise();
  Eigen::MatrixXd x_;
  Eigen::VectorXd y_;  // standardised
  double offset_ = 0, scale_ = 1;
  bool constant_ = false;  // all targets equal: the GP is their value
  GpOptions options_;
  GpHyperparameters hyper_;
  Eigen::VectorXd start_;  // log-hyperparameters of the best start's solution
  Eigen::MatrixXd chol_;   // lower Cholesky factor of K
  Eigen::VectorXd alpha_;  // K^-1 y
  bool converged_ = true;
  std::string message_;
  double log_likelihood_ = 0;
};

}  // namespace dmptk
