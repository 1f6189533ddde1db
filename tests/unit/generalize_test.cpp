// Statistical generalization checked against per-example fits: with equal
// durations and sample grids every example's normal matrix is the same, so the
// weights G(Z, q) gives are the kernel-weighted mean of the weights dmp-fit
// gives each example alone (an independent route through fit_dmp).
#include "dmptk/generalize/generalize.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/dmp/quaternion.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dmptk;

namespace {

// A reach from 0 to `amplitude` (x) and a bump of height `bump` (z), 1 s at 200 Hz.
Trajectory reach(double amplitude, double bump, double release) {
  const int n = 201;
  Trajectory tr;
  tr.dofs = {"x", "z"};
  tr.t = Eigen::VectorXd::LinSpaced(n, 0, 1);
  tr.y.resize(n, 2);
  for (int i = 0; i < n; ++i) {
    const double u = tr.t[i];
    tr.y(i, 0) = 0.1 + amplitude * u * u * u * (10 - 15 * u + 6 * u * u);
    tr.y(i, 1) = 0.2 + 0.05 * amplitude + bump * std::pow(std::sin(M_PI * u), 2);
  }
  tr.metadata = {{"release", std::to_string(release)}};
  return tr;
}

std::vector<Example> three_examples() {
  return {{"1", Eigen::Vector2d(0, 0), reach(0.5, 0.1, 0.4)},
          {"2", Eigen::Vector2d(1, 0), reach(0.8, 0.2, 0.5)},
          {"3", Eigen::Vector2d(0, 1), reach(0.6, 0.3, 0.6)}};
}

}  // namespace

TEST(Generalize, WeightsAreTheKernelWeightedMeanOfThePerExampleFits) {
  GeneralizeOptions o;
  o.fit.constants.forcing_scale = ForcingScale::none;
  o.fit.method = FitMethod::ls;  // the joint fit is ls's, whatever the default fit method
  o.bandwidth = 0.7;
  const std::vector<Example> examples = three_examples();
  const Generalizer g(examples, o);
  const Eigen::Vector2d q(0.3, 0.4);
  const Generalized out = g.query(q);
  Eigen::MatrixXd mean = Eigen::MatrixXd::Zero(o.fit.basis, 2);
  double total = 0;
  for (const Example& e : examples) {
    const double d = (e.query - q).norm();  // both query ranges are 1: no scaling
    const double k = std::exp(-0.5 * d * d / (o.bandwidth * o.bandwidth));
    mean += k * fit_dmp(e.trajectory, o.fit).w;
    total += k;
  }
  mean /= total;
  EXPECT_LT((out.dmp.w - mean).cwiseAbs().maxCoeff(), 1e-8 * mean.cwiseAbs().maxCoeff());
  EXPECT_FALSE(out.extrapolating);
  EXPECT_NEAR(out.dmp.tau, 1.0, 1e-12);  // every example lasts 1 s
}

TEST(Generalize, AtAnExampleQueryTheGoalStartAndReleaseAreThatExamples) {
  const std::vector<Example> examples = three_examples();
  const Generalizer g(examples, GeneralizeOptions{});
  for (const Example& e : examples) {
    const Generalized out = g.query(e.query);
    const Eigen::Index last = e.trajectory.samples() - 1;
    for (int d = 0; d < 2; ++d) {
      const double range = 0.3;  // of the goals across the examples, roughly
      EXPECT_NEAR(out.dmp.y0[d], e.trajectory.y(0, d), 0.02 * range) << e.id;
      EXPECT_NEAR(out.dmp.g[d], e.trajectory.y(last, d), 0.02 * range) << e.id;
    }
    ASSERT_EQ(out.dmp.parameters.size(), 1u);
    EXPECT_EQ(out.dmp.parameters[0].first, "release");
    EXPECT_NEAR(out.dmp.parameters[0].second, std::stod(e.trajectory.metadata[0].second), 0.01)
        << e.id;
  }
}

TEST(Generalize, AQueryOutsideTheExamplesIsFlaggedAndWarned) {
  const Generalizer g(three_examples(), GeneralizeOptions{});
  const Generalized out = g.query(Eigen::Vector2d(1, 1));
  EXPECT_TRUE(out.extrapolating);
  ASSERT_FALSE(out.warnings.empty());
  EXPECT_NE(out.warnings.back().find("outside the convex hull"), std::string::npos);
  EXPECT_THROW(g.query(Eigen::Vector3d(0, 0, 0)), Error);
}

TEST(Generalize, ExamplesMustAgree) {
  std::vector<Example> examples = three_examples();
  examples[1].trajectory.dofs = {"x", "y"};
  EXPECT_THROW(Generalizer(examples, GeneralizeOptions{}), Error);
  examples = three_examples();
  examples[2].query = Eigen::Vector3d(0, 1, 2);
  EXPECT_THROW(Generalizer(examples, GeneralizeOptions{}), Error);
  GeneralizeOptions tricube;
  tricube.kernel = Kernel::tricube;
  tricube.bandwidth = 0.1;
  const Generalizer far(three_examples(), tricube);
  EXPECT_THROW(far.query(Eigen::Vector2d(0.5, 0.5)), Error);  // no example within reach
}

