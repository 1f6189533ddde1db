// What the in-process tests of the learners share: a small database of
// examples to generalize over, and a run over a function evaluation.
#pragma once

#include "dmptk/generalize/generalize.hpp"
#include "dmptk/learn/evaluation.hpp"
#include "dmptk/learn/search.hpp"

#include <Eigen/Core>

#include <cmath>
#include <string>
#include <vector>

namespace dmptk::test {

// A 1-DOF reach (min-jerk from 0 to `amplitude`, 1 s at 100 Hz).
inline Trajectory reach(double amplitude) {
  const int n = 101;
  Trajectory tr;
  tr.dofs = {"x"};
  tr.t = Eigen::VectorXd::LinSpaced(n, 0, 1);
  tr.y.resize(n, 1);
  for (int i = 0; i < n; ++i) {
    const double u = tr.t[i];
    tr.y(i, 0) = amplitude * u * u * u * (10 - 15 * u + 6 * u * u);
  }
  return tr;
}

// Examples at the corners of a box of queries (1-D: its two ends; 2-D: four corners).
inline Generalizer box_generalizer(const Eigen::VectorXd& low, const Eigen::VectorXd& high) {
  std::vector<Example> examples;
  if (low.size() == 1) {
    examples = {{"1", low, reach(0.5)}, {"2", high, reach(1.0)}};
  } else {
    examples = {{"1", Eigen::Vector2d(low[0], low[1]), reach(0.5)},
                {"2", Eigen::Vector2d(high[0], low[1]), reach(0.7)},
                {"3", Eigen::Vector2d(low[0], high[1]), reach(0.9)},
                {"4", Eigen::Vector2d(high[0], high[1]), reach(1.1)}};
  }
  GeneralizeOptions options;
  options.fit.basis = 5;
  return Generalizer(examples, options);
}

inline Eigen::MatrixXd box_queries(const Eigen::VectorXd& low, const Eigen::VectorXd& high) {
  if (low.size() == 1) return (Eigen::MatrixXd(2, 1) << low[0], high[0]).finished();
  return (Eigen::MatrixXd(4, 2) << low[0], low[1], high[0], low[1], low[0], high[1], high[0],
          high[1])
      .finished();
}

// An evaluation that records every parameter vector it was asked to execute.
struct Recorder {
  std::vector<Eigen::VectorXd> asked;
  std::function<Eigen::VectorXd(const Eigen::VectorXd&)> outcome;
  FunctionEvaluation evaluation(std::vector<std::string> columns) {
    return FunctionEvaluation(std::move(columns), [this](const Eigen::VectorXd& p) {
      asked.push_back(p);
      return outcome(p);
    });
  }
};

inline Target target_of(const std::vector<std::string>& columns, const Eigen::VectorXd& values) {
  std::vector<std::pair<std::string, double>> pairs;
  for (std::size_t i = 0; i < columns.size(); ++i)
    pairs.emplace_back(columns[i], values[static_cast<Eigen::Index>(i)]);
  return Target::from(pairs);
}

}  // namespace dmptk::test
