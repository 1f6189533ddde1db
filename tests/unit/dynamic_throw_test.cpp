#include "dmptk/world/dynamic_throw.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/world/camera.hpp"
#include "dmptk/world/outcome.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <utility>

using namespace dmptk;
using Eigen::Vector3d;

namespace {

const std::string pa10 = DMPTK_SOURCE_DIR "/data/robots/pa10.urdf";

Trajectory demonstration(int id) {
  Input in = Input::open(DMPTK_SOURCE_DIR "/data/throw-db/examples/" + std::to_string(id) + ".csv");
  return trajectory_from_table(read_one_table(in));
}

// Stiff gains and no torque limits: the robot executes the command almost exactly.
struct Stiff {
  Chain chain = Chain::load(pa10);
  DynamicWorld world{chain,
                     [] {
                       MjcfOptions o;
                       o.torque_limits = false;
                       return o;
                     }(),
                     pa10};
  DynamicThrowOptions options = [] {
    DynamicThrowOptions o;
    o.bandwidth = 300;
    return o;
  }();
};

}  // namespace

// Done-when of issue 15: with torque limits lifted and stiff gains, the dynamic
// throw lands within 1 cm of the kinematic world's landing.
TEST(DynamicThrow, StiffAndUnlimitedItLandsWhereTheKinematicThrowLands) {
  Stiff s;
  for (int id = 1; id <= 4; ++id) {
    const Trajectory tr = demonstration(id);
    const ThrowOutcome kinematic = simulate_throw(s.chain, tr, s.options.world);
    const DynamicThrowOutcome dynamic = s.world.simulate(tr, s.options);
    ASSERT_TRUE(kinematic.landed && dynamic.outcome.landed);
    const double d =
        (dynamic.outcome.crossing.position - kinematic.crossing.position).head<2>().norm();
    std::printf(
        "demonstration %d: landing difference %.3g m, release %.3g m, %.3g m/s, "
        "tracking error %.3g rad\n",
        id, d, (dynamic.outcome.release_position - kinematic.release_position).norm(),
        (dynamic.outcome.release_velocity - kinematic.release_velocity).norm(),
        dynamic.tracking_error);
    EXPECT_LT(d, 0.01) << "demonstration " << id;
    EXPECT_DOUBLE_EQ(dynamic.torque_limited, 0);
    EXPECT_DOUBLE_EQ(dynamic.outcome.release_time, kinematic.release_time);
  }
}

// Without drag the flight after the release is the parabola of the reported release
// state, p0 + v0 t - g t^2 / 2 z, and its energy is conserved.
TEST(DynamicThrow, TheFlightIsTheParabolaOfTheReleaseStateAndConservesEnergy) {
  Stiff s;
  s.options.record_flight = true;
  const DynamicThrowOutcome out = s.world.simulate(demonstration(3), s.options);
  const Vector3d p0 = out.outcome.release_position, v0 = out.outcome.release_velocity;
  const double g = s.options.world.flight.gravity;
  ASSERT_GT(out.flight.size(), 100u);
  double worst = 0, energy = 0;
  const double kinetic = 0.5 * v0.squaredNorm();  // per unit mass
  for (const FlightSample& f : out.flight) {
    const Vector3d parabola = p0 + v0 * f.t - 0.5 * g * f.t * f.t * Vector3d::UnitZ();
    worst = std::max(worst, (f.p - parabola).norm());
    const double e = 0.5 * f.v.squaredNorm() + g * f.p.z();
    energy = std::max(energy, std::abs(e - (kinetic + g * p0.z())) / kinetic);
  }
  const double T = (v0.z() + std::sqrt(v0.z() * v0.z() + 2 * g * p0.z())) / g;
  const Vector3d landing = p0 + v0 * T;
  std::printf(
      "parabola: worst %.3g m over %zu steps, landing %.3g m, energy %.3g of the "
      "kinetic energy\n",
      worst, out.flight.size(), (out.outcome.crossing.position - landing).head<2>().norm(), energy);
  EXPECT_LT(worst, 1e-3);
  EXPECT_LT((out.outcome.crossing.position - landing).head<2>().norm(), 1e-3);
  EXPECT_NEAR(out.outcome.crossing.time, T, 1e-9);
  EXPECT_LT(energy, 1e-4);
}

