// A program outside dmptk, built against the installed world library
// (dmptk::world): a ball thrown without drag lands where the closed-form
// parabola says.
#include <dmptk/world/ballistics.hpp>

#include <cmath>
#include <cstdio>

int main() {
  const Eigen::Vector3d p0(0, 0, 1.5), v0(3, 1, 2);
  const dmptk::FlightOptions flight;
  const dmptk::PlaneCrossing c = dmptk::plane_crossing(p0, v0, flight);
  const double g = flight.gravity;
  const double t = (v0.z() + std::sqrt(v0.z() * v0.z() + 2 * g * p0.z())) / g;  // z(t) = 0
  const double miss = (c.position - Eigen::Vector3d(v0.x() * t, v0.y() * t, 0)).norm();
  std::printf("lands after %.6g s, %.3g m from the parabola's landing\n", c.time, miss);
  return c.found && miss < 1e-9 ? 0 : 1;
}
