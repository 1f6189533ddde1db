// Is a query inside the convex hull of the example queries? (Extrapolation
// warnings of dmp-generalize.) q is inside when q = sum_k l_k p_k with l_k >= 0
// and sum l_k = 1: a non-negative least-squares problem (Lawson and Hanson
// 1974, ch. 23), solved here on the points with a row of ones appended.
#pragma once

#include <Eigen/Core>

namespace dmptk {

// points: one per row. tolerance: allowed distance from the hull, in the
// points' units.
bool in_convex_hull(const Eigen::MatrixXd& points, const Eigen::VectorXd& q, double tolerance);

// The point of the convex hull of `points` nearest to q (q itself when inside).
Eigen::VectorXd project_to_hull(const Eigen::MatrixXd& points, const Eigen::VectorXd& q);

// min ||A x - b|| subject to x >= 0 (Lawson-Hanson active set).
Eigen::VectorXd nonnegative_least_squares(const Eigen::MatrixXd& a, const Eigen::VectorXd& b);

}  // namespace dmptk
