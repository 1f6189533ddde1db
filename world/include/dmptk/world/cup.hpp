// Ball-in-a-cup (kendama) in a vertical plane: a ball on a string tied below a
// cup that follows a given trajectory.
//
// Model: the ball is a point mass with a radius under gravity. While the string
// is slack the ball flies freely (the exact parabola over each step); while it
// is taut (a unilateral distance constraint with positive tension) the ball
// swings on the circle around the anchor, its angle integrated by RK4; the
// string goes taut with an inelastic jerk. The cup's walls and bottom are
// capsules the ball bounces off with a restitution. Fixed step (cup.cpp).
//
// Geometry after the MuJoCo model "ball in cup" of DeepMind's dm_control suite
// (cup frame: x horizontal, z up, origin at the centre of the rim): walls from
// (+-0.05, 0) to (+-0.05, -0.075), bottom from there to (+-0.025, -0.1) and
// across, capsule radius 0.008 m; ball radius 0.025 m; string tied at (0, -0.108).
// The string is 0.37 m as in the paper (dm_control: 0.3 m).
#pragma once

#include "dmptk/core/trajectory.hpp"
#include "dmptk/world/ballistics.hpp"

#include <Eigen/Core>

#include <vector>

namespace dmptk {

struct CupWorld {
  double rim_half_width = 0.05;
  double wall_depth = 0.075;
  double bottom_half_width = 0.025;
  double bottom_depth = 0.1;
  double wall_radius = 0.008;
  double anchor_depth = 0.108;  // string tied at (0, -anchor_depth) in the cup frame
  double ball_radius = 0.025;
  double rope = 0.37;
  double restitution = 0.3;  // normal restitution on the cup's walls
  double gravity = standard_gravity;
  double step = 5e-4;  // s
};

struct CupOutcome {
  bool caught = false;  // the ball is inside the cup at the end
  // Signed horizontal miss the first time the ball comes down through the rim
  // height (relative to the cup): (x_ball - x_cup) times the sign of the ball's
  // horizontal velocity relative to the cup at its highest point (the direction
  // it came from, even if it bounced off a wall since), so negative = too
  // short, positive = too long. If it never rises above the rim: minus the height it lacked
  // (less the ball's radius), also negative, "too short".
  double miss = 0;
  double closest = 0;  // closest distance of the ball's centre to the cup's centre (0, -0.05), m
  double time = 0;     // time of the rim crossing (or of the end), s from the start
};

struct CupSample {
  double t;
  Eigen::Vector2d cup, ball;
};

// The ball starts hanging at rest, the string straight down. t, x, z: the cup's
// trajectory (rim centre), sampled; it is interpolated linearly between samples.
CupOutcome simulate_cup(const Eigen::VectorXd& t, const Eigen::VectorXd& x,
                        const Eigen::VectorXd& z, const CupWorld& world,
                        std::vector<CupSample>* trace = nullptr);

// The demonstration swings of the paper's Fig. 5a/5b, one family: the cup
// draws back by `back` (m, -x) in back_time, then moves forward to +forward
// and up by lift in forward_time (both minimum-jerk), and holds until
// duration. The ball swings up over the cup and falls short or long of it;
// x is linear in `back`, so the mean of two swings is the swing of the mean.
struct CupSwing {
  double back = 0.19;  // m
  double back_time = 0.25, forward = 0.2, forward_time = 0.3, lift = 0.3,
         duration = 1.6;     // s and m
  double sample_dt = 0.002;  // s
};
inline constexpr double cup_swing_short = 0.16;  // back (m) of the swing that falls short
inline constexpr double cup_swing_long = 0.22;   // and of the one that goes long
// Columns t, x, z.
Trajectory cup_swing(const CupSwing& swing);

// One free step of the ball (exposed for tests): the state after `step` seconds
// with the cup held at `cup` and moving at `cup_velocity`.
struct BallState {
  Eigen::Vector2d p, v;
};
BallState cup_step(const BallState& ball, const Eigen::Vector2d& cup,
                   const Eigen::Vector2d& cup_velocity, const CupWorld& world);

}  // namespace dmptk
