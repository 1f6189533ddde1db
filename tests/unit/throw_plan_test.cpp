// The shipped PA-10 model and the throw planner, checked against an
// independent forward kinematics (elementary rotations composed here, from the
// link lengths of the URDF's comment) and the closed-form parabola.
#include "dmptk/world/throw_plan.hpp"
#include "dmptk/core/error.hpp"

#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <cmath>
#include <string>

using namespace dmptk;
using Eigen::Vector3d;

namespace {

std::string pa10_path() { return DMPTK_SOURCE_DIR "/data/robots/pa10.urdf"; }

// PA-10 on its 0.5 m pedestal: S1 yaw, S2 pitch, S3 roll, 0.45 m, E1 pitch, E2
// roll, 0.48 m, W1 pitch, W2 roll, 0.07 m flange + 0.13 m to the grasp point.
Vector3d pa10_by_composition(const Eigen::VectorXd& q) {
  using Eigen::AngleAxisd;
  const Vector3d z = Vector3d::UnitZ(), y = Vector3d::UnitY();
  Eigen::Isometry3d T = Eigen::Isometry3d::Identity();
  T.translate(Vector3d(0, 0, 0.5 + 0.317));
  T.rotate(AngleAxisd(q[0], z));
  T.rotate(AngleAxisd(q[1], y));
  T.rotate(AngleAxisd(q[2], z));
  T.translate(Vector3d(0, 0, 0.45));
  T.rotate(AngleAxisd(q[3], y));
  T.rotate(AngleAxisd(q[4], z));
  T.translate(Vector3d(0, 0, 0.48));
  T.rotate(AngleAxisd(q[5], y));
  T.rotate(AngleAxisd(q[6], z));
  T.translate(Vector3d(0, 0, 0.07 + 0.13));
  return T.translation();
}

const double deg = M_PI / 180;

}  // namespace

TEST(Pa10, JointsAndLimitsAreTheDocumentedOnes) {
  const Chain chain = Chain::load(pa10_path());
  ASSERT_EQ(chain.dof(), 7);
  const char* names[] = {"s1", "s2", "s3", "e1", "e2", "w1", "w2"};
  // Choreonoid's PA10.body and NTUA's PA-10 package (pa10.urdf's comment); s2 and e1 raised.
  const double limit_deg[] = {177, 94, 174, 137, 255, 165, 255};
  const double velocity[] = {1.0, 3.5, 2.0, 3.5, 2.0, 2 * M_PI, 2 * M_PI};
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(chain.joint_names()[static_cast<std::size_t>(j)], names[j]);
    EXPECT_NEAR(chain.joint(j).upper, limit_deg[j] * deg, 1e-4) << names[j];
    EXPECT_NEAR(chain.joint(j).lower, -limit_deg[j] * deg, 1e-4) << names[j];
    EXPECT_NEAR(chain.joint(j).velocity, velocity[j], 1e-4) << names[j];
  }
}

TEST(Pa10, ForwardKinematicsMatchesAnIndependentComposition) {
  const Chain chain = Chain::load(pa10_path());
  // Straight up: 0.5 + 0.317 + 0.45 + 0.48 + 0.2 m.
  EXPECT_LT((chain.forward(Eigen::VectorXd::Zero(7)).translation() - Vector3d(0, 0, 1.947)).norm(),
            1e-12);
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd q(7);
    for (int j = 0; j < 7; ++j) q[j] = std::sin(1.7 * k + 0.9 * j) * 1.5;
    EXPECT_LT((chain.forward(q).translation() - pa10_by_composition(q)).norm(), 1e-12)
        << "sample " << k;
  }
}

