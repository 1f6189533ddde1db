#include "dmptk/dmp/fit.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/rng.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/dmp/integrator.hpp"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <cmath>
#include <cstdio>
#include <vector>

using namespace dmptk;

namespace {

double mj(double s) { return s * s * s * (10 - 15 * s + 6 * s * s); }

// Minimum-jerk reach with a bump, 2 DOF, starting and ending at rest.
Trajectory demo(int n = 301, double duration = 1.5, bool derivatives = false) {
  Trajectory d;
  d.dofs = {"x", "z"};
  d.t = Eigen::VectorXd::LinSpaced(n, 0.25, 0.25 + duration);  // need not start at 0
  d.y.resize(n, 2);
  d.yd.resize(derivatives ? n : 0, 2);
  d.ydd.resize(derivatives ? n : 0, 2);
  for (int i = 0; i < n; ++i) {
    const double s = (d.t[i] - 0.25) / duration;
    const double b = 64 * std::pow(s * (1 - s), 3);
    d.y(i, 0) = 0.1 + 0.4 * mj(s);
    d.y(i, 1) = -0.2 + 0.1 * mj(s) + 0.1 * b;
    if (derivatives) {
      const double m1 = 30 * s * s * std::pow(1 - s, 2), m2 = 60 * s * (1 - s) * (1 - 2 * s);
      const double b1 = 192 * std::pow(s * (1 - s), 2) * (1 - 2 * s);
      const double b2 = 384 * s * (1 - s) * std::pow(1 - 2 * s, 2) - 384 * std::pow(s * (1 - s), 2);
      d.yd(i, 0) = 0.4 * m1 / duration;
      d.ydd(i, 0) = 0.4 * m2 / (duration * duration);
      d.yd(i, 1) = (0.1 * m1 + 0.1 * b1) / duration;
      d.ydd(i, 1) = (0.1 * m2 + 0.1 * b2) / (duration * duration);
    }
  }
  return d;
}

double worst_relative_rms(const Dmp& m, const Trajectory& truth) {
  FitReport r = reproduction_error(m, truth);
  return (r.rms.array() / r.range.array()).maxCoeff();
}

}  // namespace

TEST(Fit, TauY0AndGoalComeFromTheDemonstration) {
  Trajectory d = demo();
  Dmp m = fit_dmp(d, FitOptions{});
  EXPECT_DOUBLE_EQ(m.tau, 1.5);
  EXPECT_EQ(m.y0, d.y.row(0).transpose());
  EXPECT_EQ(m.g, d.y.row(d.samples() - 1).transpose());
  EXPECT_EQ(m.basis_size(), 25);
}

TEST(Fit, EveryMethodReproducesASmoothDemonstration) {
  const Trajectory d = demo();
  for (auto [method, bound] :
       {std::pair{FitMethod::lwr, 1e-2}, {FitMethod::ls, 1e-4}, {FitMethod::ceres, 1e-4}}) {
    FitOptions o;
    o.method = method;
    EXPECT_LT(worst_relative_rms(fit_dmp(d, o), d), bound) << to_string(method);
  }
}

TEST(Fit, GivenDerivativesAreUsedInsteadOfTheDifferentiator) {
  const Trajectory with = demo(301, 1.5, true);
  Trajectory without = with;
  without.yd.resize(0, 0);
  without.ydd.resize(0, 0);
  Trajectory wrong = with;
  wrong.ydd.setZero();  // a wrong acceleration column must change the fit
  FitOptions o;
  o.method = FitMethod::ls;  // (traj uses no derivatives but the initial velocity)
  const Dmp a = fit_dmp(with, o), b = fit_dmp(without, o), c = fit_dmp(wrong, o);
  const double differentiator_error = (a.w - b.w).cwiseAbs().maxCoeff();
  EXPECT_LT(differentiator_error, 0.01 * a.w.cwiseAbs().maxCoeff());
  EXPECT_GT((a.w - c.w).cwiseAbs().maxCoeff(), 20 * differentiator_error);
}