// With drag, the flight agrees with the kinematic world's RK4 flight (ballistics)
// from the same release state: the same drag model, integrated twice.
TEST(DynamicThrow, WithDragTheFlightAgreesWithTheBallisticsModule) {
  Stiff s;
  s.options.world.flight.drag = true;
  const DynamicThrowOutcome out = s.world.simulate(demonstration(3), s.options);
  const PlaneCrossing c = plane_crossing(out.outcome.release_position, out.outcome.release_velocity,
                                         s.options.world.flight);
  ASSERT_TRUE(c.found && out.outcome.landed);
  const double d = (out.outcome.crossing.position - c.position).norm();
  std::printf("drag: landing %.3g m from ballistics' RK4\n", d);
  EXPECT_LT(d, 1e-3);
  EXPECT_NEAR(out.outcome.crossing.time, c.time, 1e-4);
}

// The ball never leaves the hand before the release time: the weld holds it within
// a fraction of a millimetre up to that moment, and opens exactly then (also after
// a gripper delay).
TEST(DynamicThrow, TheBallStaysInTheHandUntilTheRelease) {
  const Chain chain = Chain::load(pa10);
  DynamicWorld world(chain, MjcfOptions{}, pa10);
  const Trajectory tr = demonstration(1);
  for (const double delay : {0.0, 0.0123}) {
    DynamicThrowOptions o;
    o.release_delay = delay;
    const DynamicThrowOutcome out = world.simulate(tr, o);
    EXPECT_NEAR(out.held_until, 0.25 + delay, 1e-12);
    EXPECT_NEAR(out.outcome.release_time, 0.25 + delay, 1e-12);
    EXPECT_LT(out.hold_error, 1e-3) << "delay " << delay;
    std::printf("delay %g s: hold error %.3g m\n", delay, out.hold_error);
  }
}

// With the catalogue's torque limits the demonstrations are executed with a
// tracking error that is reported; with the limits cut to a tenth the torques
// saturate and the error grows.
TEST(DynamicThrow, TorqueLimitsSaturateAndAreReported) {
  const Chain chain = Chain::load(pa10);
  DynamicWorld world(chain, MjcfOptions{}, pa10);
  for (int id = 1; id <= 4; ++id) {
    const DynamicThrowOutcome out = world.simulate(demonstration(id), DynamicThrowOptions{});
    std::printf(
        "catalogue limits, demonstration %d: tracking error %.3g rad, at a torque "
        "limit %.3g of the steps, left limits %d, lands (%.3f, %.3f)\n",
        id, out.tracking_error, out.torque_limited, out.left_limits,
        out.outcome.crossing.position.x(), out.outcome.crossing.position.y());
    EXPECT_GE(out.torque_limited, 0);
    EXPECT_LE(out.torque_limited, 1);
  }
  std::ifstream file(pa10);
  std::stringstream text;
  text << file.rdbuf();
  std::string urdf = text.str();
  for (const auto& [from, to] :
       {std::pair<std::string, std::string>{"\"232\"", "\"23.2\""}, {"\"100\"", "\"10\""}})
    for (std::size_t at; (at = urdf.find("effort=" + from)) != std::string::npos;)
      urdf.replace(at, from.size() + 7, "effort=" + to);
  const Chain weak = Chain::from_urdf(urdf, "weak.urdf");
  ASSERT_DOUBLE_EQ(weak.joint(1).effort, 23.2);
  DynamicWorld weak_world(weak, MjcfOptions{}, "weak.urdf");
  const DynamicThrowOutcome strong = world.simulate(demonstration(3), DynamicThrowOptions{});
  const DynamicThrowOutcome out = weak_world.simulate(demonstration(3), DynamicThrowOptions{});
  std::printf("a tenth of the limits: tracking error %.3g rad, at a limit %.3g of the steps\n",
              out.tracking_error, out.torque_limited);
  EXPECT_GT(out.torque_limited, strong.torque_limited);
  EXPECT_GT(out.tracking_error, 10 * strong.tracking_error);
}

