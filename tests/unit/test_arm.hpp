// The small throwing arm of the kinematics and throwing tests, and its forward
// kinematics computed by hand.
#pragma once

#include <Eigen/Core>

#include <cmath>

namespace dmptk::test_support {

// A vertical planar arm (pitch joints about y) on a yaw base, with a fixed tool
// offset: the same geometry as a throwing arm, small enough to compute by hand.
inline const char* arm = R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"/><link name="l1"/><link name="l2"/><link name="l3"/><link name="tool"/>
  <joint name="yaw" type="revolute">
    <parent link="base"/><child link="l1"/><origin xyz="0 0 0.3"/><axis xyz="0 0 1"/>
    <limit lower="-3" upper="3" velocity="1.5" effort="10"/>
  </joint>
  <joint name="shoulder" type="revolute">
    <parent link="l1"/><child link="l2"/><origin xyz="0 0 0"/><axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" velocity="2" effort="10"/>
  </joint>
  <joint name="elbow" type="continuous">
    <parent link="l2"/><child link="l3"/><origin xyz="0 0 0.45"/><axis xyz="0 1 0"/>
  </joint>
  <joint name="hand" type="fixed">
    <parent link="l3"/><child link="tool"/><origin xyz="0 0 0.5" rpy="0 0 0"/>
  </joint>
</robot>)";

// Hand computation: yaw a about z, then pitch b (shoulder) and c (elbow) about the
// rotated y; links along z. Position of the tool:
//   r = 0.45 sin b + 0.5 sin(b + c),  h = 0.3 + 0.45 cos b + 0.5 cos(b + c)
//   x = r cos a, y = r sin a, z = h.
inline Eigen::Vector3d by_hand(double a, double b, double c) {
  const double r = 0.45 * std::sin(b) + 0.5 * std::sin(b + c);
  return {r * std::cos(a), r * std::sin(a), 0.3 + 0.45 * std::cos(b) + 0.5 * std::cos(b + c)};
}

}  // namespace dmptk::test_support