TEST(Fit, CeresIsRobustToOutliersWhereLeastSquaresIsNot) {
  const Trajectory truth = demo();
  Trajectory noisy = truth;
  Rng rng(11);
  for (Eigen::Index i = 0; i < noisy.samples(); ++i)
    for (int d = 0; d < 2; ++d) noisy.y(i, d) += 0.002 * rng.normal();
  for (Eigen::Index i = 20; i < noisy.samples() - 1; i += 37)
    noisy.y(i, 0) += 0.05;  // marker swaps
  FitOptions ls, robust;
  ls.method = FitMethod::ls;
  robust.method = FitMethod::ceres;
  const double e_ls = worst_relative_rms(fit_dmp(noisy, ls), truth);
  const double e_robust = worst_relative_rms(fit_dmp(noisy, robust), truth);
  EXPECT_LT(e_robust, 0.01);
  EXPECT_LT(e_robust, 0.3 * e_ls);
}

TEST(Fit, AmplitudeScalingMakesTheShapeScaleWithTheGoal) {
  // With f times (g - y0), the system is linear in (g - y0): moving the goal
  // scales y - y0 by the same factor at every instant.
  const Trajectory d = demo();
  FitOptions o;
  o.constants.forcing_scale = ForcingScale::amplitude;
  Dmp m = fit_dmp(d, o);
  EXPECT_LT(worst_relative_rms(m, d), 1e-4);
  Dmp scaled = m;
  scaled.g = m.y0 + 2.5 * (m.g - m.y0);
  Integrator integ;
  Eigen::MatrixXd a, b;
  integ.positions_at(m, d.t, a);
  integ.positions_at(scaled, d.t, b);
  for (Eigen::Index j = 0; j < a.rows(); ++j)
    for (int k = 0; k < 2; ++k) EXPECT_NEAR(b(j, k) - m.y0[k], 2.5 * (a(j, k) - m.y0[k]), 1e-12);
}

TEST(Fit, NumericMetadataBecomesTaskParameters) {
  Trajectory d = demo();
  d.metadata = {{"release", "0.62"}, {"source", "optotrak"}, {"sample_dt", "9"}};
  Dmp m = fit_dmp(d, FitOptions{});
  ASSERT_EQ(m.parameters.size(), 1u);
  EXPECT_EQ(m.parameters[0].first, "release");
  EXPECT_EQ(m.parameters[0].second, 0.62);
}

TEST(Fit, RefusesWhatCannotBeFitted) {
  Trajectory d = demo(20);
  FitOptions o;
  o.basis = 25;
  EXPECT_THROW(fit_dmp(d, o), Error);
  Trajectory flat = demo();
  flat.y.col(1).setConstant(0.3);
  flat.y(5, 1) = 0.4;  // moves but ends where it starts
  FitOptions amp;
  amp.constants.forcing_scale = ForcingScale::amplitude;
  EXPECT_THROW(fit_dmp(flat, amp), Error);
  EXPECT_NO_THROW(fit_dmp(flat, FitOptions{}));
}

TEST(Fit, CeresWithAmplitudeScalingWritesTheDmpItFitted) {
  // The trajectory-space model is linear in (g - y0) w: with or without amplitude
  // scaling the same positions must come out.
  const Trajectory truth = demo();
  Trajectory noisy = truth;
  Rng rng(3);
  for (Eigen::Index i = 0; i < noisy.samples(); ++i)
    for (int d = 0; d < 2; ++d) noisy.y(i, d) += 0.003 * rng.normal();
  FitOptions plain, scaled;
  plain.method = scaled.method = FitMethod::ceres;
  scaled.constants.forcing_scale = ForcingScale::amplitude;
  Integrator integ;
  Eigen::MatrixXd a, b;
  integ.positions_at(fit_dmp(noisy, plain), truth.t, a);
  integ.positions_at(fit_dmp(noisy, scaled), truth.t, b);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6);
}

