#include "dmptk/generalize/hull.hpp"

#include <Eigen/QR>

#include <algorithm>

#include <vector>

namespace dmptk {

Eigen::VectorXd nonnegative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b) {
  const Eigen::Index n = a.cols();
  Eigen::VectorXd x = Eigen::VectorXd::Zero(n);
  std::vector<bool> passive(static_cast<std::size_t>(n), false);
  const double tol =
      1e-12 * std::max(1.0, a.cwiseAbs().maxCoeff()) * std::max(1.0, b.cwiseAbs().maxCoeff());
  auto solve_passive = [&](Eigen::VectorXd& z) {
    std::vector<Eigen::Index> p;
    for (Eigen::Index j = 0; j < n; ++j)
      if (passive[static_cast<std::size_t>(j)]) p.push_back(j);
    Eigen::MatrixXd ap(a.rows(), static_cast<Eigen::Index>(p.size()));
    for (std::size_t k = 0; k < p.size(); ++k) ap.col(static_cast<Eigen::Index>(k)) = a.col(p[k]);
    const Eigen::VectorXd zp = ap.colPivHouseholderQr().solve(b);
    z = Eigen::VectorXd::Zero(n);
    for (std::size_t k = 0; k < p.size(); ++k) z[p[k]] = zp[static_cast<Eigen::Index>(k)];
  };
  for (int outer = 0; outer < 3 * n + 10; ++outer) {
    const Eigen::VectorXd w = a.transpose() * (b - a * x);
    Eigen::Index best = -1;
    for (Eigen::Index j = 0; j < n; ++j)
      if (!passive[static_cast<std::size_t>(j)] && w[j] > tol && (best < 0 || w[j] > w[best]))
        best = j;
    if (best < 0) break;
    passive[static_cast<std::size_t>(best)] = true;
    for (int inner = 0; inner < 3 * n + 10; ++inner) {
      Eigen::VectorXd z;
      solve_passive(z);
      bool feasible = true;
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && z[j] <= 0) feasible = false;
      if (feasible) {
        x = z;
        break;
      }
      // Step towards z until a passive variable reaches zero; drop those.
      double alpha = 1;
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && z[j] <= 0)
          alpha = std::min(alpha, x[j] / (x[j] - z[j]));
      x += alpha * (z - x);
      for (Eigen::Index j = 0; j < n; ++j)
        if (passive[static_cast<std::size_t>(j)] && x[j] <= tol) {
          passive[static_cast<std::size_t>(j)] = false;
          x[j] = 0;
        }
    }
  }
  return x;
}

namespace {
// Convex weights l (sum 1, l >= 0) of the hull point nearest to q.
Eigen::VectorXd hull_weights(const Eigen::MatrixXd& points, const Eigen::VectorXd& q) {
  const Eigen::Index m = points.rows(), dims = points.cols();
  // In units of the points' spread about their mean, so that the row of ones
  // (weighted, to make sum l = 1 nearly exact) and the tolerances are of order 1.
  const Eigen::RowVectorXd centre = points.colwise().mean();
  const double spread = std::max((points.rowwise() - centre).cwiseAbs().maxCoeff(), 1e-300);
  const double weight = 1e3;
  Eigen::MatrixXd a(dims + 1, m);
  a.topRows(dims) = ((points.rowwise() - centre) / spread).transpose();
  a.row(dims).setConstant(weight);
  Eigen::VectorXd b(dims + 1);
  b.head(dims) = (q - centre.transpose()) / spread;
  b[dims] = weight;
  return nonnegative_least_squares(a, b);
}
}  // namespace

Eigen::VectorXd project_to_hull(const Eigen::MatrixXd& points, const Eigen::VectorXd& q) {
  if (in_convex_hull(points, q, 1e-12 * std::max(1.0, points.cwiseAbs().maxCoeff()))) return q;
  const Eigen::VectorXd l = hull_weights(points, q);
  return points.transpose() * (l / l.sum());
}

bool in_convex_hull(const Eigen::MatrixXd& points, const Eigen::VectorXd& q, double tolerance) {
  if (points.rows() == 0) return false;
  const Eigen::VectorXd l = hull_weights(points, q);
  return (points.transpose() * (l / l.sum()) - q).norm() <= tolerance &&
         std::abs(l.sum() - 1) <= 1e-6;
}

}  // namespace dmptk