TEST(ThrowPlan, HitsEachOfThePapersTargetsWithinTheJointLimits) {
  const Chain chain = Chain::load(pa10_path());
  ThrowOptions world;
  const Eigen::Vector2d targets[] = {{2.0, 0}, {1.5, 0.5}, {3.5, 0}, {3.3, 0.5}};
  for (const auto& target : targets) {
    const PlannedThrow plan = plan_throw(chain, world, target, std::nullopt, ThrowPlanOptions{});
    const Trajectory& tr = plan.trajectory;
    ASSERT_EQ(tr.dofs, (std::vector<std::string>{"s1", "s2", "e1"}));
    // Within the limits at every sample, checked here against the URDF's numbers.
    const int joint[] = {0, 1, 3};
    for (int d = 0; d < 3; ++d) {
      const ChainJoint& j = chain.joint(joint[d]);
      EXPECT_LE(tr.y.col(d).maxCoeff(), j.upper);
      EXPECT_GE(tr.y.col(d).minCoeff(), j.lower);
      EXPECT_LE(tr.yd.col(d).cwiseAbs().maxCoeff(), j.velocity);
    }
    // The release sample (the midpoint): its state by the independent kinematics,
    // the hand's velocity by central differences along q', then the parabola.
    const Eigen::Index mid = (tr.samples() - 1) / 2;
    Eigen::VectorXd q = Eigen::VectorXd::Zero(7), qd = Eigen::VectorXd::Zero(7);
    for (int d = 0; d < 3; ++d) {
      q[joint[d]] = tr.y(mid, d);
      qd[joint[d]] = tr.yd(mid, d);
    }
    const double e = 1e-6;
    const Vector3d p0 = pa10_by_composition(q);
    const Vector3d v0 =
        (pa10_by_composition(q + e * qd) - pa10_by_composition(q - e * qd)) / (2 * e);
    const double g = standard_gravity;
    const double t = (v0.z() + std::sqrt(v0.z() * v0.z() + 2 * g * p0.z())) / g;
    const Eigen::Vector2d landing = (p0 + v0 * t).head<2>();
    EXPECT_LT((landing - target).norm(), 1e-6) << target.transpose();
    EXPECT_LT((plan.outcome.release_position - p0).norm(), 1e-12);
    EXPECT_EQ(plan.outcome.limit_position, 0);
    EXPECT_EQ(plan.outcome.limit_velocity, 0);
  }
}

TEST(ThrowPlan, AnInclinationAtTheTargetIsHitToo) {
  const Chain chain = Chain::load(pa10_path());
  const PlannedThrow plan = plan_throw(chain, ThrowOptions{}, {3.5, 0}, -0.8, ThrowPlanOptions{});
  EXPECT_NEAR(plan.outcome.crossing.angle, -0.8, 1e-6);
  EXPECT_LT((plan.outcome.crossing.position.head<2>() - Eigen::Vector2d(3.5, 0)).norm(), 1e-6);
  // Its descent: tan(angle) = v_z / |v_xy| from the reported velocity.
  const Vector3d v = plan.outcome.crossing.velocity;
  EXPECT_NEAR(std::atan2(v.z(), v.head<2>().norm()), -0.8, 1e-9);
}

TEST(ThrowPlan, WithDragTheThrowIsHarderAndStillHits) {
  const Chain chain = Chain::load(pa10_path());
  ThrowOptions air;
  air.flight.drag = true;
  const PlannedThrow with_drag = plan_throw(chain, air, {3.5, 0}, std::nullopt, ThrowPlanOptions{});
  const PlannedThrow without =
      plan_throw(chain, ThrowOptions{}, {3.5, 0}, std::nullopt, ThrowPlanOptions{});
  EXPECT_LT((with_drag.outcome.crossing.position.head<2>() - Eigen::Vector2d(3.5, 0)).norm(), 1e-6);
  EXPECT_GT(with_drag.omega, without.omega);
  // The drag throw without drag goes long.
  const ThrowOutcome vacuum = simulate_throw(chain, with_drag.trajectory, ThrowOptions{});
  EXPECT_GT(vacuum.crossing.position.x(), 3.5);
}

TEST(ThrowPlan, AnUnreachableTargetIsADataError) {
  const Chain chain = Chain::load(pa10_path());
  try {
    plan_throw(chain, ThrowOptions{}, {20, 0}, std::nullopt, ThrowPlanOptions{});
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::data);
    EXPECT_NE(std::string(e.what()).find("within the joint limits"), std::string::npos) << e.what();
  }
  ThrowPlanOptions no_such;
  no_such.joints[1] = "shoulder";
  EXPECT_THROW(plan_throw(chain, ThrowOptions{}, {2, 0}, std::nullopt, no_such), Error);
}
