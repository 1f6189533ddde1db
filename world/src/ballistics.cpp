#include "dmptk/world/ballistics.hpp"

#include "dmptk/core/error.hpp"

#include <cmath>
#include <numbers>

namespace dmptk {

double Ball::drag_constant() const {
  const double area = std::numbers::pi * diameter * diameter / 4;
  return air_density * drag_coefficient * area / (2 * mass);
}

namespace {

using Vec = Eigen::Vector3d;

struct State {
  Vec p, v;
};

// One classical RK4 step of the drag model.
State rk4(const State& s, double h, double g, double k) {
  auto accel = [&](const Vec& v) -> Vec { return Vec(0, 0, -g) - k * v.norm() * v; };
  const Vec a1 = accel(s.v);
  const Vec v2 = s.v + 0.5 * h * a1, a2 = accel(v2);
  const Vec v3 = s.v + 0.5 * h * a2, a3 = accel(v3);
  const Vec v4 = s.v + h * a3, a4 = accel(v4);
  return {s.p + h / 6 * (s.v + 2 * v2 + 2 * v3 + v4), s.v + h / 6 * (a1 + 2 * a2 + 2 * a3 + a4)};
}

PlaneCrossing at(const Vec& p, const Vec& v, double t) {
  PlaneCrossing c;
  c.found = true;
  c.time = t;
  c.position = p;
  c.velocity = v;
  c.angle = std::atan2(v.z(), std::hypot(v.x(), v.y()));
  return c;
}

}  // namespace

void flight_state(const Vec& p0, const Vec& v0, double t, const FlightOptions& o, Vec& p, Vec& v) {
  const double g = o.gravity;
  if (!o.drag) {
    p = p0 + v0 * t + Vec(0, 0, -0.5 * g * t * t);
    v = v0 + Vec(0, 0, -g * t);
    return;
  }
  const double k = o.ball.drag_constant();
  State s{p0, v0};
  const auto steps = static_cast<long>(std::floor(t / o.step));
  for (long i = 0; i < steps; ++i) s = rk4(s, o.step, g, k);
  if (!s.p.allFinite() || !s.v.allFinite())
    throw_data("",
               "the flight with drag is not finite (the drag is too strong for the integration "
               "step; see " +
                   parameter("ball", "the ball") + ")");
  s = rk4(s, t - static_cast<double>(steps) * o.step, g, k);
  p = s.p;
  v = s.v;
}

PlaneCrossing plane_crossing(const Vec& p0, const Vec& v0, const FlightOptions& o) {
  const double g = o.gravity, h = o.plane_height;
  if (!o.drag) {
    // z0 + vz t - g t^2 / 2 = h, the later root, in the form without cancellation.
    const double vz = v0.z(), dz = p0.z() - h;
    const double disc = vz * vz + 2 * g * dz;
    if (disc < 0) return {};
    const double root = std::sqrt(disc);
    const double t = vz >= 0 ? (vz + root) / g : 2 * dz / (root - vz);
    if (!(t >= 0) || (t == 0 && vz >= 0) || t > o.max_time) return {};
    Vec p, v;
    flight_state(p0, v0, t, o, p, v);
    p.z() = h;  // exact by construction
    return at(p, v, t);
  }
  const double k = o.ball.drag_constant();
  State s{p0, v0};
  double t = 0;
  while (t < o.max_time) {
    const State next = rk4(s, o.step, g, k);
    if (!next.p.allFinite() || !next.v.allFinite())
      throw_data("",
                 "the flight with drag is not finite (the drag is too strong for the integration "
                 "step; see " +
                     parameter("ball", "the ball") + ")");
    if (s.p.z() >= h && next.p.z() < h && next.v.z() < 0) {
      // Newton on the step: dz/dt = v_z, each trial state from an RK4 step of its own length.
      double tau = o.step * (s.p.z() - h) / (s.p.z() - next.p.z());
      State c = rk4(s, tau, g, k);
      for (int i = 0; i < 20 && std::abs(c.p.z() - h) > 1e-13; ++i) {
        tau -= (c.p.z() - h) / c.v.z();
        c = rk4(s, tau, g, k);
      }
      c.p.z() = h;
      return at(c.p, c.v, t + tau);
    }
    s = next;
    t += o.step;
  }
  return {};
}

}  // namespace dmptk
