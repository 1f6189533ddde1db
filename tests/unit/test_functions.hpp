// The standard test functions of optimisation, shared by the learners' tests.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace dmptk::test {

inline double sphere(const Eigen::VectorXd& x) { return x.squaredNorm(); }

// sum_i 100 (x_{i+1} - x_i^2)^2 + (1 - x_i)^2: minimum 0 at (1, ..., 1).
inline double rosenbrock(const Eigen::VectorXd& x) {
  double f = 0;
  for (Eigen::Index i = 0; i + 1 < x.size(); ++i)
    f += 100 * std::pow(x[i + 1] - x[i] * x[i], 2) + std::pow(1 - x[i], 2);
  return f;
}

}  // namespace dmptk::test