TEST(Generalize, NearestQueriesAreNearestFirstWithScaledDistances) {
  Eigen::MatrixXd q(5, 2);
  q << 0, 0, 10, 0, 0, 1, 5, 0.5, 10, 1;
  const Eigen::VectorXd scale = query_scale(q);  // 10 and 1
  EXPECT_EQ(scale, Eigen::Vector2d(10, 1));
  const std::vector<int> near = nearest_queries(q, scale, Eigen::Vector2d(9, 0.1), 2);
  EXPECT_EQ(near, (std::vector<int>{1, 3}));  // (10,0): 0.01+0.01; (5,0.5): 0.16+0.16
  EXPECT_EQ(nearest_queries(q, scale, Eigen::Vector2d(0, 0), 0).size(), 5u);
}

TEST(Generalize, SummariesRoundTripAndCachedHyperparametersGiveTheSameMovement) {
  const std::vector<Example> examples = three_examples();
  GeneralizeOptions o;
  std::vector<ExampleSummary> summaries, restored;
  for (const Example& e : examples) {
    summaries.push_back(summarize(e, o.fit));
    restored.push_back(summary_from_table(summary_to_table(summaries.back()), e.id, e.query));
    EXPECT_EQ(restored.back().equations.normal, summaries.back().equations.normal);
    EXPECT_EQ(restored.back().equations.rhs, summaries.back().equations.rhs);
    EXPECT_EQ(restored.back().parameters, summaries.back().parameters);
    EXPECT_EQ(restored.back().dofs, summaries.back().dofs);
  }
  const Generalizer fitted(summaries, o);
  const GpHyperparameterSet hyper = fitted.hyperparameters();
  const Generalizer cached(restored, o, &hyper);
  const Eigen::Vector2d q(0.2, 0.3);
  const Dmp a = fitted.query(q).dmp, b = cached.query(q).dmp;
  EXPECT_EQ(a.w, b.w);
  EXPECT_EQ(a.g, b.g);
  EXPECT_EQ(a.y0, b.y0);
  EXPECT_EQ(a.tau, b.tau);
}

TEST(Generalize, InitialVelocityIsGeneralizedLikeTheStart) {
  // Examples that start moving (x' (0) = v): yd0 gets a GP like y0; at an example's query
  // the movement starts at its velocity. Examples all at rest give no yd0.
  auto moving = [](double v) {
    Trajectory tr;
    tr.dofs = {"x"};
    tr.t = Eigen::VectorXd::LinSpaced(501, 0, 1);
    tr.y.resize(501, 1);
    for (int i = 0; i < 501; ++i) {
      const double t = tr.t[i];  // x(0) = 0, x'(0) = v, x(1) = 1, x'(1) = x''(1) = 0
      tr.y(i, 0) = v * t + (10 - 6 * v) * std::pow(t, 3) + (8 * v - 15) * std::pow(t, 4) +
                   (6 - 3 * v) * std::pow(t, 5);
    }
    return tr;
  };
  const std::vector<Example> examples = {{"1", Eigen::VectorXd::Constant(1, 0), moving(1)},
                                         {"2", Eigen::VectorXd::Constant(1, 1), moving(2)},
                                         {"3", Eigen::VectorXd::Constant(1, 2), moving(0)}};
  const Generalizer g(examples, GeneralizeOptions{});
  for (const Example& e : examples) {
    const Generalized out = g.query(e.query);
    ASSERT_EQ(out.dmp.yd0.size(), 1);
    const double v = e.id == "1" ? 1 : e.id == "2" ? 2 : 0;
    EXPECT_NEAR(out.dmp.yd0[0], v, 0.05) << e.id;
  }
  const Generalizer at_rest(three_examples(), GeneralizeOptions{});
  EXPECT_EQ(at_rest.query(Eigen::Vector2d(0.3, 0.4)).dmp.yd0.size(), 0);
  // The summaries keep yd0 through their table.
  const ExampleSummary s = summarize(examples[1], GeneralizeOptions{}.fit);
  ASSERT_EQ(s.yd0.size(), 1);
  const ExampleSummary back = summary_from_table(summary_to_table(s), s.id, s.query);
  EXPECT_EQ(back.yd0, s.yd0);
  EXPECT_EQ(back.equations.normal, s.equations.normal);
}

namespace {

// An example with a position x and an orientation q.hand turning from one start by `angle`
// about `axis` (minimum jerk), 1 s at 200 Hz, as the database loads it (the quaternion
// components are DOF columns until summarized); `sign` -1 writes every quaternion negated.
Trajectory turn(double amplitude, const Eigen::Vector3d& axis, double angle, double sign) {
  const int n = 201;
  Table table;
  table.columns = {"t", "x", "q.hand.w", "q.hand.x", "q.hand.y", "q.hand.z"};
  table.data.resize(n, 6);
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitX()));
  for (int i = 0; i < n; ++i) {
    const double u = i / (n - 1.0), m = u * u * u * (10 - 15 * u + 6 * u * u);
    const Eigen::Quaterniond q =
        Eigen::Quaterniond(Eigen::AngleAxisd(angle * m, axis.normalized())) * q0;
    table.data.row(i) << u, amplitude * m, sign * q.w(), sign * q.x(), sign * q.y(), sign * q.z();
  }
  return trajectory_from_table(table);
}

}  // namespace

