#include "dmptk/world/cup.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dmptk {

namespace {

using Vec = Eigen::Vector2d;

// Closest point of segment ab to p.
Vec closest_on_segment(const Vec& p, const Vec& a, const Vec& b) {
  const Vec ab = b - a;
  const double u = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return a + u * ab;
}

// The cup's five capsule segments in the cup frame.
std::array<std::pair<Vec, Vec>, 5> segments(const CupWorld& w) {
  const Vec lt(-w.rim_half_width, 0), lb(-w.rim_half_width, -w.wall_depth);
  const Vec rt(w.rim_half_width, 0), rb(w.rim_half_width, -w.wall_depth);
  const Vec bl(-w.bottom_half_width, -w.bottom_depth), br(w.bottom_half_width, -w.bottom_depth);
  return {{{lt, lb}, {lb, bl}, {bl, br}, {br, rb}, {rb, rt}}};
}

}  // namespace

// While the string is taut the ball moves on the circle around the anchor:
// ball = anchor + L (sin phi, -cos phi). With the anchor moving at constant
// velocity over a step (the cup is interpolated linearly), the angle obeys the
// pendulum equation L phi'' = -g sin phi, integrated by RK4; the string stays
// taut while its tension, m (L phi'^2 + g cos phi), is positive. Free flight is
// the exact parabola. The string goes taut when the free flight would stretch
// it: the ball is put on the circle and its outward relative velocity removed
// (an inelastic jerk of the string, the energy it takes is lost).
BallState cup_step(const BallState& ball, const Vec& cup, const Vec& cup_velocity,
                   const CupWorld& w) {
  const double h = w.step, g = w.gravity, L = w.rope;
  const Vec anchor_end = cup + Vec(0, -w.anchor_depth);
  const Vec anchor_start = anchor_end - h * cup_velocity;
  BallState next;
  const Vec rel = ball.p - anchor_start;
  const Vec rel_v = ball.v - cup_velocity;
  const double dist = rel.norm();
  bool taut = false;
  if (dist >= L * (1 - 1e-9)) {
    const Vec out = rel / dist;
    const Vec tangent(-out.y(), out.x());  // direction of increasing phi
    const double phi_dot = rel_v.dot(tangent) / L;
    const double cos_phi = -out.y();
    taut = rel_v.dot(out) >= -1e-12 && L * phi_dot * phi_dot + g * cos_phi > 0;
    if (taut) {
      double phi = std::atan2(out.x(), -out.y()), omega = phi_dot;
      auto accel = [&](double angle) { return -g / L * std::sin(angle); };
      const double k1p = omega, k1w = accel(phi);
      const double k2p = omega + 0.5 * h * k1w, k2w = accel(phi + 0.5 * h * k1p);
      const double k3p = omega + 0.5 * h * k2w, k3w = accel(phi + 0.5 * h * k2p);
      const double k4p = omega + h * k3w, k4w = accel(phi + h * k3p);
      phi += h / 6 * (k1p + 2 * k2p + 2 * k3p + k4p);
      omega += h / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
      const Vec dir(std::sin(phi), -std::cos(phi));
      next.p = anchor_end + L * dir;
      next.v = cup_velocity + L * omega * Vec(std::cos(phi), std::sin(phi));
    }
  }
  if (!taut) {
    next.p = ball.p + h * ball.v + Vec(0, -0.5 * g * h * h);
    next.v = ball.v + Vec(0, -g * h);
    const Vec d = next.p - anchor_end;
    const double len = d.norm();
    if (len > L) {
      const Vec out = d / len;
      next.p = anchor_end + L * out;
      const double outward = (next.v - cup_velocity).dot(out);
      if (outward > 0) next.v -= outward * out;
    }
  }
  // The walls: push out of each capsule and reflect the normal relative velocity
  // (skipped while the ball is clear of the circle around the whole cup).
  const double reach = w.wall_radius + w.ball_radius;
  const Vec middle = cup + Vec(0, -0.5 * w.bottom_depth);
  const double cup_radius = std::hypot(w.rim_half_width, 0.5 * w.bottom_depth);
  if ((next.p - middle).squaredNorm() > (cup_radius + reach) * (cup_radius + reach)) return next;
  for (const auto& [a, b] : segments(w)) {
    const Vec c = cup + closest_on_segment(next.p - cup, a, b);
    const Vec n = next.p - c;
    const double d = n.norm();
    if (d < reach && d > 0) {
      const Vec normal = n / d;
      next.p = c + normal * reach;
      const double vn = (next.v - cup_velocity).dot(normal);
      if (vn < 0) next.v -= (1 + w.restitution) * vn * normal;
    }
  }
  return next;
}

