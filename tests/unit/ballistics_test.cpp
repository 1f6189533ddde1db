#include "dmptk/world/ballistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dmptk;
using Eigen::Vector3d;

TEST(Ballistics, ParabolaCrossingMatchesTheClosedForm) {
  // Released 1.2 m above the floor at 5 m/s, 40 degrees up, towards +x.
  const double g = standard_gravity, a = 40 * M_PI / 180, speed = 5, z0 = 1.2;
  const Vector3d p0(0.1, 0.2, z0), v0(speed * std::cos(a), 0, speed * std::sin(a));
  const PlaneCrossing c = plane_crossing(p0, v0, FlightOptions{});
  ASSERT_TRUE(c.found);
  const double vz = speed * std::sin(a);
  const double t = (vz + std::sqrt(vz * vz + 2 * g * z0)) / g;  // by hand
  EXPECT_NEAR(c.time, t, 1e-12);
  EXPECT_NEAR(c.position.x(), 0.1 + speed * std::cos(a) * t, 1e-12);
  EXPECT_NEAR(c.position.y(), 0.2, 1e-15);
  EXPECT_EQ(c.position.z(), 0);
  EXPECT_NEAR(c.angle, std::atan2(vz - g * t, speed * std::cos(a)), 1e-12);
  // Energy is conserved without drag.
  EXPECT_NEAR(0.5 * c.velocity.squaredNorm(), 0.5 * v0.squaredNorm() + g * z0, 1e-9);
}

TEST(Ballistics, ThrowDownwardsAndFromBelowThePlane) {
  FlightOptions o;
  const PlaneCrossing down = plane_crossing(Vector3d(0, 0, 1), Vector3d(1, 0, -30), o);
  ASSERT_TRUE(down.found);
  EXPECT_NEAR(1 - 30 * down.time - 0.5 * standard_gravity * down.time * down.time, 0, 1e-12);
  EXPECT_FALSE(
      plane_crossing(Vector3d(0, 0, -1), Vector3d(1, 0, 1), o).found);  // never reaches z = 0
  o.plane_height = -2;
  EXPECT_TRUE(plane_crossing(Vector3d(0, 0, -1), Vector3d(1, 0, 1), o).found);
}

TEST(Ballistics, DragIntegrationWithoutAirIsTheParabola) {
  FlightOptions o;
  o.drag = true;
  o.ball.air_density = 0;
  const Vector3d p0(0, 0, 1.5), v0(3.5, 1.0, 2.5);
  const PlaneCrossing c = plane_crossing(p0, v0, o);
  o.drag = false;
  const PlaneCrossing exact = plane_crossing(p0, v0, o);
  ASSERT_TRUE(c.found);
  EXPECT_LT((c.position - exact.position).norm(), 1e-9);
  EXPECT_NEAR(c.time, exact.time, 1e-9);
}

TEST(Ballistics, VerticalFallWithDragMatchesTheClosedForm) {
  // Falling from rest: v = -vt tanh(g t / vt), z = z0 - (vt^2 / g) ln cosh(g t / vt),
  // vt = sqrt(g / k); so the floor is reached at t = (vt / g) acosh(exp(z0 g / vt^2)).
  FlightOptions o;
  o.drag = true;
  const double g = o.gravity, k = o.ball.drag_constant(), vt = std::sqrt(g / k), z0 = 30;
  EXPECT_NEAR(k, 1.204 * 0.5 * M_PI * 0.066 * 0.066 / 4 / (2 * 0.058), 1e-15);
  const PlaneCrossing c = plane_crossing(Vector3d(0, 0, z0), Vector3d::Zero(), o);
  ASSERT_TRUE(c.found);
  const double t = vt / g * std::acosh(std::exp(z0 * g / (vt * vt)));
  EXPECT_NEAR(c.time, t, 1e-9);
  EXPECT_NEAR(c.velocity.z(), -vt * std::tanh(g * t / vt), 1e-9);
  EXPECT_NEAR(c.angle, -M_PI / 2, 1e-12);
  Vector3d p, v;
  flight_state(Vector3d(0, 0, z0), Vector3d::Zero(), 1.3, o, p, v);
  EXPECT_NEAR(p.z(), z0 - vt * vt / g * std::log(std::cosh(g * 1.3 / vt)), 1e-9);
}

TEST(Ballistics, DragShortensAThrow) {
  FlightOptions o;
  const Vector3d p0(0, 0, 1.0), v0(4, 0, 3);
  const double free = plane_crossing(p0, v0, o).position.x();
  o.drag = true;
  const PlaneCrossing c = plane_crossing(p0, v0, o);
  EXPECT_LT(c.position.x(), free);
  EXPECT_GT(c.position.x(), 0.9 * free);  // a few percent for a tennis ball at 5 m/s
  // Drag only removes energy.
  EXPECT_LT(0.5 * c.velocity.squaredNorm(), 0.5 * v0.squaredNorm() + o.gravity * 1.0);
}