TEST(Generalize, OrientationsBlendOnTheSphereWhateverTheSigns) {
  const Eigen::Vector3d a1(0, 0, 1), a2(0, 1, 0.2);
  GeneralizeOptions o;
  o.fit.basis = 10;
  for (double sign : {1.0, -1.0}) {
    const std::vector<Example> examples = {
        {"1", Eigen::VectorXd::Constant(1, 0), turn(0.5, a1, 1.2, 1)},
        {"2", Eigen::VectorXd::Constant(1, 1), turn(0.7, a2, 2.0, sign)}};
    const Generalizer g(examples, o);
    ASSERT_EQ(g.orientations(), std::vector<std::string>{"hand"});
    const Generalized mid = g.query(Eigen::VectorXd::Constant(1, 0.5));
    ASSERT_EQ(mid.orientations.size(), 1u);
    const OrientationDmp& d = mid.orientations[0].dmp;
    // The goal is the slerp midpoint of the examples' goals, the start their common start.
    const PoseTrajectory p1 =
        pose_trajectory_from_table(trajectory_to_table(examples[0].trajectory));
    const PoseTrajectory p2 =
        pose_trajectory_from_table(trajectory_to_table(examples[1].trajectory));
    const Eigen::Quaterniond g1 = p1.orientations[0].samples.q.back();
    Eigen::Quaterniond g2 = p2.orientations[0].samples.q.back();
    if (g1.coeffs().dot(g2.coeffs()) < 0) g2.coeffs() = -g2.coeffs();
    EXPECT_LT(orientation_distance(d.g, g1.slerp(0.5, g2)), 1e-9);
    EXPECT_LT(orientation_distance(d.q0, p1.orientations[0].samples.q.front()), 1e-12);
    EXPECT_NEAR(d.g.norm(), 1, 1e-15);
    EXPECT_NEAR(d.q0.norm(), 1, 1e-15);
    // Equal durations and sample grids: the weights are the mean of the examples' own fits.
    const OrientationFitOptions fit = orientation_options(o.fit, p1.orientations[0].samples);
    const Eigen::MatrixXd w1 = fit_orientation(p1.orientations[0].samples, fit).w;
    const Eigen::MatrixXd w2 = fit_orientation(p2.orientations[0].samples, fit).w;
    EXPECT_LT((d.w - (w1 + w2) / 2).norm(), 1e-9 * w1.norm());
    EXPECT_EQ(mid.dmp.dofs, std::vector<std::string>{"x"});
  }
}

TEST(Generalize, OrientationSummariesRoundTrip) {
  GeneralizeOptions o;
  o.fit.basis = 8;
  const std::vector<Example> examples = {
      {"1", Eigen::VectorXd::Constant(1, 0), turn(0.5, Eigen::Vector3d(1, 0, 0), 1.0, 1)},
      {"2", Eigen::VectorXd::Constant(1, 1), turn(0.6, Eigen::Vector3d(0, 1, 0), 1.5, -1)}};
  std::vector<ExampleSummary> summaries, restored;
  for (const Example& e : examples) {
    summaries.push_back(summarize(e, o.fit));
    restored.push_back(summary_from_table(summary_to_table(summaries.back()), e.id, e.query));
    ASSERT_EQ(restored.back().orientations.size(), 1u);
    EXPECT_EQ(restored.back().orientations[0].equations.normal,
              summaries.back().orientations[0].equations.normal);
    EXPECT_EQ(restored.back().orientations[0].equations.rhs,
              summaries.back().orientations[0].equations.rhs);
    EXPECT_EQ(restored.back().orientations[0].g.coeffs(),
              summaries.back().orientations[0].g.coeffs());
  }
  const Generalizer fitted(summaries, o);
  const GpHyperparameterSet hyper = fitted.hyperparameters();
  const Generalizer cached(restored, o, &hyper);
  const Eigen::VectorXd q = Eigen::VectorXd::Constant(1, 0.3);
  const Generalized a = fitted.query(q), b = cached.query(q);
  EXPECT_EQ(a.orientations[0].dmp.w, b.orientations[0].dmp.w);
  EXPECT_EQ(a.orientations[0].dmp.g.coeffs(), b.orientations[0].dmp.g.coeffs());
  // Examples must have the same orientations.
  std::vector<Example> mixed = examples;
  Trajectory& plain = mixed[1].trajectory;  // x alone: no orientation
  plain.dofs = {"x"};
  plain.y = Eigen::MatrixXd(plain.y.col(0));
  EXPECT_THROW(Generalizer(mixed, o), Error);
}
