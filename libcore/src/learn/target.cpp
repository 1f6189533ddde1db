#include "dmptk/learn/target.hpp"

#include "dmptk/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dmptk {

namespace {
std::string target_parameter() { return parameter("target", "the target"); }
}  // namespace

Target Target::from(const std::vector<std::pair<std::string, double>>& values) {
  Target t;
  t.values.resize(static_cast<Eigen::Index>(values.size()));
  t.weights = Eigen::VectorXd::Ones(t.values.size());
  for (std::size_t i = 0; i < values.size(); ++i) {
    for (const auto& c : t.columns)
      if (c == values[i].first) throw_usage(target_parameter() + " names column '" + c + "' twice");
    t.columns.push_back(values[i].first);
    t.values[static_cast<Eigen::Index>(i)] = values[i].second;
  }
  return t;
}

void Target::weigh(const std::vector<std::pair<std::string, double>>& given) {
  const std::string weights_parameter = parameter("weights", "the weights");
  for (const auto& [name, w] : given) {
    if (!(w >= 0))
      throw_usage(weights_parameter + ": the weight of '" + name + "' must not be negative");
    bool found = false;
    for (std::size_t i = 0; i < columns.size(); ++i)
      if (columns[i] == name) {
        weights[static_cast<Eigen::Index>(i)] = w;
        found = true;
      }
    if (!found)
      throw_usage(weights_parameter + ": '" + name + "' is not a column of " + target_parameter());
  }
}

std::vector<int> Target::bind(const std::vector<std::string>& outcome) const {
  std::vector<int> bound;
  for (const auto& c : columns) {
    int at = -1;
    for (std::size_t i = 0; i < outcome.size(); ++i)
      if (outcome[i] == c) at = static_cast<int>(i);
    if (at < 0) {
      std::string have;
      for (const auto& o : outcome) have += (have.empty() ? "" : ",") + o;
      throw_usage(target_parameter() + ": the environment's outcome has no column '" + c +
                  "' (it has " + have + ")");
    }
    bound.push_back(at);
  }
  return bound;
}

double Target::error(const Eigen::VectorXd& outcome, const std::vector<int>& bound) const {
  double sum = 0, largest = 0;
  for (std::size_t i = 0; i < bound.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double d = outcome[bound[i]] - values[k];
    sum += weights[k] * d * d;
    largest = std::max(largest, std::sqrt(weights[k]) * std::abs(d));
  }
  if (std::isfinite(sum) && (sum >= std::numeric_limits<double>::min() || sum == 0))
    return std::sqrt(sum);
  // The squares overflow (or underflow): the same norm scaled by its largest term.
  if (!std::isfinite(largest)) return largest;
  sum = 0;
  for (std::size_t i = 0; i < bound.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double d = std::sqrt(weights[k]) * (outcome[bound[i]] - values[k]) / largest;
    sum += d * d;
  }
  return largest * std::sqrt(sum);
}

double Target::reward(double e) const {
  const double x = e / reward_scale;
  return reward_shape == Reward::exp ? std::exp(-x) : 1 / (1 + x);
}

}  // namespace dmptk
