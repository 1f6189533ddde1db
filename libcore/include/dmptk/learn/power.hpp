// PoWER (Kober & Peters 2008, 2011), the paper's stage 3 (section IV), in the
// form of its equation (13) with the importance sampler:
//   theta_{m+1} = theta_m + sum_j (theta_j - theta_m) r_j / sum_j r_j      (13)
// over the `best` roll-outs j of all kept so far (sorted by return), taken
// relative to the current theta_m. Exploration theta_i = theta_m + eps_i,
// eps_i ~ N(0, diag(sigma^2)). sigma_m = sigma_0 decay^m, or, with
// adapt_variance, sigma_{m+1}^2 = sum_j (theta_j - theta_m)^2 r_j / sum_j r_j
// (Kober & Peters 2011), clipped to [min_sigma, max_sigma] sigma_0, once
// `best` roll-outs are kept.
#pragma once

#include "dmptk/core/rng.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace dmptk {

struct PowerOptions {
  int best = 10;       // roll-outs the importance sampler uses
  double decay = 1.0;  // per update
  bool adapt_variance = false;
  double min_sigma = 0.05, max_sigma = 2.0;  // clip of the adapted sigma, factors of sigma_0
};

class Power {
 public:
  Power(Eigen::VectorXd theta, Eigen::VectorXd sigma, PowerOptions options, std::uint64_t seed);

  // theta_m + eps: a reference into the learner, valid until the next call.
  const Eigen::VectorXd& explore();
  // Keeps a roll-out of parameters `theta` with return `reward` (> 0, finite).
  void add(const Eigen::VectorXd& theta, double reward);
  // Equation (13); nothing changes while no roll-out is kept. Allocation-free
  // once the store has room.
  void update();

  const Eigen::VectorXd& mean() const { return mean_; }
  const Eigen::VectorXd& sigma() const { return sigma_; }
  long updates() const { return updates_; }
  long kept() const { return static_cast<long>(order_.size()); }
  // Reserve room for n kept roll-outs (they are all kept).
  void reserve(long n);

 private:
  PowerOptions options_;
  Eigen::VectorXd mean_, sigma_, sigma0_, explored_, step_, spread_;
  Eigen::MatrixXd thetas_;       // columns: kept roll-outs' parameters
  std::vector<double> rewards_;  // per column
  std::vector<int> order_;       // columns by descending reward
  Rng rng_;
  long updates_ = 0;
};

}  // namespace dmptk
