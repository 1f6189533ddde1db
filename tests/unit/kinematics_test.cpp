#include "dmptk/world/kinematics.hpp"
#include "dmptk/core/error.hpp"
#include "test_arm.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dmptk;

namespace {

using test_support::arm;
using test_support::by_hand;

std::string error_of(const std::string& xml, const std::string& tip = "") {
  try {
    Chain::from_urdf(xml, "test.urdf", tip);
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(Kinematics, ReadsTheChainAndItsLimits) {
  const Chain c = Chain::from_urdf(arm, "arm.urdf");
  EXPECT_EQ(c.base(), "base");
  EXPECT_EQ(c.tip(), "tool");
  ASSERT_EQ(c.dof(), 3);
  EXPECT_EQ(c.joint_names(), (std::vector<std::string>{"yaw", "shoulder", "elbow"}));
  EXPECT_EQ(c.index("elbow"), 2);
  EXPECT_EQ(c.index("hand"), -1);  // fixed joints are not degrees of freedom
  EXPECT_TRUE(c.joint(0).position_limited);
  EXPECT_EQ(c.joint(0).upper, 3);
  EXPECT_EQ(c.joint(1).velocity, 2);
  EXPECT_FALSE(c.joint(2).position_limited);  // continuous
}

TEST(Kinematics, ForwardKinematicsMatchesTheHandComputation) {
  const Chain c = Chain::from_urdf(arm, "arm.urdf");
  for (const Eigen::Vector3d& q : {Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(0.3, -0.7, 1.1),
                                   Eigen::Vector3d(-2, 1.5, -0.4)}) {
    const Eigen::Vector3d p = c.forward(q).translation();
    EXPECT_LT((p - by_hand(q[0], q[1], q[2])).norm(), 1e-12) << q.transpose();
  }
}

TEST(Kinematics, JacobianMatchesDifferencesOfForwardKinematics) {
  const Chain c = Chain::from_urdf(arm, "arm.urdf");
  const Eigen::Vector3d q(0.4, -0.6, 0.9);
  const auto j = c.jacobian(q);
  for (int i = 0; i < 3; ++i) {
    Eigen::Vector3d a = q, b = q;
    a[i] += 1e-6;
    b[i] -= 1e-6;
    const Eigen::Vector3d dp = (by_hand(a[0], a[1], a[2]) - by_hand(b[0], b[1], b[2])) / 2e-6;
    EXPECT_LT((j.col(i).head<3>() - dp).norm(), 1e-8) << i;
  }
  // Angular rows: the joint axes in the base frame (yaw about z; pitches about the yawed y).
  EXPECT_LT((j.col(0).tail<3>() - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
  EXPECT_LT((j.col(1).tail<3>() - Eigen::Vector3d(-std::sin(0.4), std::cos(0.4), 0)).norm(), 1e-15);
}

TEST(Kinematics, OriginRotationsAndPrismaticJoints) {
  // rpy = (0, 0, pi/2) turns the child frame: a prismatic joint along its x moves the tip along
  // base y.
  const char* slide = R"(<robot name="s"><link name="a"/><link name="b"/>
    <joint name="p" type="prismatic"><parent link="a"/><child link="b"/>
      <origin xyz="1 2 3" rpy="0 0 1.5707963267948966"/><axis xyz="1 0 0"/>
      <limit lower="0" upper="0.5" velocity="0.1" effort="1"/></joint></robot>)";
  const Chain c = Chain::from_urdf(slide, "s.urdf");
  Eigen::VectorXd q(1);
  q << 0.25;
  EXPECT_LT((c.forward(q).translation() - Eigen::Vector3d(1, 2.25, 3)).norm(), 1e-12);
  EXPECT_LT((c.jacobian(q).col(0) - (Eigen::Matrix<double, 6, 1>() << 0, 1, 0, 0, 0, 0).finished())
                .norm(),
            1e-12);
}

TEST(Kinematics, ErrorsAreOneLineAndNameTheFile) {
  EXPECT_TRUE(error_of("<robot").starts_with("test.urdf: invalid URDF: ")) << error_of("<robot");
  EXPECT_EQ(error_of("<robot").find('\n'), std::string::npos);
  EXPECT_EQ(error_of("<robot name='x'/>"),
            "test.urdf: invalid URDF: No link elements found in urdf file");
  const std::string tree = R"(<robot name="t"><link name="a"/><link name="b"/><link name="c"/>
    <joint name="j1" type="fixed"><parent link="a"/><child link="b"/></joint>
    <joint name="j2" type="revolute"><parent link="a"/><child link="c"/><axis xyz="0 0 1"/>
      <limit lower="-1" upper="1" velocity="1" effort="1"/></joint></robot>)";
  EXPECT_EQ(error_of(tree),
            "test.urdf: invalid URDF: not a serial chain: link 'a' has 2 child joints (name the "
            "tip link)");
  EXPECT_EQ(error_of(tree, "c"), "");  // a named tip picks one branch
  EXPECT_EQ(error_of(tree, "b"),
            "test.urdf: invalid URDF: no movable joints (revolute, continuous or prismatic) from "
            "'a' to 'b'");
  const std::string loop = R"(<robot name="l"><link name="a"/><link name="b"/><link name="c"/>
    <joint name="j1" type="continuous"><parent link="a"/><child link="b"/></joint>
    <joint name="j2" type="continuous"><parent link="b"/><child link="c"/></joint>
    <joint name="j3" type="continuous"><parent link="c"/><child link="b"/></joint></robot>)";
  EXPECT_TRUE(error_of(loop).starts_with("test.urdf: invalid URDF: ")) << error_of(loop);
  EXPECT_EQ(error_of("robot: {name: x}"), "test.urdf: invalid URDF: not XML");
  EXPECT_EQ(error_of(tree, "nope"), "test.urdf: invalid URDF: no link named 'nope'");
  const std::string floating = R"(<robot name="f"><link name="a"/><link name="b"/>
    <joint name="j" type="floating"><parent link="a"/><child link="b"/></joint></robot>)";
  EXPECT_EQ(
      error_of(floating),
      "test.urdf: invalid URDF: joint 'j' is neither revolute, continuous, prismatic nor fixed");
  EXPECT_THROW(Chain::load("/nonexistent.urdf"), Error);
}
