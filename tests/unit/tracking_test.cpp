#include "dmptk/world/tracking.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/rng.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace dmptk;
using Eigen::Vector3d;

namespace {

// A 3 m throw seen by a 120 Hz camera from release until just before landing,
// 5 mm Gaussian noise per axis and a fraction of gross outliers (up to 0.5 m off).
struct Seen {
  Eigen::VectorXd t;
  Eigen::MatrixXd xyz;
  Vector3d landing;
};

Seen observe(std::uint64_t seed, double outliers, double noise = 0.005) {
  Rng rng(seed);
  const Vector3d p0(0.2 + 0.1 * rng.uniform(), 0.1 * (rng.uniform() - 0.5),
                    1.1 + 0.2 * rng.uniform());
  const double angle = (30 + 20 * rng.uniform()) * M_PI / 180;
  // Speed for a landing about 3 m away (closed form of the parabola, solved for the speed).
  const double range = 3.0 - p0.x(), g = standard_gravity;
  const double speed =
      range / std::cos(angle) * std::sqrt(g / (2 * (p0.z() + range * std::tan(angle))));
  const Vector3d v0(speed * std::cos(angle), 0.05 * (rng.uniform() - 0.5), speed * std::sin(angle));
  const PlaneCrossing land = plane_crossing(p0, v0, FlightOptions{});
  Seen s;
  s.landing = land.position;
  const int frames =
      static_cast<int>(std::floor(land.time * 120 * 0.9));  // the last 10 % are not seen
  s.t.resize(frames);
  s.xyz.resize(frames, 3);
  for (int i = 0; i < frames; ++i) {
    const double t = i / 120.0;
    Vector3d p, v;
    flight_state(p0, v0, t, FlightOptions{}, p, v);
    for (int k = 0; k < 3; ++k) p[k] += noise * rng.normal();
    if (rng.uniform() < outliers)
      for (int k = 0; k < 3; ++k) p[k] += (rng.uniform() - 0.5);
    s.t[i] = 0.75 + t;  // camera clock need not start at the release
    s.xyz.row(i) = p.transpose();
  }
  return s;
}

double landing_error(const Seen& s, const TrackOptions& o) {
  const BallisticFit f = fit_ballistic(s.t, s.xyz, o);
  const PlaneCrossing c = plane_crossing(f.p0, f.v0, FlightOptions{});
  return (c.position - s.landing).head<2>().norm();
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return 0.5 * (v[(v.size() - 1) / 2] + v[v.size() / 2]);
}

}  // namespace

TEST(Tracking, ExactObservationsGiveTheExactFlight) {
  const Seen s = observe(1, 0.0, 0.0);
  for (RobustLoss loss : {RobustLoss::none, RobustLoss::huber, RobustLoss::cauchy}) {
    TrackOptions o;
    o.loss = loss;
    const BallisticFit f = fit_ballistic(s.t, s.xyz, o);
    EXPECT_EQ(f.t0, 0.75);
    EXPECT_EQ(f.inliers, s.t.size());
    EXPECT_LT(f.rms, 1e-12);
    EXPECT_LT((plane_crossing(f.p0, f.v0, FlightOptions{}).position - s.landing).norm(), 1e-9);
  }
}

TEST(Tracking, RobustFitLandsWithinACentimetreWherePlainLeastSquaresDoesNot) {
  std::vector<double> robust, cauchy, plain;
  TrackOptions huber_options, cauchy_options, ls;
  cauchy_options.loss = RobustLoss::cauchy;
  ls.loss = RobustLoss::none;
  for (std::uint64_t seed = 1; seed <= 100; ++seed) {
    const Seen s = observe(seed, 0.05);
    robust.push_back(landing_error(s, huber_options));
    cauchy.push_back(landing_error(s, cauchy_options));
    plain.push_back(landing_error(s, ls));
  }
  const double m_huber = median(robust), m_cauchy = median(cauchy), m_plain = median(plain);
  RecordProperty("median_landing_error_huber_m", std::to_string(m_huber));
  RecordProperty("median_landing_error_cauchy_m", std::to_string(m_cauchy));
  RecordProperty("median_landing_error_ls_m", std::to_string(m_plain));
  std::printf(
      "median landing error over 100 throws: huber %.4f m, cauchy %.4f m, plain LS %.4f m\n",
      m_huber, m_cauchy, m_plain);
  EXPECT_LT(m_huber, 0.01);
  EXPECT_LT(m_cauchy, 0.01);
  EXPECT_GT(m_plain, 3 * m_huber);
}

TEST(Tracking, TooFewObservationsAreAnError) {
  Eigen::VectorXd t(2);
  t << 0, 1;
  Eigen::MatrixXd xyz = Eigen::MatrixXd::Zero(2, 3);
  EXPECT_THROW(fit_ballistic(t, xyz, TrackOptions{}), Error);
  Eigen::VectorXd same = Eigen::VectorXd::Constant(3, 0.5);
  EXPECT_THROW(fit_ballistic(same, Eigen::MatrixXd::Zero(3, 3), TrackOptions{}), Error);
}

TEST(Tracking, TheDragModelFitsAFlightWithDragExactly) {
  FlightOptions air;
  air.drag = true;
  const Vector3d p0(0.1, 0.05, 1.7), v0(4.5, 0.3, 2.4);
  const int n = 100;
  Eigen::VectorXd t(n);
  Eigen::MatrixXd xyz(n, 3);
  for (int i = 0; i < n; ++i) {
    t[i] = 0.3 + i / 120.0;
    Vector3d p, v;
    flight_state(p0, v0, t[i] - 0.3, air, p, v);
    xyz.row(i) = p.transpose();
  }
  TrackOptions o;
  o.drag = true;
  const BallisticFit fit = fit_ballistic(t, xyz, o);
  EXPECT_LT((fit.p0 - p0).norm(), 1e-6);
  EXPECT_LT((fit.v0 - v0).norm(), 1e-5);
  EXPECT_EQ(fit.inliers, n);
  // Without the drag model the same observations are fitted worse, by millimetres.
  const BallisticFit vacuum = fit_ballistic(t, xyz, TrackOptions{});
  EXPECT_GT(vacuum.rms, 1e-3);
  EXPECT_LT(fit.rms, 1e-6);
}
