// Stage 3 in process (search_policy over a FunctionEvaluation): PoWER and
// CMA-ES against outcomes whose optimum is known in closed form.
#include "dmptk/learn/policy_search.hpp"

#include "learner_test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dmptk;
using namespace dmptk::test;

namespace {

Dmp flat_dmp(int basis) {
  Dmp d;
  d.dofs = {"x"};
  d.tau = 1;
  d.y0 = Eigen::VectorXd::Zero(1);
  d.g = Eigen::VectorXd::Constant(1, 0.5);
  d.w = Eigen::MatrixXd::Zero(basis, 1);
  d.check("");
  return d;
}

struct Outcome {
  PolicySearchResult result;
  std::vector<Eigen::VectorXd> asked;
};

// theta itself is the outcome (columns c0..c4); the target theta*: error |theta - theta*|.
Outcome learn_weights(PolicyMethod method, long budget, double precision) {
  const Dmp start = flat_dmp(5);
  const ThetaLayout layout(start, {"w"});
  std::vector<std::string> columns;
  for (int i = 0; i < 5; ++i) columns.push_back("c" + std::to_string(i));
  Eigen::VectorXd theta_star(5);
  theta_star << 0.3, -0.2, 0.1, 0.4, -0.1;
  Recorder world;
  world.outcome = [](const Eigen::VectorXd& theta) { return theta; };
  FunctionEvaluation evaluation = world.evaluation(columns);
  Search::Options so;
  so.max_rollouts = budget;
  Search search(evaluation, target_of(columns, theta_star), Goal(precision), layout.names(),
                RolloutLog(), so);
  PolicySearchOptions o;
  o.method = method;
  o.seed = 7;
  Outcome out{search_policy(start, layout, search, o), world.asked};
  // The result's error, recomputed from what was executed: the best of all.
  double best = INFINITY;
  for (const Eigen::VectorXd& theta : out.asked) best = std::min(best, (theta - theta_star).norm());
  EXPECT_NEAR(out.result.error, best, 1e-15);
  EXPECT_EQ(out.result.rollouts, static_cast<long>(out.asked.size()));
  EXPECT_EQ(out.asked.front(), layout.get(start));  // roll-out 1 is the start as given
  return out;
}

}  // namespace

TEST(PolicySearch, PowerApproachesTheKnownOptimum) {
  const Outcome o = learn_weights(PolicyMethod::power, 1500, 1e-9);
  EXPECT_FALSE(o.result.reached);
  // The start is 0.57 away; PoWER with the default sigma (0.1 of a unit scale) gets within 0.05.
  EXPECT_LT(o.result.error, 0.05);
  // The budget's last roll-out is the mean, without exploration noise: its error is reported.
  ASSERT_GE(o.result.mean_error, 0);
  EXPECT_LE(o.result.error, o.result.mean_error);
  EXPECT_EQ(static_cast<long>(o.asked.size()), 1500);
}

TEST(PolicySearch, CmaesReachesTheKnownOptimum) {
  const Outcome o = learn_weights(PolicyMethod::cmaes, 3000, 1e-4);
  EXPECT_TRUE(o.result.reached);
  EXPECT_LE(o.result.error, 1e-4);
  EXPECT_LT(o.result.rollouts, 3000);
  EXPECT_LT(o.result.mean_error, 0);  // stopped on reaching: no final evaluation of the mean
}

TEST(PolicySearch, SameSeedSameRollouts) {
  const Outcome a = learn_weights(PolicyMethod::power, 50, 1e-9);
  const Outcome b = learn_weights(PolicyMethod::power, 50, 1e-9);
  ASSERT_EQ(a.asked.size(), b.asked.size());
  for (std::size_t i = 0; i < a.asked.size(); ++i) EXPECT_EQ(a.asked[i], b.asked[i]);
}

// An evaluation of the integrated movement: its last sample. A DMP ends at its
// goal (the transformation system's fixed point, eq. 1), so learning g alone
// to put the end at x = 0.8 must move g to about 0.8.
TEST(PolicySearch, PowerLearnsTheGoalThroughTheTrajectory) {
  const Dmp start = flat_dmp(5);
  const ThetaLayout layout(start, {"g"});
  FunctionEvaluation evaluation({"end"}, [](const Table& trajectory) {
    return Eigen::VectorXd::Constant(
        1, trajectory.data(trajectory.rows() - 1, trajectory.require_column("x")));
  });
  Search::Options so;
  so.max_rollouts = 400;
  so.dt = 0.01;
  Search search(evaluation, Target::from({{"end", 0.8}}), Goal(1e-3), layout.names(), RolloutLog(),
                so);
  const PolicySearchResult r = search_policy(start, layout, search, PolicySearchOptions{});
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(evaluation.evaluations(), r.rollouts);
  EXPECT_NEAR(r.dmp.g[0], 0.8, 5e-3);
}
