// PoWER (eq. 13) and its importance sampler: the update by hand, the choice
// of the best roll-outs, determinism, and convergence on the sphere and
// Rosenbrock functions.
#include "dmptk/learn/power.hpp"
#include "dmptk/core/error.hpp"

#include "test_functions.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace dmptk {
namespace {

using test::rosenbrock;
using test::sphere;

// Runs PoWER with reward exp(-f / scale) and returns the best f seen.
template <class F>
double learn(F f, Eigen::VectorXd start, double sigma, PowerOptions options, int rollouts,
             double scale, std::uint64_t seed = 1) {
  Power power(start, Eigen::VectorXd::Constant(start.size(), sigma), options, seed);
  double best = f(start);
  power.add(start, std::max(std::exp(-best / scale), 1e-300));
  for (int i = 1; i < rollouts; ++i) {
    const Eigen::VectorXd theta = power.explore();
    const double value = f(theta);
    best = std::min(best, value);
    power.add(theta, std::max(std::exp(-value / scale), 1e-300));
    power.update();
  }
  return best;
}

TEST(Power, UpdateIsEquation13ByHand) {
  PowerOptions options;
  options.best = 2;
  Power power(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), options, 1);
  power.add(Eigen::Vector2d(1, 0), 0.5);
  power.add(Eigen::Vector2d(0, 2), 0.25);
  power.add(Eigen::Vector2d(9, 9), 0.125);  // not among the best 2: no influence
  power.update();
  // theta_1 = 0 + (0.5 (1,0) + 0.25 (0,2)) / 0.75
  EXPECT_NEAR(power.mean()[0], 0.5 / 0.75, 1e-15);
  EXPECT_NEAR(power.mean()[1], 0.5 / 0.75, 1e-15);
  // Deviations are taken from the new theta_m on the next update.
  power.update();
  EXPECT_NEAR(power.mean()[0], 0.5 / 0.75, 1e-15);
  EXPECT_EQ(power.updates(), 2);
}

TEST(Power, VarianceAdaptationIsTheWeightedSpreadClipped) {
  PowerOptions options;
  options.best = 2;
  options.adapt_variance = true;
  options.min_sigma = 0.1;
  options.max_sigma = 10;
  Power power(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), options, 1);
  power.add(Eigen::Vector2d(2, 0), 1);
  power.add(Eigen::Vector2d(-2, 0.001), 1);
  power.update();
  EXPECT_NEAR(power.sigma()[0], 2, 1e-12);    // sqrt((4 + 4) / 2)
  EXPECT_NEAR(power.sigma()[1], 0.1, 1e-12);  // clipped from 0.0007 up to 0.1 sigma_0
}

TEST(Power, DecayShrinksSigmaPerUpdate) {
  PowerOptions options;
  options.decay = 0.5;
  Power power(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 2), options, 1);
  power.add(Eigen::Vector2d(1, 1), 1);
  power.update();
  power.update();
  EXPECT_DOUBLE_EQ(power.sigma()[0], 0.25);
  EXPECT_DOUBLE_EQ(power.sigma()[1], 0.5);
}

TEST(Power, RejectsReturnsThatAreNotPositive) {
  Power power(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), PowerOptions{}, 1);
  EXPECT_THROW(power.add(Eigen::Vector2d(1, 1), 0), Error);
  EXPECT_THROW(power.add(Eigen::Vector2d(1, 1), -1), Error);
  EXPECT_THROW(power.add(Eigen::Vector2d(1, 1), std::nan("")), Error);
  PowerOptions none;
  none.best = 0;
  EXPECT_THROW(Power(Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1), none, 1), Error);
}

TEST(Power, SameSeedSameExploration) {
  Power a(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 1, 1), PowerOptions{}, 7);
  Power b(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 1, 1), PowerOptions{}, 7);
  Power c(Eigen::Vector3d(1, 2, 3), Eigen::Vector3d(1, 1, 1), PowerOptions{}, 8);
  const Eigen::VectorXd ea = a.explore(), eb = b.explore(), ec = c.explore();
  EXPECT_EQ(ea, eb);
  EXPECT_NE(ea, ec);
}

TEST(Power, ExplorationHasTheGivenSigma) {
  Power power(Eigen::Vector2d(1, -1), Eigen::Vector2d(0.5, 2), PowerOptions{}, 3);
  Eigen::Vector2d sum = Eigen::Vector2d::Zero(), squares = Eigen::Vector2d::Zero();
  const int n = 20000;
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector2d e = power.explore() - Eigen::Vector2d(1, -1);
    sum += e;
    squares += e.cwiseProduct(e);
  }
  EXPECT_NEAR(sum[0] / n, 0, 0.02);
  EXPECT_NEAR(std::sqrt(squares[0] / n), 0.5, 0.01);
  EXPECT_NEAR(std::sqrt(squares[1] / n), 2, 0.04);
}

// Reward-weighted averaging of the best roll-outs is an EM step (Kober &
// Peters 2011): on a quadratic bowl, f = 10 at the start, the mean goes to the
// optimum; with a fixed sigma it stalls at the scale of its own exploration
// (f ~ n sigma^2 / 10), with sigma decaying it keeps going.
TEST(Power, ConvergesOnTheSphere) {
  const Eigen::VectorXd start = Eigen::VectorXd::Constant(10, 1);
  PowerOptions fixed;
  PowerOptions decaying;
  decaying.decay = 0.998;
  for (std::uint64_t seed : {1, 2}) {
    const double stalled = learn(sphere, start, 0.1, fixed, 2000, 1, seed);
    EXPECT_LT(stalled, 0.05);
    EXPECT_GT(stalled, 1e-3);
    EXPECT_LT(learn(sphere, start, 0.1, decaying, 2000, 1, seed), 1e-4);
  }
}

// The banana valley from (-1, 1), f = 4, to the optimum (1, 1).
TEST(Power, ConvergesOnRosenbrock) {
  for (std::uint64_t seed : {1, 2})
    EXPECT_LT(learn(rosenbrock, Eigen::Vector2d(-1, 1), 0.1, PowerOptions{}, 5000, 1, seed), 1e-3);
}

// The variance rule with one roll-out per update shrinks sigma to the spread
// of the elite, faster than the mean moves: the clip is what keeps it alive.
TEST(Power, AdaptedSigmaStaysWithinTheClip) {
  PowerOptions options;
  options.adapt_variance = true;
  Power power(Eigen::VectorXd::Constant(10, 1), Eigen::VectorXd::Constant(10, 0.1), options, 1);
  for (int i = 0; i < 500; ++i) {
    const Eigen::VectorXd theta = power.explore();
    power.add(theta, std::exp(-sphere(theta)));
    power.update();
    ASSERT_GE(power.sigma().minCoeff(), 0.05 * 0.1 * (1 - 1e-12));
    ASSERT_LE(power.sigma().maxCoeff(), 2 * 0.1 * (1 + 1e-12));
  }
}

TEST(Power, ManyRolloutsAreKept) {
  Power power(Eigen::VectorXd::Zero(36), Eigen::VectorXd::Ones(36), PowerOptions{}, 1);
  for (int i = 0; i < 1000; ++i) {
    const Eigen::VectorXd theta = power.explore();
    power.add(theta, std::exp(-sphere(theta) / 36));
  }
  EXPECT_EQ(power.kept(), 1000);
  power.update();
  EXPECT_TRUE(power.mean().allFinite());
}

}  // namespace
}  // namespace dmptk