CupOutcome simulate_cup(const Eigen::VectorXd& t, const Eigen::VectorXd& x,
                        const Eigen::VectorXd& z, const CupWorld& w,
                        std::vector<CupSample>* trace) {
  const Eigen::Index n = t.size();
  if (n < 2) throw_data("", "a cup trajectory needs at least 2 samples");
  if (!(w.rope > 0 && w.step > 0 && w.ball_radius > 0))
    throw_usage("rope, step and ball radius must be positive");
  CupOutcome out;
  out.miss = std::numeric_limits<double>::quiet_NaN();
  out.closest = std::numeric_limits<double>::infinity();
  const Vec start(x[0], z[0]);
  BallState ball{start + Vec(0, -w.anchor_depth - w.rope), Vec::Zero()};
  bool crossed = false;
  double highest = -std::numeric_limits<double>::infinity();  // of the ball's centre above the rim
  double approach =
      1;  // sign of the ball's horizontal velocity (relative to the cup) at its highest
  const double steps_real = std::floor((t[n - 1] - t[0]) / w.step);
  if (!(steps_real >= 1))
    throw_data("", "the cup trajectory is shorter than one integration step (" +
                       format_number(w.step) + " s)");
  if (!(steps_real <= 1e9))
    throw_data("", "the cup trajectory would take more than 10^9 integration steps");
  const auto steps = static_cast<long>(steps_real);
  Eigen::Index k = 0;
  Vec cup = start;
  for (long i = 1; i <= steps; ++i) {
    const double now = t[0] + static_cast<double>(i) * w.step;
    while (k + 2 < n && t[k + 1] < now) ++k;
    const double u = std::clamp((now - t[k]) / (t[k + 1] - t[k]), 0.0, 1.0);
    const Vec a(x[k], z[k]), b(x[k + 1], z[k + 1]);
    const Vec cup_next = a + u * (b - a);
    const Vec cup_velocity = (b - a) / (t[k + 1] - t[k]);
    const BallState previous = ball;
    const Vec cup_before = cup;
    ball = cup_step(ball, cup_next, cup_velocity, w);
    cup = cup_next;
    out.closest = std::min(out.closest, (ball.p - (cup + Vec(0, -0.05))).norm());
    // First descent through the rim height, relative to the cup (which may be rising).
    const Vec rel_before = previous.p - cup_before, rel_now = ball.p - cup;
    const Vec rel_v = ball.v - cup_velocity;
    if (!crossed && rel_before.y() > 0 && rel_now.y() <= 0 && rel_v.y() < 0) {
      crossed = true;
      // The direction of approach, not of the crossing: a ball that bounced back
      // off the near wall is still short.
      out.miss = rel_now.x() * approach;
      out.time = now - t[0];
    }
    if (rel_now.y() > highest) {
      highest = rel_now.y();
      approach = rel_v.x() >= 0 ? 1.0 : -1.0;
    }
    if (trace && i % 10 == 0) trace->push_back({now, cup, ball.p});
  }
  const Vec rel = ball.p - cup;
  out.caught = rel.y() < 0 && rel.y() > -w.bottom_depth &&
               std::abs(rel.x()) < w.rim_half_width - w.wall_radius;
  if (!crossed) {
    // Never came down through the rim: too short by the height it lacked.
    out.miss = std::min(highest, 0.0) - w.ball_radius;
    out.time = t[n - 1] - t[0];
  }
  return out;
}

Trajectory cup_swing(const CupSwing& swing) {
  auto min_jerk = [](double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10 - 15 * u + 6 * u * u);
  };
  const auto steps = static_cast<Eigen::Index>(std::llround(swing.duration / swing.sample_dt));
  Trajectory tr;
  tr.dofs = {"x", "z"};
  tr.t.resize(steps + 1);
  tr.y.resize(steps + 1, 2);
  for (Eigen::Index i = 0; i <= steps; ++i) {
    const double t = static_cast<double>(i) * swing.sample_dt;
    const double forward = min_jerk((t - swing.back_time) / swing.forward_time);
    tr.t[i] = t;
    tr.y(i, 0) =
        -swing.back * min_jerk(t / swing.back_time) + (swing.back + swing.forward) * forward;
    tr.y(i, 1) = swing.lift * forward;
  }
  return tr;
}

}  // namespace dmptk
