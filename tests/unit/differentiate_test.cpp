#include "dmptk/core/differentiate.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dmptk;

TEST(Differentiate, ExactForCubicsOnUnevenSamples) {
  const int n = 40;
  Eigen::VectorXd t(n);
  double time = 0;
  for (int i = 0; i < n; ++i) {
    t[i] = time;
    time += 0.01 + 0.004 * std::sin(1.7 * i);  // uneven spacing
  }
  Eigen::MatrixXd y(n, 2);
  for (int i = 0; i < n; ++i) {
    const double s = t[i];
    y(i, 0) = 1 - 2 * s + 3 * s * s - 4 * s * s * s;
    y(i, 1) = 0.5 * s * s;
  }
  Eigen::MatrixXd yd, ydd;
  differentiate(t, y, DifferentiatorOptions{}, yd, ydd);
  for (int i = 0; i < n; ++i) {
    const double s = t[i];
    EXPECT_NEAR(yd(i, 0), -2 + 6 * s - 12 * s * s, 1e-9);
    EXPECT_NEAR(ydd(i, 0), 6 - 24 * s, 1e-7);
    EXPECT_NEAR(yd(i, 1), s, 1e-9);
    EXPECT_NEAR(ydd(i, 1), 1, 1e-7);
  }
}

TEST(Differentiate, EvenGridFastPathAgreesWithGeneralPath) {
  const int n = 100;
  Eigen::VectorXd even = Eigen::VectorXd::LinSpaced(n, 0, 1);
  Eigen::VectorXd nudged = even;
  for (int i = 1; i < n; i += 2)
    nudged[i] += 1e-5 * (1.0 / (n - 1));  // above the 1e-6 evenness threshold
  Eigen::MatrixXd y(n, 1), y2(n, 1);
  for (int i = 0; i < n; ++i) {
    y(i, 0) = std::sin(3 * even[i]);
    y2(i, 0) = std::sin(3 * nudged[i]);
  }
  Eigen::MatrixXd a, aa, b, bb;
  differentiate(even, y, DifferentiatorOptions{}, a, aa);
  differentiate(nudged, y2, DifferentiatorOptions{}, b, bb);
  for (int i = 0; i < n; ++i) {
    // Local cubic over 7 samples: error ~ h^4 y^(5), largest in the shifted end windows.
    EXPECT_NEAR(a(i, 0), 3 * std::cos(3 * even[i]), 5e-5);
    EXPECT_NEAR(aa(i, 0), -9 * std::sin(3 * even[i]), 1e-2);  // second derivative: O(h^2)
    EXPECT_NEAR(b(i, 0), 3 * std::cos(3 * nudged[i]), 5e-5);
    EXPECT_NEAR(bb(i, 0), -9 * std::sin(3 * nudged[i]), 1e-2);
  }
}

TEST(Differentiate, TwoSamplesGiveTheSlope) {
  Eigen::VectorXd t(2);
  t << 0, 0.5;
  Eigen::MatrixXd y(2, 1);
  y << 1, 2;
  Eigen::MatrixXd yd, ydd;
  differentiate(t, y, DifferentiatorOptions{}, yd, ydd);
  EXPECT_NEAR(yd(0, 0), 2, 1e-12);
  EXPECT_NEAR(ydd(1, 0), 0, 1e-12);
}
