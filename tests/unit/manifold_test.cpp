// Stage 2 in process (learn_on_manifold over a FunctionEvaluation), each
// method against a closed form of its update on a known outcome.
#include "dmptk/learn/manifold.hpp"

#include "learner_test_support.hpp"

#include <Eigen/LU>
#include <gtest/gtest.h>

#include <cmath>

using namespace dmptk;
using namespace dmptk::test;

namespace {

ManifoldResult learn(Recorder& world, const std::vector<std::string>& names,
                     const Eigen::VectorXd& low, const Eigen::VectorXd& high,
                     const Eigen::VectorXd& target, const Eigen::VectorXd& start,
                     const ManifoldOptions& options, Goal goal, long budget) {
  const Generalizer generalizer = box_generalizer(low, high);
  FunctionEvaluation evaluation = world.evaluation(names);
  Search::Options so;
  so.max_rollouts = budget;
  Search search(evaluation, target_of(names, target), std::move(goal), names, RolloutLog(), so);
  return learn_on_manifold(generalizer, box_queries(low, high), names, start, search, options);
}

}  // namespace

// Eq. (14) on an outcome that is the query shifted by b: the error e_m = t - q_m - b
// shrinks by (1 - alpha) per update, q_m = q* + (1 - alpha)^m (q_0 - q*).
TEST(Manifold, ConstLawContractsALinearOutcomeByOneMinusAlpha) {
  const Eigen::Vector2d b(0.3, -0.2), target(2.0, 1.0);
  Recorder world;
  world.outcome = [&](const Eigen::VectorXd& q) { return Eigen::VectorXd(q + b); };
  ManifoldOptions o;
  o.method = ManifoldMethod::const_rate;
  o.rate = 0.5;
  const ManifoldResult r = learn(world, {"x", "y"}, Eigen::Vector2d(0, 0), Eigen::Vector2d(4, 4),
                                 target, target, o, Goal(1e-4), 100);
  const Eigen::Vector2d q_star = target - b;
  ASSERT_GE(world.asked.size(), 5u);
  for (std::size_t m = 0; m < world.asked.size(); ++m) {
    const Eigen::Vector2d expected =
        q_star + std::pow(0.5, static_cast<double>(m)) * (target - q_star);
    EXPECT_NEAR((world.asked[m] - expected).norm(), 0, 1e-12) << "roll-out " << m + 1;
  }
  // |e_m| = 0.5^m |b| <= 1e-4 first at m = 12.
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.rollouts, 13);
  EXPECT_EQ(r.updates, 12);
  EXPECT_NEAR(r.error, std::pow(0.5, 12) * b.norm(), 1e-12);
  EXPECT_NEAR((r.query - world.asked.back()).norm(), 0, 0);
}

// Eqs. (10)-(12) in 1-D, below the optimum of an outcome q + b: the error is
// q* - q, the reward exp(-(q* - q)), so the central difference over q +- h is
// r(q) sinh(h) / h exactly, and the step error / |grad error| lands at
// q_1 = q_0 + alpha e_0 h / sinh(h).
TEST(Manifold, FiniteDifferencesOfTheRewardGiveTheClosedFormFirstStep) {
  const double b = 0.5, target = 2.0, q0 = 1.0;
  Recorder world;
  world.outcome = [&](const Eigen::VectorXd& q) { return Eigen::VectorXd::Constant(1, q[0] + b); };
  ManifoldOptions o;
  o.method = ManifoldMethod::fd;
  o.rate = 1;
  o.perturbation = 0.02;
  const Eigen::VectorXd low = Eigen::VectorXd::Constant(1, 0),
                        high = Eigen::VectorXd::Constant(1, 4);
  const ManifoldResult r = learn(world, {"x"}, low, high, Eigen::VectorXd::Constant(1, target),
                                 Eigen::VectorXd::Constant(1, q0), o, Goal(1e-3), 4);
  const double h = 0.02 * 4, e0 = target - b - q0;
  ASSERT_EQ(world.asked.size(), 4u);
  EXPECT_DOUBLE_EQ(world.asked[0][0], q0);
  EXPECT_DOUBLE_EQ(world.asked[1][0], q0 + h);  // the probes
  EXPECT_DOUBLE_EQ(world.asked[2][0], q0 - h);
  EXPECT_NEAR(world.asked[3][0], q0 + e0 * h / std::sinh(h), 1e-9);
  EXPECT_EQ(r.updates, 1);
  EXPECT_NEAR(r.error, e0 * (1 - h / std::sinh(h)), 1e-9);  // 0.5 * 1.07e-3 left
}

