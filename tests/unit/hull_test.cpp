#include "dmptk/generalize/hull.hpp"
#include "dmptk/core/rng.hpp"

#include <gtest/gtest.h>

using namespace dmptk;

TEST(Hull, ThePapersQuadrilateralOfTargets) {
  Eigen::MatrixXd q(4, 2);
  q << 2.0, 0, 1.5, 0.5, 3.5, 0, 3.3, 0.5;
  EXPECT_TRUE(in_convex_hull(q, Eigen::Vector2d(2.5, 0.25), 1e-9));
  EXPECT_TRUE(in_convex_hull(q, Eigen::Vector2d(2.0, 0.0), 1e-9));  // a vertex
  EXPECT_TRUE(in_convex_hull(q, Eigen::Vector2d(2.4, 0.5), 1e-9));  // on an edge
  EXPECT_FALSE(
      in_convex_hull(q, Eigen::Vector2d(1.6, 0.1), 1e-9));  // left of the edge (2,0)-(1.5,0.5)
  EXPECT_FALSE(in_convex_hull(q, Eigen::Vector2d(2.5, -0.01), 1e-9));
  EXPECT_FALSE(in_convex_hull(q, Eigen::Vector2d(4.0, 0.2), 1e-9));
}

TEST(Hull, AgreesWithTheHalfPlanesOfASquareAndIn1D) {
  Eigen::MatrixXd square(5, 2);
  square << 0, 0, 1, 0, 1, 1, 0, 1, 0.5, 0.5;  // an interior point among the vertices
  Rng rng(3);
  for (int k = 0; k < 500; ++k) {
    const Eigen::Vector2d p(2 * rng.uniform() - 0.5, 2 * rng.uniform() - 0.5);
    const bool inside = p.x() >= 0 && p.x() <= 1 && p.y() >= 0 && p.y() <= 1;
    EXPECT_EQ(in_convex_hull(square, p, 1e-9), inside) << p.transpose();
  }
  Eigen::MatrixXd line(3, 1);
  line << 0.5, 2, 1;
  EXPECT_TRUE(in_convex_hull(line, Eigen::VectorXd::Constant(1, 1.7), 1e-9));
  EXPECT_FALSE(in_convex_hull(line, Eigen::VectorXd::Constant(1, 2.1), 1e-9));
}

TEST(Hull, NonnegativeLeastSquaresMatchesTheUnconstrainedSolutionWhenItIsPositive) {
  Eigen::MatrixXd a(4, 2);
  a << 1, 0, 0, 1, 1, 1, 2, -1;
  const Eigen::Vector2d truth(0.7, 1.3);
  const Eigen::VectorXd x = nonnegative_least_squares(a, a * truth);
  EXPECT_LT((x - truth).norm(), 1e-12);
  // With the unconstrained optimum negative in one component, that component is 0.
  const Eigen::VectorXd y = nonnegative_least_squares(a, a * Eigen::Vector2d(1.0, -0.5));
  EXPECT_EQ(y[1], 0);
  EXPECT_GT(y[0], 0);
}
