#include "dmptk/learn/power.hpp"

#include "dmptk/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace dmptk {

Power::Power(Eigen::VectorXd theta, Eigen::VectorXd sigma, PowerOptions options, std::uint64_t seed)
    : options_(options), mean_(std::move(theta)), sigma_(std::move(sigma)), rng_(seed) {
  if (sigma_.size() != mean_.size()) throw_usage("PoWER: theta and sigma differ in size");
  if (options_.best < 1)
    throw_usage(parameter("best", "the number of best roll-outs") + " must be at least 1");
  sigma0_ = sigma_;
  explored_.resize(mean_.size());
  step_.resize(mean_.size());
  spread_.resize(mean_.size());
  reserve(64);
}

void Power::reserve(long n) {
  if (n <= thetas_.cols()) return;
  thetas_.conservativeResize(mean_.size(), n);
  rewards_.reserve(static_cast<std::size_t>(n));
  order_.reserve(static_cast<std::size_t>(n));
}

const Eigen::VectorXd& Power::explore() {
  for (Eigen::Index i = 0; i < mean_.size(); ++i)
    explored_[i] = mean_[i] + sigma_[i] * rng_.normal();
  return explored_;
}

void Power::add(const Eigen::VectorXd& theta, double reward) {
  if (!(reward > 0) || !std::isfinite(reward))
    throw_data("PoWER",
               "a return must be positive and finite (got " + std::to_string(reward) + ")");
  const long at = kept();
  if (at == thetas_.cols()) reserve(2 * at);
  thetas_.col(at) = theta;
  rewards_.push_back(reward);
  // Descending by reward; among equal rewards the earlier roll-out first.
  const auto pos = std::upper_bound(order_.begin(), order_.end(), reward, [&](double r, int j) {
    return r > rewards_[static_cast<std::size_t>(j)];
  });
  order_.insert(pos, static_cast<int>(at));
}

void Power::update() {
  const std::size_t n = std::min(order_.size(), static_cast<std::size_t>(options_.best));
  if (n == 0) return;
  double total = 0;
  step_.setZero();
  spread_.setZero();
  for (std::size_t k = 0; k < n; ++k) {
    const int j = order_[k];
    const double r = rewards_[static_cast<std::size_t>(j)];
    total += r;
    step_.noalias() += r * (thetas_.col(j) - mean_);
    if (options_.adapt_variance) spread_.array() += r * (thetas_.col(j) - mean_).array().square();
  }
  ++updates_;
  if (options_.adapt_variance) {
    // Only from a full sample: the spread of the first few roll-outs around theta_0 says little.
    if (n == static_cast<std::size_t>(options_.best))
      for (Eigen::Index i = 0; i < sigma_.size(); ++i)
        sigma_[i] = std::clamp(std::sqrt(spread_[i] / total), options_.min_sigma * sigma0_[i],
                               options_.max_sigma * sigma0_[i]);
  } else {
    sigma_ = sigma0_ * std::pow(options_.decay, static_cast<double>(updates_));
  }
  mean_ += step_ / total;  // eq. (13)
}

}  // namespace dmptk