// The secant method in 1-D on an outcome a q + b: J_0 = 1 (query and target
// coincide) gives q_1 = q_0 + (t - y_0); Broyden's update then makes J_1 = a
// exactly, so q_2 = q* and the error is zero at roll-out 3.
TEST(Manifold, SecantIsExactOnALinearOutcomeAfterOneBroydenUpdate) {
  const double a = 1.6, b = -0.3, target = 2.0;
  Recorder world;
  world.outcome = [&](const Eigen::VectorXd& q) {
    return Eigen::VectorXd::Constant(1, a * q[0] + b);
  };
  const Eigen::VectorXd low = Eigen::VectorXd::Constant(1, 0),
                        high = Eigen::VectorXd::Constant(1, 4);
  const ManifoldResult r =
      learn(world, {"x"}, low, high, Eigen::VectorXd::Constant(1, target),
            Eigen::VectorXd::Constant(1, target), ManifoldOptions{}, Goal(1e-12), 10);
  ASSERT_EQ(world.asked.size(), 3u);
  const double q1 = target + (target - (a * target + b));
  EXPECT_NEAR(world.asked[1][0], q1, 1e-12);
  EXPECT_NEAR(world.asked[2][0], (target - b) / a, 1e-12);
  EXPECT_TRUE(r.reached);
  EXPECT_LT(r.error, 1e-12);
}

// In n dimensions Broyden's method solves a linear system in at most 2n steps
// (Gay 1979): here 2-D, so at most 4 updates after the start.
TEST(Manifold, SecantSolvesA2DLinearOutcomeWithinFourUpdates) {
  Eigen::Matrix2d A;
  A << 1.2, 0.15, -0.1, 0.85;
  const Eigen::Vector2d b(0.1, -0.2), target(0.5, 0.3);
  Recorder world;
  world.outcome = [&](const Eigen::VectorXd& q) { return Eigen::VectorXd(A * q + b); };
  const ManifoldResult r =
      learn(world, {"x", "y"}, Eigen::Vector2d(-10, -10), Eigen::Vector2d(10, 10), target, target,
            ManifoldOptions{}, Goal(1e-9), 100);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.updates, 4);
  EXPECT_NEAR((r.query - A.inverse() * (target - b)).norm(), 0, 1e-8);
}

// A query that leaves the examples' hull is projected back onto it.
TEST(Manifold, QueriesStayInTheExamplesHull) {
  Recorder world;
  world.outcome = [&](const Eigen::VectorXd& q) {
    return Eigen::VectorXd(q - Eigen::Vector2d(3, 3));
  };
  ManifoldOptions o;
  o.method = ManifoldMethod::const_rate;
  const ManifoldResult r =
      learn(world, {"x", "y"}, Eigen::Vector2d(0, 0), Eigen::Vector2d(1, 1),
            Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(0.5, 0.5), o, Goal(1e-6), 5);
  for (const Eigen::VectorXd& q : world.asked) {
    EXPECT_GE(q.minCoeff(), -1e-12);
    EXPECT_LE(q.maxCoeff(), 1 + 1e-12);
  }
  EXPECT_FALSE(r.reached);
  EXPECT_EQ(r.rollouts, 5);
}
