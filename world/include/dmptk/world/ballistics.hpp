// Flight of a thrown ball: gravity along -z, optionally quadratic air drag,
//   a = g - k |v| v,   k = rho Cd (pi d^2 / 4) / (2 m).
// Without drag the flight is the closed-form parabola; with drag it is
// integrated by classical RK4 and the plane crossing located to 1e-12 s.
#pragma once

#include <Eigen/Core>

namespace dmptk {

inline constexpr double standard_gravity = 9.80665;  // m/s^2 (CGPM 1901, exact)

// Defaults: a tennis ball (ITF rules: 56.0-59.4 g, 6.54-6.86 cm), Cd of a
// sphere below the drag crisis, dry air at 20 degrees C at sea level.
struct Ball {
  double mass = 0.058;            // kg
  double diameter = 0.066;        // m
  double drag_coefficient = 0.5;  //
  double air_density = 1.204;     // kg/m^3
  double drag_constant() const;   // k, 1/m
};

struct FlightOptions {
  bool drag = false;
  Ball ball;
  double gravity = standard_gravity;
  double plane_height = 0;  // the target plane z = plane_height
  double step =
      5e-3;  // RK4 step with drag, s (landing within 3e-12 m of a 1e-5 s step, bench/README.md)
  double max_time = 30;  // give up after this flight time, s
};

struct PlaneCrossing {
  bool found = false;  // false: the ball never comes down through the plane in max_time
  double time = 0;     // flight time from release, s
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Vector3d velocity = Eigen::Vector3d::Zero();
  // Inclination of the velocity: atan2(v_z, |v_xy|), radians, negative going down.
  double angle = 0;
};

// Where a ball released at p0 with velocity v0 crosses the plane going down.
PlaneCrossing plane_crossing(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0,
                             const FlightOptions& options);

// Position and velocity t seconds after release.
void flight_state(const Eigen::Vector3d& p0, const Eigen::Vector3d& v0, double t,
                  const FlightOptions& options, Eigen::Vector3d& p, Eigen::Vector3d& v);

}  // namespace dmptk