TEST(Fit, CeresWithoutRestTailHoldsTheGoalAtTheLastSample) {
  Trajectory noisy = demo();
  Rng rng(4);
  for (Eigen::Index i = 0; i < noisy.samples(); ++i) noisy.y(i, 1) += 0.005 * rng.normal();
  FitOptions o;
  o.method = FitMethod::ceres;
  o.rest_tail = 0;
  const Dmp m = fit_dmp(noisy, o);
  EXPECT_EQ(m.g, noisy.y.row(noisy.samples() - 1).transpose());
}

namespace {

// A DMP with a smooth but arbitrary shape whose roll-out at t ends exactly at g: its last
// weight is set so that y(tau) = g (the roll-out is linear in each weight).
Dmp dmp_ending_at_goal(int basis, const Eigen::VectorXd& t, const Eigen::VectorXd& yd0) {
  Dmp m;
  m.dofs = {"x", "y"};
  m.tau = t[t.size() - 1] - t[0];
  m.y0 = Eigen::Vector2d(0.1, -0.3);
  m.yd0 = yd0;
  m.g = Eigen::Vector2d(0.6, 0.2);
  m.w.resize(basis, 2);
  for (int k = 0; k < basis; ++k) {
    m.w(k, 0) = 40 * std::sin(0.7 * k + 0.3);
    m.w(k, 1) = -25 * std::cos(1.3 * k);
  }
  Integrator integrator;
  Eigen::MatrixXd y, y1;
  integrator.positions_at(m, t, y);
  Dmp probe = m;
  probe.w.row(basis - 1).array() += 1;
  integrator.positions_at(probe, t, y1);
  const Eigen::Index last = t.size() - 1;
  for (int d = 0; d < 2; ++d)
    m.w(basis - 1, d) += (m.g[d] - y(last, d)) / (y1(last, d) - y(last, d));
  return m;
}

Trajectory roll_out_at(const Dmp& m, const Eigen::VectorXd& t) {
  Trajectory d;
  d.dofs = m.dofs;
  d.t = t;
  Integrator integrator;
  integrator.positions_at(m, t, d.y);
  return d;
}

Trajectory read_demo(const std::string& name) {
  Input in = Input::open(std::string(DMPTK_SOURCE_DIR) + "/data/demos/" + name);
  return trajectory_from_table(read_one_table(in));
}

}  // namespace

TEST(Fit, TrajRecoversTheWeightsOfATrajectoryTheDmpProduced) {
  for (int basis : {10, 25}) {
    const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(1000, 0, 1.6);
    const Dmp truth = dmp_ending_at_goal(basis, t, Eigen::VectorXd());
    const Trajectory d = roll_out_at(truth, t);
    ASSERT_NEAR(d.y(999, 0), truth.g[0], 1e-12);
    FitOptions o;
    o.method = FitMethod::traj;
    o.basis = basis;
    o.rest_tail = 0;
    o.ridge = 0;
    const Dmp m = fit_dmp(d, o);
    EXPECT_EQ(m.yd0.size(), 0);
    EXPECT_LT((m.w - truth.w).cwiseAbs().maxCoeff(), 1e-9 * truth.w.cwiseAbs().maxCoeff())
        << basis << " basis";
  }
}

