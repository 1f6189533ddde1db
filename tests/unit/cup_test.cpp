#include "dmptk/world/cup.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace dmptk;
using Eigen::Vector2d;

namespace {
double energy(const BallState& b, double g) { return 0.5 * b.v.squaredNorm() + g * b.p.y(); }
}  // namespace

TEST(Cup, TautSwingConservesEnergyAndTheStringLength) {
  // The cup held still; the ball released at rest 60 degrees out on the taut string:
  // a pendulum, no contacts for 2 s.
  CupWorld w;
  const Vector2d cup(0, 1), anchor = cup + Vector2d(0, -w.anchor_depth);
  const double a = 60 * M_PI / 180;
  BallState b{anchor + w.rope * Vector2d(std::sin(a), -std::cos(a)), Vector2d::Zero()};
  const double e0 = energy(b, w.gravity);
  double worst_length = 0, worst_energy = 0, lowest = b.p.y();
  for (int i = 0; i < static_cast<int>(2.0 / w.step); ++i) {
    b = cup_step(b, cup, Vector2d::Zero(), w);
    worst_length = std::max(worst_length, (b.p - anchor).norm() - w.rope);
    worst_energy = std::max(worst_energy, std::abs(energy(b, w.gravity) - e0));
    lowest = std::min(lowest, b.p.y());
  }
  EXPECT_LE(worst_length, 1e-6);
  // Relative to the swing's energy above its lowest point.
  const double swing = e0 - w.gravity * (anchor.y() - w.rope);
  EXPECT_LT(worst_energy / swing, 1e-3) << worst_energy / swing;
  EXPECT_NEAR(lowest, anchor.y() - w.rope, 1e-6);  // it swings through the bottom
}

TEST(Cup, PendulumPeriodMatchesTheClosedForm) {
  // Small swings: T = 2 pi sqrt(L / g) (1 + a^2/16) to second order in the amplitude a.
  CupWorld w;
  const Vector2d anchor(0, -w.anchor_depth);
  const double a = 0.1;
  BallState b{anchor + w.rope * Vector2d(std::sin(a), -std::cos(a)), Vector2d::Zero()};
  double previous_x = b.p.x(), t = 0, first = -1, third = -1;
  int crossings = 0;
  while (t < 5 && third < 0) {
    b = cup_step(b, Vector2d::Zero(), Vector2d::Zero(), w);
    t += w.step;
    if (previous_x > 0 && b.p.x() <= 0) {
      const double at = t - w.step * b.p.x() / (b.p.x() - previous_x);
      if (++crossings == 1) first = at;
      if (crossings == 2) third = at;
    }
    previous_x = b.p.x();
  }
  const double period = 2 * M_PI * std::sqrt(w.rope / w.gravity) * (1 + a * a / 16);
  EXPECT_NEAR(third - first, period, 2e-3 * period);
}

TEST(Cup, SlackStringMeansFreeFlightAndWallsStopTheBall) {
  CupWorld w;
  // Ball above the cup, string slack: it falls freely (a parabola) ...
  BallState b{Vector2d(0, 0.2), Vector2d(0.2, 0)};  // 0.308 m from the anchor: slack
  BallState free = b;
  const long steps = std::lround(0.1 / w.step);  // 0.1 s of fall, still above the rim
  for (long i = 0; i < steps; ++i) b = cup_step(b, Vector2d::Zero(), Vector2d::Zero(), w);
  const double t = static_cast<double>(steps) * w.step;
  EXPECT_NEAR(b.p.x(), free.p.x() + 0.2 * t, 1e-9);
  EXPECT_NEAR(b.p.y(), 0.2 - 0.5 * w.gravity * t * t, 1e-9);
  // ... into the cup, where it comes to rest on the bottom.
  for (long i = 0; i < std::lround(4.0 / w.step); ++i)
    b = cup_step(b, Vector2d::Zero(), Vector2d::Zero(), w);
  EXPECT_GT(b.p.y(), -w.bottom_depth);
  EXPECT_LT(b.p.y(), -w.bottom_depth + w.wall_radius + w.ball_radius + 1e-3);
  EXPECT_LT(std::abs(b.p.x()), w.rim_half_width);
}

TEST(Cup, AStillCupMissesShortByTheHeightTheBallLacks) {
  CupWorld w;
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(11, 0, 1), x = Eigen::VectorXd::Zero(11),
                  z = Eigen::VectorXd::Ones(11);
  std::vector<CupSample> trace;
  const CupOutcome o = simulate_cup(t, x, z, w, &trace);
  EXPECT_FALSE(o.caught);
  EXPECT_NEAR(o.miss, -(w.anchor_depth + w.rope) - w.ball_radius, 1e-12);  // it hangs still
  EXPECT_NEAR(o.closest, w.anchor_depth + w.rope - 0.05, 1e-12);
  EXPECT_EQ(o.time, 1.0);
  EXPECT_EQ(trace.size(), static_cast<std::size_t>(std::lround(0.1 / w.step)));  // every 10th step
}

TEST(Cup, TheShortAndLongSwingsMissOppositeWaysAndTheirMeanCatches) {
  CupWorld w;
  CupSwing swing;
  swing.back = cup_swing_short;
  const Trajectory short_swing = cup_swing(swing);
  swing.back = cup_swing_long;
  const Trajectory long_swing = cup_swing(swing);
  std::vector<CupSample> trace;
  const CupOutcome s =
      simulate_cup(short_swing.t, short_swing.y.col(0), short_swing.y.col(1), w, &trace);
  const CupOutcome l = simulate_cup(long_swing.t, long_swing.y.col(0), long_swing.y.col(1), w);
  EXPECT_FALSE(s.caught);
  EXPECT_FALSE(l.caught);
  EXPECT_LT(s.miss, -0.05);  // beyond the rim's half width: a clear miss each way
  EXPECT_GT(l.miss, 0.05);
  // The string is never longer than the rope along the whole swing.
  for (const CupSample& c : trace)
    EXPECT_LE((c.ball - (c.cup + Vector2d(0, -w.anchor_depth))).norm(), w.rope + 1e-6);
  // The mean of the two demonstrations, sample by sample (what a learner would interpolate).
  const Eigen::MatrixXd mean = (short_swing.y + long_swing.y) / 2;
  const CupOutcome m = simulate_cup(short_swing.t, mean.col(0), mean.col(1), w);
  EXPECT_TRUE(m.caught);
  EXPECT_LT(std::abs(m.miss), w.rim_half_width);
}