// A command beyond a joint's position limit: the plant's limit stops the joint
// (a soft constraint: a little past it), and the outcome says it left its limits.
TEST(DynamicThrow, JointLimitsAreEnforcedAndReported) {
  Stiff s;  // torques unlimited: the controller pushes as hard as it likes
  Trajectory tr;
  tr.dofs = {"s2"};
  const int n = 501;
  tr.t = Eigen::VectorXd::LinSpaced(n, 0, 1);
  tr.y.resize(n, 1);
  tr.yd.resize(n, 1);
  tr.ydd.resize(n, 1);
  for (int i = 0; i < n; ++i) {  // minimum jerk from 0 to 2.1 rad (the limit is 1.6406)
    const double u = tr.t[i], u3 = u * u * u;
    tr.y(i, 0) = 2.1 * u3 * (10 - 15 * u + 6 * u * u);
    tr.yd(i, 0) = 2.1 * 30 * u * u * (1 - u) * (1 - u);
    tr.ydd(i, 0) = 2.1 * 60 * u * (1 - u) * (1 - 2 * u);
  }
  tr.metadata = {{"release", "0.5"}};
  const DynamicThrowOutcome out = s.world.simulate(tr, s.options);
  std::printf("beyond the limit: excess %.3g rad (commanded 0.459), tracking error %.3g rad\n",
              out.outcome.limit_position, out.tracking_error);
  EXPECT_TRUE(out.left_limits);
  EXPECT_GT(out.outcome.limit_position, 0);
  EXPECT_LT(out.outcome.limit_position, 0.05);
  EXPECT_GT(out.tracking_error, 0.4);  // the joint stayed near 1.64 while 2.1 was commanded
  const ThrowOutcome kinematic = simulate_throw(s.chain, tr, s.options.world);
  EXPECT_NEAR(kinematic.limit_position, 2.1 - 1.6406, 1e-9);
}

// The plant is sized for the constraint rows it can have at once (mjcf.cpp):
// with every joint held beyond its limit, friction on every joint and the ball
// in the hand, all of them are active, and none is dropped (simulate throws
// when MuJoCo runs out of rows).
TEST(DynamicThrow, EveryJointAtItsLimitWithTheBallHeldFitsTheModel) {
  Stiff s;
  Eigen::VectorXd posture(s.chain.dof());
  int limited = 0;
  for (int j = 0; j < s.chain.dof(); ++j) {
    const ChainJoint& joint = s.chain.joint(j);
    posture[j] = joint.position_limited ? joint.upper + 0.2 : 0;
    limited += joint.position_limited;
  }
  ASSERT_EQ(limited, s.chain.dof());
  Trajectory tr;
  tr.dofs = {"s2"};
  tr.t = Eigen::VectorXd::LinSpaced(101, 0, 0.2);
  tr.y = Eigen::MatrixXd::Constant(101, 1, posture[1]);
  tr.metadata = {{"release", "0.5"}};
  s.options.world.posture = posture;
  const DynamicThrowOutcome out = s.world.simulate(tr, s.options);
  EXPECT_TRUE(out.left_limits);
  EXPECT_GT(out.outcome.limit_position, 0.1);
  EXPECT_LT(out.hold_error, 1e-3);
}

TEST(DynamicThrow, TheOutcomeRowAddsThreeColumnsToTheKinematicOnes) {
  const std::vector<std::string>& columns = dynamic_outcome_columns();
  ASSERT_EQ(columns.size(), throw_outcome_columns().size() + 3);
  EXPECT_EQ(columns[15], "tracking_error");
  EXPECT_EQ(columns[16], "torque_limited");
  EXPECT_EQ(columns[17], "left_limits");
  DynamicThrowOutcome o;
  o.outcome.landed = true;
  o.outcome.crossing.found = true;
  o.outcome.crossing.position = Vector3d(1, 2, 0);
  o.tracking_error = 0.25;
  o.torque_limited = 0.5;
  o.left_limits = true;
  const std::vector<double> row = dynamic_outcome_row(o, FlightOptions{});
  ASSERT_EQ(row.size(), columns.size());
  EXPECT_EQ(row[1], 1);
  EXPECT_EQ(row[2], 2);
  EXPECT_EQ(row[15], 0.25);
  EXPECT_EQ(row[16], 0.5);
  EXPECT_EQ(row[17], 1);
}