TEST(Fit, TrajRecoversTheInitialVelocityAndWeightsOfAMovingStart) {
  const Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(1000, 0, 1.6);
  const Dmp truth = dmp_ending_at_goal(10, t, Eigen::Vector2d(1.2, -0.8));
  const Trajectory d = roll_out_at(truth, t);
  FitOptions o;
  o.method = FitMethod::traj;
  o.basis = 10;
  o.rest_tail = 0;
  o.ridge = 0;
  const Dmp m = fit_dmp(d, o);
  ASSERT_EQ(m.yd0.size(), 2);
  EXPECT_LT((m.yd0 - truth.yd0).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((m.w - truth.w).cwiseAbs().maxCoeff(), 1e-9 * truth.w.cwiseAbs().maxCoeff());
}

// Per DOF, the rms difference between the DMP integrated over the demonstration and its rest
// tail (tail * (M - 1) samples at the mean interval) and the demonstration followed by g.
// Per DOF: sqrt of (sum over the samples + weight * sum over the tail of rest at g) of the
// squared position error, divided by the number of rows: what traj minimises (up to its ridge).
Eigen::VectorXd rms_with_tail(const Dmp& m, const Trajectory& d, double tail, double weight = 1) {
  const Eigen::Index samples = d.samples();
  const auto extra = static_cast<Eigen::Index>(std::floor(tail * (samples - 1) + 1e-9));
  Eigen::VectorXd t(samples + extra);
  t.head(samples) = d.t;
  for (Eigen::Index k = 1; k <= extra; ++k)
    t[samples + k - 1] = d.t[samples - 1] + k * m.tau / (samples - 1);
  Eigen::MatrixXd target(t.size(), d.dof_count()), y;
  target.topRows(samples) = d.y;
  target.bottomRows(extra).rowwise() = d.y.row(samples - 1);
  Integrator integrator;
  integrator.positions_at(m, t, y);
  Eigen::ArrayXXd squared = (y - target).array().square();
  squared.bottomRows(extra) *= weight;
  return (squared.colwise().sum() / static_cast<double>(t.size())).sqrt().transpose();
}

TEST(Fit, TrajReproducesEveryShippedDemonstrationAtLeastAsWellAsLs) {
  for (const char* name :
       {"joints-7dof-500hz.csv", "min-jerk.csv", "noisy-5mm.csv", "overshoot.csv", "sine-ramp.csv"})
    for (int basis : {10, 25}) {
      const Trajectory d = read_demo(name);
      FitOptions ls, traj;
      ls.method = FitMethod::ls;
      traj.method = FitMethod::traj;
      ls.basis = traj.basis = basis;
      // Default options (0.5 tau rest tail of weight 0.3, ridge 1e-9): traj minimises the
      // error of the integrated movement over the demonstration and its weighted rest tail, per
      // DOF; ls's DMP is one of those it chooses from (up to the ridge), so no DOF is worse.
      // The same for an unweighted tail.
      for (double weight : {0.3, 1.0}) {
        traj.rest_weight = weight;
        const Eigen::VectorXd a = rms_with_tail(fit_dmp(d, ls), d, 0.5, weight);
        const Eigen::VectorXd b = rms_with_tail(fit_dmp(d, traj), d, 0.5, weight);
        for (Eigen::Index k = 0; k < d.dof_count(); ++k)
          EXPECT_LE(b[k], a[k] * (1 + 1e-6))
              << name << " " << basis << " basis, weight " << weight << ", DOF " << k;
      }
      // Without the tail the same holds for the reproduction error itself.
      ls.rest_tail = traj.rest_tail = 0;
      ls.ridge = traj.ridge = 0;
      const FitReport e = reproduction_error(fit_dmp(d, ls), d);
      const FitReport f = reproduction_error(fit_dmp(d, traj), d);
      for (Eigen::Index k = 0; k < d.dof_count(); ++k)
        EXPECT_LE(f.rms[k], e.rms[k] * (1 + 1e-9)) << name << " " << basis << " basis, DOF " << k;
    }
}

TEST(Fit, ADemonstrationStartingAtTwoRangesPerSecondIsReproducedWithinHalfAPercent) {
  // x = 2t - 2t^3 + t^4 on [0, 1]: x(0) = 0, x'(0) = 2 (range 1), at rest at t = 1.
  Trajectory d;
  d.dofs = {"x"};
  d.t = Eigen::VectorXd::LinSpaced(501, 0, 1);
  d.y = (2 * d.t.array() - 2 * d.t.array().cube() + d.t.array().square().square()).matrix();
  const Dmp m = fit_dmp(d, FitOptions{});
  ASSERT_EQ(m.yd0.size(), 1);
  EXPECT_NEAR(m.yd0[0], 2, 0.05);
  EXPECT_LT(worst_relative_rms(m, d), 0.005);
  // Forced to start at rest (rest_speed above its speed), the same fit is worse.
  FitOptions rest;
  rest.rest_speed = 1e9;
  const Dmp r = fit_dmp(d, rest);
  EXPECT_EQ(r.yd0.size(), 0);
  EXPECT_GT(worst_relative_rms(r, d), 2 * worst_relative_rms(m, d));
}

TEST(Fit, TheDefaultIsTrajWithARestTailOfWeightPointThree) {
  const FitOptions o;
  EXPECT_EQ(o.method, FitMethod::traj);
  EXPECT_EQ(o.rest_weight, 0.3);
  EXPECT_EQ(o.rest_tail, 0.5);
}

TEST(Fit, TrajWithRestWeightZeroIsTrajWithoutTail) {
  const Trajectory d = read_demo("min-jerk.csv");
  FitOptions zero, none;
  zero.basis = none.basis = 10;
  zero.rest_weight = 0;
  none.rest_tail = 0;
  const Dmp a = fit_dmp(d, zero), b = fit_dmp(d, none);
  EXPECT_LE((a.w - b.w).cwiseAbs().maxCoeff(), 1e-9 * b.w.cwiseAbs().maxCoeff());
}

TEST(Fit, TheRestWeightTradesTheReproductionForTheTail) {
  // Weighted least squares of two objectives (no ridge): as the tail's weight grows, the
  // tail's error cannot grow and the demonstration's cannot shrink.
  for (const char* name : {"joints-7dof-500hz.csv", "sine-ramp.csv"}) {
    const Trajectory d = read_demo(name);
    FitOptions o;
    o.basis = 10;
    o.ridge = 0;
    double last_demo = -1, last_tail = -1;
    for (double weight : {0.0, 0.1, 0.3, 1.0, 3.0}) {
      o.rest_weight = weight;
      const Dmp m = fit_dmp(d, o);
      const Eigen::VectorXd all = rms_with_tail(m, d, 0.5, 1), demo = rms_with_tail(m, d, 0, 1);
      const double rows = d.samples() + std::floor(0.5 * (d.samples() - 1) + 1e-9);
      // Sums of squares over the demonstration and over the tail, summed over the DOFs.
      const double demo_ss = demo.squaredNorm() * d.samples(),
                   tail_ss = all.squaredNorm() * rows - demo_ss;
      if (last_demo >= 0) {
        EXPECT_GE(demo_ss, last_demo * (1 - 1e-6)) << name << " weight " << weight;
        EXPECT_LE(tail_ss, last_tail * (1 + 1e-6) + 1e-18) << name << " weight " << weight;
      }
      last_demo = demo_ss;
      last_tail = tail_ss;
    }
  }
}

TEST(Fit, TheDefaultReproducesTheShippedDemonstrationsWithinFivePercentOfLsAndLwr) {
  // The issue-16 criterion at 10 basis functions against the fits in this library (ceres is
  // in bench/fit-accuracy.sh): the default's worst rms/range over the DOFs is at most 1.05
  // times the better of ls and lwr, and it holds g after tau no worse than 1.15 times ls.
  for (const char* name : {"joints-7dof-500hz.csv", "min-jerk.csv", "noisy-5mm.csv",
                           "overshoot.csv", "sine-ramp.csv"}) {
    const Trajectory d = read_demo(name);
    FitOptions def, ls, lwr;
    def.basis = ls.basis = lwr.basis = 10;
    ls.method = FitMethod::ls;
    lwr.method = FitMethod::lwr;
    const Dmp a = fit_dmp(d, def), b = fit_dmp(d, ls), c = fit_dmp(d, lwr);
    EXPECT_LE(worst_relative_rms(a, d),
              1.05 * std::min(worst_relative_rms(b, d), worst_relative_rms(c, d)))
        << name;
    const Eigen::VectorXd range = d.y.colwise().maxCoeff() - d.y.colwise().minCoeff();
    const auto tail_error = [&](const Dmp& m) -> Eigen::ArrayXd {  // rms of y - g after tau
      const Eigen::VectorXd all = rms_with_tail(m, d, 0.5, 1), demo = rms_with_tail(m, d, 0, 1);
      const double rows = d.samples() + std::floor(0.5 * (d.samples() - 1) + 1e-9);
      const Eigen::ArrayXd tail_ss =
          all.array().square() * rows - demo.array().square() * d.samples();
      return (tail_ss.max(0) / (rows - d.samples())).sqrt() / range.array();
    };
    EXPECT_LE(tail_error(a).maxCoeff(), 1.15 * tail_error(b).maxCoeff()) << name;
  }
}

namespace {

// The traj fit built the plain way, independently of fit.cpp: each unit DMP (y0 = 1, g = 1,
// one weight 1, z0 = 1; the others 0) rolled out by the public Integrator at the samples and
// the rest tail gives one column of S, and the ridge least-squares problem
//   min |W^1/2 (S_u u - r)|^2 + lambda |v|^2,  u = (v, z0 when moving), r = y - a y0 - c g,
// is solved by Householder QR of [W^1/2 S_u; sqrt(lambda) (I 0)] (no normal equations).
// Returns u (basis [+ 1] x DOF).
Eigen::MatrixXd explicit_traj_solution(const Trajectory& d, const FitOptions& o) {
  const Eigen::Index samples = d.samples();
  const double tau = d.t[samples - 1] - d.t[0];
  const auto tail =
      static_cast<Eigen::Index>(std::floor(o.rest_tail * static_cast<double>(samples - 1) + 1e-9));
  Eigen::VectorXd t(samples + tail);
  t.head(samples) = d.t;
  for (Eigen::Index k = 1; k <= tail; ++k)
    t[samples + k - 1] = d.t[samples - 1] + static_cast<double>(k) * tau / (samples - 1.0);
  const Eigen::VectorXd yd0 = initial_velocity(d, o);
  const bool moving = yd0.size() && (yd0.array() != 0).any();
  const int n = o.basis, unknowns = n + (moving ? 1 : 0);
  const auto response = [&](int which) {  // 0: y0, 1: g, 2..n+1: v, n+2: z0
    Dmp unit;
    unit.constants = o.constants;
    unit.constants.forcing_scale = ForcingScale::none;
    unit.tau = tau;
    unit.dofs = {"unit"};
    unit.y0 = Eigen::VectorXd::Constant(1, which == 0 ? 1 : 0);
    unit.g = Eigen::VectorXd::Constant(1, which == 1 ? 1 : 0);
    unit.w = Eigen::MatrixXd::Zero(n, 1);
    if (which >= 2 && which < n + 2) unit.w(which - 2, 0) = 1;
    if (which == n + 2) unit.yd0 = Eigen::VectorXd::Constant(1, 1 / tau);
    Eigen::MatrixXd y;
    Integrator().positions_at(unit, t, y);
    return Eigen::VectorXd(y.col(0));
  };
  const Eigen::VectorXd a = response(0), c = response(1);
  Eigen::MatrixXd s(t.size(), unknowns);
  for (int k = 0; k < unknowns; ++k) s.col(k) = response(k + 2);
  const Eigen::VectorXd y0 = d.y.row(0).transpose(), g = d.y.row(samples - 1).transpose();
  Eigen::MatrixXd r(t.size(), d.dof_count());
  r.topRows(samples) = d.y;
  r.bottomRows(tail).rowwise() = g.transpose();
  r -= a * y0.transpose() + c * g.transpose();
  Eigen::VectorXd root_w = Eigen::VectorXd::Ones(t.size());
  root_w.tail(tail).setConstant(std::sqrt(o.rest_weight));
  const Eigen::MatrixXd ws = root_w.asDiagonal() * s;
  const double lambda = o.ridge * ws.leftCols(n).squaredNorm() / n;
  Eigen::MatrixXd big = Eigen::MatrixXd::Zero(t.size() + n, unknowns),
                  rhs = Eigen::MatrixXd::Zero(t.size() + n, d.dof_count());
  big.topRows(t.size()) = ws;
  big.bottomLeftCorner(n, n) = std::sqrt(lambda) * Eigen::MatrixXd::Identity(n, n);
  rhs.topRows(t.size()) = root_w.asDiagonal() * r;
  return big.householderQr().solve(rhs);
}

}  // namespace

TEST(Fit, TrajGivesTheWeightsOfTheExplicitLeastSquaresOverTheIntegratorsResponses) {
  // fit.cpp never makes S: it integrates the unit responses together and folds each row into
  // the normal equations. Against the explicit S and QR, only rounding may differ (measured
  // 2026-12-18: at most 2e-12 of the largest weight up to 25 basis functions, 8e-10 at 100,
  // whose normal equations are worse conditioned; the positions 8e-13 of the range).
  struct Case {
    const char* what;
    Trajectory d;
    FitOptions o;
    double tolerance = 1e-11;  // of the weights, relative to the largest
  };
  std::vector<Case> cases;
  const auto add = [&](const char* what, const Trajectory& d, int basis, double tail, double w,
                       double ridge) {
    FitOptions o;
    o.basis = basis;
    o.rest_tail = tail;
    o.rest_weight = w;
    o.ridge = ridge;
    cases.push_back({what, d, o, 1e-11});
  };
  add("default, 10 basis", demo(1000, 1.998), 10, 0.5, 0.3, 1e-9);
  add("25 basis, tail weight 1", demo(1000, 1.998), 25, 0.5, 1, 1e-9);
  add("100 basis, no tail", demo(2000, 1.998), 100, 0, 0.3, 1e-6);
  cases.back().tolerance = 2e-9;
  add("min-jerk.csv", read_demo("min-jerk.csv"), 10, 0.5, 0.3, 1e-9);
  add("joints-7dof-500hz.csv, 25 basis", read_demo("joints-7dof-500hz.csv"), 25, 0.5, 0.3, 1e-9);
  {
    Trajectory moving;  // starts at 2 range/s: the fit has z0 as an unknown too
    moving.dofs = {"x"};
    moving.t = Eigen::VectorXd::LinSpaced(501, 0, 1);
    moving.y =
        (2 * moving.t.array() - 2 * moving.t.array().cube() + moving.t.array().square().square())
            .matrix();
    add("moving start", moving, 10, 0.5, 0.3, 1e-9);
  }
  {
    // 40 irregular samples: intervals longer than the integrator's step are split into
    // several internal steps, each with its own step map.
    Trajectory coarse = demo(40, 1.5);
    Rng rng(7);
    for (Eigen::Index i = 1; i + 1 < coarse.samples(); ++i) coarse.t[i] += 0.01 * rng.uniform();
    add("40 irregular samples", coarse, 10, 1.2, 0.5, 1e-9);
  }
  for (const Case& c : cases) {
    const Dmp m = fit_dmp(c.d, c.o);
    const Eigen::MatrixXd u = explicit_traj_solution(c.d, c.o);
    const int n = c.o.basis;
    const double scale = u.topRows(n).cwiseAbs().maxCoeff();
    const double tolerance = c.tolerance;
    EXPECT_LE((m.w - u.topRows(n)).cwiseAbs().maxCoeff(), tolerance * scale) << c.what;
    ASSERT_EQ(m.yd0.size() > 0, u.rows() > n) << c.what;
    if (u.rows() > n) {
      const Eigen::VectorXd z0 = u.row(n).transpose();
      EXPECT_LE((m.yd0 * m.tau - z0).cwiseAbs().maxCoeff(), tolerance * z0.cwiseAbs().maxCoeff())
          << c.what;
    }
    // The movements the two give, at the samples: far closer than the weights.
    Dmp e = m;
    e.w = u.topRows(n);
    if (u.rows() > n) e.yd0 = u.row(n).transpose() / m.tau;
    Eigen::MatrixXd ym, ye;
    Integrator().positions_at(m, c.d.t, ym);
    Integrator().positions_at(e, c.d.t, ye);
    const double range = (c.d.y.colwise().maxCoeff() - c.d.y.colwise().minCoeff()).maxCoeff();
    EXPECT_LE((ym - ye).cwiseAbs().maxCoeff(), 2e-12 * range) << c.what;
    std::printf("%-34s weights %.2e, positions %.2e (relative)\n", c.what,
                (m.w - u.topRows(n)).cwiseAbs().maxCoeff() / scale,
                (ym - ye).cwiseAbs().maxCoeff() / range);
  }
}
