// What a learner aims at: target values of some outcome columns, the error of
// an outcome against them and its reward (section V).
#pragma once

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace dmptk {

// error = sqrt(sum_c w_c (outcome_c - target_c)^2) over the target's columns c
// (weights 1 unless given); reward r = exp(-error / s) as in the paper
// (section V, s = 1), or 1 / (1 + error / s); s: reward_scale. Both are
// positive, as PoWER needs.
struct Target {
  enum class Reward { exp, inverse };
  std::vector<std::string> columns;
  Eigen::VectorXd values, weights;
  Reward reward_shape = Reward::exp;
  double reward_scale = 1;

  // From column=value pairs (weights 1); a usage error names a column given twice.
  static Target from(const std::vector<std::pair<std::string, double>>& values);
  // Sets the weights of some columns; a usage error names a weight that is
  // negative or not of a target column.
  void weigh(const std::vector<std::pair<std::string, double>>& weights);
  // Positions of the target's columns among the outcome's; a usage error names a missing one.
  std::vector<int> bind(const std::vector<std::string>& outcome_columns) const;
  double error(const Eigen::VectorXd& outcome, const std::vector<int>& bound) const;
  double reward(double error) const;
};

}  // namespace dmptk
