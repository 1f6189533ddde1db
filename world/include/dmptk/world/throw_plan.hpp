// Planning a throw that hits a target: the stand-in for the paper's manually
// generated demonstrations (section V).
//
// The family of throws: three joints move (yaw, shoulder pitch, elbow pitch;
// the rest hold the posture). Shoulder and elbow each follow a minimum-jerk
// profile, at rest at both ends, whose midpoint is the release: there the
// shoulder is at phi, the elbow at phi too (an overarm throw, arm leaning
// back), and their speeds are omega and elbow_ratio * omega, the profile's peak.
// The yaw joint turns a little (yaw_swing) about the direction. Ceres solves for (yaw, omega) so
// that the ball lands on the target, and for phi as well when an inclination angle at the target is
// asked for; joint position and velocity limits are bounds.
#pragma once

#include "dmptk/world/throwing.hpp"

#include <Eigen/Core>

#include <array>
#include <optional>
#include <string>

namespace dmptk {

struct ThrowPlanOptions {
  std::array<std::string, 3> joints{"s1", "s2", "e1"};  // yaw, shoulder pitch, elbow pitch
  double swing_time = 0.5;      // s, the movement's duration; the release is at half of it
  double release_pitch = -0.3;  // phi when no angle is asked for, rad
  double elbow_ratio = 1.0;     // elbow speed / shoulder speed
  // The yaw turns by this much during the swing (rad), centred on the release:
  // every joint moves, so a DMP with amplitude scaling (g - y0) can encode it.
  double yaw_swing = 0.1;
  double sample_dt = 0.002;  // s
  double tolerance = 1e-6;   // m (and rad for the angle): what counts as hit
};

// Throws a usage error when the options cannot give a trajectory (sizes, sampling).
void check(const ThrowPlanOptions& options);

struct PlannedThrow {
  Trajectory trajectory;  // with release metadata, exact velocity and acceleration columns
  ThrowOutcome outcome;   // simulate_throw of that trajectory
  double yaw = 0, omega = 0, phi = 0;
};

// Throws Error (data) when the target cannot be hit within the joint limits,
// with the best landing found.
PlannedThrow plan_throw(const Chain& chain, const ThrowOptions& world,
                        const Eigen::Vector2d& target, std::optional<double> angle,
                        const ThrowPlanOptions& options);

}  // namespace dmptk