// The camera of the dynamic world (throw-sim --physics mujoco --camera) sees the
// simulated ball: without drag and noise its frames are the parabola of the release
// state at the frame times k / rate, the same frames as the kinematic camera's
// closed form from that state; between two flight steps the Hermite interpolant of
// the recorded flight is exact on a parabola, so only rounding is left.
TEST(DynamicThrow, TheCameraSeesTheSimulatedFlightOnTheParabolaOfItsRelease) {
  Stiff s;
  s.options.record_flight = true;
  const DynamicThrowOutcome out = s.world.simulate(demonstration(2), s.options);
  ASSERT_TRUE(out.outcome.landed);
  const Vector3d p0 = out.outcome.release_position, v0 = out.outcome.release_velocity;
  const double g = s.options.world.flight.gravity, t0 = out.outcome.release_time;
  CameraOptions camera;
  camera.rate = 120;
  Rng a(7), b(7);
  const Observations seen = observe_path([&](double t) { return flight_position(out.flight, t); },
                                         t0, out.outcome.crossing.time, camera, a);
  const Observations closed =
      observe_flight(p0, v0, t0, out.outcome.crossing.time, s.options.world.flight, camera, b);
  ASSERT_GT(seen.t.size(), 50);
  ASSERT_EQ(seen.t.size(), closed.t.size());
  double worst = 0;
  for (Eigen::Index k = 0; k < seen.t.size(); ++k) {
    EXPECT_DOUBLE_EQ(seen.t[k], closed.t[k]);
    const double dt = seen.t[k] - t0;
    const Vector3d parabola = p0 + v0 * dt - 0.5 * g * dt * dt * Vector3d::UnitZ();
    worst = std::max(worst, (seen.xyz.row(k).transpose() - parabola).norm());
  }
  std::printf("camera on the simulated flight: %ld frames, worst %.3g m off the parabola\n",
              static_cast<long>(seen.t.size()), worst);
  EXPECT_LT(worst, 1e-9);
  // At the recorded steps the interpolant is the sample itself; outside, clamped.
  for (std::size_t i = 0; i < out.flight.size(); i += 37)
    EXPECT_EQ(flight_position(out.flight, out.flight[i].t), out.flight[i].p);
  EXPECT_EQ(flight_position(out.flight, -1.0), out.flight.front().p);
  EXPECT_EQ(flight_position(out.flight, 1e3), out.flight.back().p);
  EXPECT_THROW(flight_position({}, 0.0), Error);
}

// The roll-out for pictures: in the hand until the release (within the hold
// error), then on the recorded flight, ending where it crossed the plane; the
// joints are the plant's.
TEST(DynamicThrow, TheRecordedMotionHoldsThenFliesAndLands) {
  const Chain chain = Chain::load(pa10);
  DynamicWorld world(chain, MjcfOptions{}, pa10);
  DynamicThrowOptions o;
  o.record_motion = true;
  const DynamicThrowOutcome out = world.simulate(demonstration(1), o);
  ASSERT_TRUE(out.outcome.landed);
  EXPECT_TRUE(out.flight.empty());  // record_flight was not asked for
  ASSERT_GT(out.motion.size(), 100u);
  const double t_land = out.outcome.release_time + out.outcome.crossing.time;
  EXPECT_NEAR(out.motion.back().t, t_land, 1e-12);
  EXPECT_LT((out.motion.back().ball - out.outcome.crossing.position).norm(), 1e-12);
  DynamicThrowOptions both = o;
  both.record_flight = true;
  const DynamicThrowOutcome again = world.simulate(demonstration(1), both);
  ASSERT_FALSE(again.flight.empty());
  for (std::size_t i = 0; i < out.motion.size(); ++i) {
    const ThrowSample& s = out.motion[i];
    ASSERT_EQ(s.q.size(), chain.dof());
    if (i > 0) {
      EXPECT_GT(s.t, out.motion[i - 1].t);
    }
    if (s.t <= out.outcome.release_time - 1e-12) {
      const Eigen::Vector3d hand = chain.forward(s.q).translation();
      EXPECT_LT((s.ball - hand).norm(), out.hold_error + 1e-9) << s.t;
    } else if (i + 1 < out.motion.size()) {
      // On the flight: between the two recorded flight steps around it.
      const double f = s.t - out.outcome.release_time;
      std::size_t k = 1;
      while (k + 1 < again.flight.size() && again.flight[k].t < f) ++k;
      const FlightSample &a = again.flight[k - 1], &b = again.flight[k];
      const double u = (f - a.t) / (b.t - a.t);
      EXPECT_LT((s.ball - ((1 - u) * a.p + u * b.p)).norm(), 1e-9) << s.t;
    }
  }
}
