// The dynamic ball in a cup (cup-sim --physics mujoco): a 3-D MuJoCo model in
// the spirit of dm_control's "ball_in_cup" (suite/ball_in_cup.xml): the same
// cup profile, ball radius and string anchor, the string a spatial tendon
// between a site at the ball's centre and one under the cup's bottom, limited
// to the rope length (MuJoCo XML reference, tendon/spatial: limited, range).
//
// dm_control's cup is a planar outline of five capsules; here the outline is
// swept around the cup's vertical axis: `segments` capsules per ring for the
// walls (0 to -wall_depth at radius rim_half_width), the slanted lower walls
// (to bottom_half_width at -bottom_depth) and the bottom's spokes, capsule
// radius wall_radius. The gaps between neighbouring capsules (3.6 mm at the
// rim with 16 segments) are far smaller than the ball. The ball is a free
// sphere. Masses from the geometry at `density` (1000 kg/m^3, MuJoCo's default,
// which dm_control keeps): ball 65.4 g. The only contacts, the ball with each
// capsule, are listed as <contact><pair> (collision="predefined"): MuJoCo then
// skips its broad phase, a third of a step's time (bench/README.md).
//
// The cup hangs on two slide joints (x, z) driven by force-limited motors; a
// controller tracks the commanded rim centre with the cup's own mass:
//   f = m_cup (a_cmd + Kp e + Kd e') (+ m_cup g on z),  Kp = w^2, Kd = 2 w,
// clipped at +-force_limit. The command is the cubic Hermite interpolant of the
// samples with smoothed derivatives (as the dynamic throw's, dynamic_throw.hpp);
// after the last sample it holds still. The string's pull is not fed forward:
// it shows as tracking error, which the outcome reports.
#pragma once

#include "dmptk/core/trajectory.hpp"
#include "dmptk/world/cup.hpp"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace dmptk {

struct MujocoCupWorld {
  CupWorld cup;       // profile, anchor, ball radius, rope, gravity (restitution and step unused)
  int segments = 16;  // capsules per ring around the axis
  double density = 1000;                 // kg/m^3 of cup and ball
  double force_limit = 30;               // N, each motor
  double bandwidth = 60;                 // w, rad/s, of the critically damped tracking
  double timestep = 5e-4;                // s, MuJoCo's (Euler) step and the control period
  double string_time_constant = 0.004;   // s: solreflimit of the tendon's limit
  double contact_time_constant = 0.004;  // s: solref of the ball's contacts with the cup
  double rest_speed = 0.5;   // m/s: caught = inside and slower than this relative to the cup
  double initial_angle = 0;  // rad: the taut string's start angle from the vertical (x-z plane)
};

struct MujocoCupOutcome {
  CupOutcome outcome;         // caught, miss, closest, time as in the kinematic world
  double tracking_error = 0;  // largest distance of the cup's rim centre from the command, m
  double force_limited = 0;   // fraction of steps with a motor at its force limit
  double stretch = 0;         // largest string length beyond the rope, m (the soft limit)
  double end_speed = 0;       // the ball's speed relative to the cup at the end, m/s
};

struct MujocoCupSample {
  double t = 0;
  Eigen::Vector3d cup = Eigen::Vector3d::Zero(), ball = Eigen::Vector3d::Zero();
  Eigen::Vector3d ball_velocity = Eigen::Vector3d::Zero();
};

// The model's MJCF text: bodies "cup" (joints "cup_x", "cup_z", motors "x",
// "z") and "ball" (free joint "ball"), sites "anchor" and "ball", tendon
// "string". Throws Error (usage) on a non-positive rope, radius, density, force
// limit, time constant or timestep, or fewer than 6 segments. With `picture`, the
// same bodies, joints and geoms for a renderer (pictures.hpp): coloured (cup
// blue, ball red), no collisions, a light and a checkered backdrop at y = 1,
// and no tendon (a picture draws the string itself, straight, as it is here).
std::string cup_mjcf(const MujocoCupWorld& world, bool picture = false);

class MujocoCup {
 public:
  // Throws as cup_mjcf does, or when MuJoCo rejects the model.
  explicit MujocoCup(const MujocoCupWorld& world);
  ~MujocoCup();
  MujocoCup(MujocoCup&&) noexcept;
  MujocoCup& operator=(MujocoCup&&) noexcept;

  const MujocoCupWorld& world() const;
  double cup_mass() const;   // kg, as MuJoCo computed it from the geoms
  double ball_mass() const;  // kg

  // The ball starts at rest on the taut string (at initial_angle), the cup at
  // the first sample. t, x, z: the commanded rim centre. `trace` gets every
  // `trace_every`-th step. Throws Error when the trajectory is shorter than a
  // step or the simulation diverges.
  MujocoCupOutcome simulate(const Eigen::VectorXd& t, const Eigen::VectorXd& x,
                            const Eigen::VectorXd& z, std::vector<MujocoCupSample>* trace = nullptr,
                            int trace_every = 10);

 private:
  struct State;
  std::unique_ptr<State> s_;
};

// The dynamic world's demonstration swings, a family with one parameter, the
// stroke time T: the cup draws back by `back` in back_time, then strokes
// forward by back + forward and up by lift in T (both minimum-jerk), and holds
// until duration. A slower stroke throws the ball lower (short), a faster one
// higher and farther (long). The family is not linear in T, so the mean of two
// swings is no member of it, and the demonstrations (T = 0.38 s and 0.25 s,
// chosen from a sweep of T to miss on either side with both strings) were not
// placed around the catch: where it lies between them is measured (cup-sim(1)).
struct CupStroke {
  double stroke_time = 0.3;                                                         // T, s
  double back = 0.19, back_time = 0.25, forward = 0.2, lift = 0.3, duration = 1.6;  // m and s
  double sample_dt = 0.002;                                                         // s
};
inline constexpr double cup_stroke_short = 0.38;  // T (s) of the dynamic demonstration too short
inline constexpr double cup_stroke_long = 0.25;   // and of the one too long
// Columns t, x, z.
Trajectory cup_stroke(const CupStroke& stroke);

}  // namespace dmptk
