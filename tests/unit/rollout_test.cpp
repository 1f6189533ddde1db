#include "dmptk/core/error.hpp"
#include "dmptk/dmp/fit.hpp"
#include "dmptk/dmp/integrator.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <cmath>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

using namespace dmptk;

namespace {

Dmp random_dmp(int basis, int dofs, double tau, unsigned seed) {
  std::srand(seed);
  Dmp m;
  for (int d = 0; d < dofs; ++d) m.dofs.push_back("q" + std::to_string(d));
  m.tau = tau;
  m.y0 = Eigen::VectorXd::Random(dofs);
  m.g = Eigen::VectorXd::Random(dofs);
  m.w = Eigen::MatrixXd::Random(basis, dofs) * 300;
  return m;
}

// Independent reference: classical RK4 in real time on eqs. (1)-(3), the phase
// integrated as a state too, forcing term from eq. (4) summed directly.
Eigen::MatrixXd reference(const Dmp& m, double duration, double dt, int substeps) {
  const int n = m.basis_size();
  const DmpConstants& c = m.constants;
  Eigen::VectorXd centre(n), width(n);
  for (int k = 0; k < n; ++k) centre[k] = n == 1 ? 1 : std::exp(-c.alpha_x * k / (n - 1.0));
  for (int k = 0; k + 1 < n; ++k) width[k] = c.width_scale / std::pow(centre[k + 1] - centre[k], 2);
  width[n - 1] = n == 1 ? c.width_scale : width[n - 2];
  const int d = m.dof_count();
  auto deriv = [&](const Eigen::VectorXd& s) {  // s = [x, y(d), z(d)]
    Eigen::VectorXd out(1 + 2 * d);
    const double x = s[0];
    double num_sum = 0;
    Eigen::VectorXd psi(n);
    for (int k = 0; k < n; ++k) psi[k] = std::exp(-width[k] * (x - centre[k]) * (x - centre[k]));
    num_sum = psi.sum();
    out[0] = -c.alpha_x * x / m.tau;
    for (int i = 0; i < d; ++i) {
      double f = psi.dot(m.w.col(i)) / num_sum * x;
      out[1 + i] = s[1 + d + i] / m.tau;
      out[1 + d + i] = (c.alpha_z * (c.beta_z * (m.g[i] - s[1 + i]) - s[1 + d + i]) + f) / m.tau;
    }
    return out;
  };
  const int steps = static_cast<int>(std::floor(duration / dt + 1e-9));
  Eigen::MatrixXd y(steps + 1, d);
  Eigen::VectorXd s(1 + 2 * d);
  s[0] = 1;
  s.segment(1, d) = m.y0;
  s.tail(d).setZero();
  y.row(0) = m.y0.transpose();
  const double h = dt / substeps;
  for (int j = 1; j <= steps; ++j) {
    for (int i = 0; i < substeps; ++i) {
      Eigen::VectorXd k1 = deriv(s), k2 = deriv(s + 0.5 * h * k1), k3 = deriv(s + 0.5 * h * k2),
                      k4 = deriv(s + h * k3);
      s += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    y.row(j) = s.segment(1, d).transpose();
  }
  return y;
}

double range_of(const Eigen::MatrixXd& y) {
  return (y.colwise().maxCoeff() - y.colwise().minCoeff()).maxCoeff();
}

}  // namespace

TEST(RollOut, ZeroForcingIsTheCriticallyDampedClosedForm) {
  Dmp m = random_dmp(10, 2, 0.8, 1);
  m.w.setZero();
  Integrator integ;
  Trajectory tr;
  RollOutOptions o;
  o.dt = 0.001;
  o.duration = 1.2;
  o.velocities = true;
  integ.roll_out(m, o, tr);
  const double omega =
      m.constants.alpha_z / 2;  // double eigenvalue -alpha_z/2 since beta_z = alpha_z/4
  for (Eigen::Index j = 0; j < tr.samples(); ++j) {
    const double s = tr.t[j] / m.tau;
    for (int d = 0; d < 2; ++d) {
      const double y = m.g[d] + (m.y0[d] - m.g[d]) * (1 + omega * s) * std::exp(-omega * s);
      const double v = (m.y0[d] - m.g[d]) * (-omega * omega * s) * std::exp(-omega * s) / m.tau;
      EXPECT_NEAR(tr.y(j, d), y, 1e-12);
      EXPECT_NEAR(tr.yd(j, d), v, 1e-10);
    }
  }
}

TEST(RollOut, MatchesFineStepReferenceTo1e5OfRange) {
  for (int basis : {10, 50}) {
    for (double dt : {0.002, 0.02}) {
      Dmp m = random_dmp(basis, 3, 1.0, 2 + basis);
      Integrator integ;
      Trajectory tr;
      RollOutOptions o;
      o.dt = dt;
      o.duration = 1.3;
      integ.roll_out(m, o, tr);
      const Eigen::MatrixXd ref = reference(m, 1.3, dt, static_cast<int>(std::round(dt / 1e-5)));
      ASSERT_EQ(ref.rows(), tr.samples());
      const double err = (tr.y - ref).cwiseAbs().maxCoeff();
      EXPECT_LT(err, 1e-5 * range_of(ref)) << "basis " << basis << " dt " << dt << " err " << err;
    }
  }
}

// On a uniform grid without accelerations the integrator takes its vectorised path (the input's
// part of every step first); with accelerations asked for, the general one. Both do the same
// operations, so positions and velocities agree bit for bit (and the first is checked against
// the reference above).
TEST(RollOut, TheUniformGridPathGivesTheGeneralPathsNumbersExactly) {
  for (int basis : {3, 10, 50}) {
    const Dmp m = random_dmp(basis, 4, 1.7, 40 + basis);
    RollOutOptions fast, general;
    fast.dt = general.dt = 0.0017;
    fast.velocities = general.velocities = true;
    general.accelerations = true;
    Integrator a, b;
    Trajectory ta, tb;
    a.roll_out(m, fast, ta);
    b.roll_out(m, general, tb);
    ASSERT_EQ(ta.samples(), tb.samples());
    EXPECT_TRUE(ta.y == tb.y) << "basis " << basis << ": max difference "
                              << (ta.y - tb.y).cwiseAbs().maxCoeff();
    EXPECT_TRUE(ta.yd == tb.yd) << "basis " << basis;
    // Reusing the Integrator (kept step map, buffers) changes nothing either.
    a.roll_out(m, general, tb);
    a.roll_out(m, fast, ta);
    EXPECT_TRUE(ta.y == tb.y) << "basis " << basis << " (integrator reused)";
  }
}

TEST(RollOut, AReusedIntegratorGivesAFreshOnesNumbersExactly) {
  // The Integrator keeps the integration points, their Hermite weights, the basis on the
  // forcing grid and the uniform-grid check between calls while the sample times, tau, basis
  // size and constants stay the same; whatever changes from one call to the next, a reused
  // Integrator must give the bits of a new one.
  const Dmp a = random_dmp(10, 3, 1.3, 11);
  Dmp b = random_dmp(10, 3, 1.3, 12);  // other w, y0, g: everything kept
  Dmp c = b;
  c.tau = 0.9;                         // other sample phases
  Dmp d = random_dmp(25, 3, 1.3, 13);  // other basis size: other grid
  Dmp e = b;
  e.constants.alpha_x = 3;  // other basis on the same grid
  Dmp f = b;
  f.constants.alpha_z = 40;  // other step map
  f.constants.beta_z = 10;
  Dmp g = b;
  g.constants.forcing_scale = ForcingScale::amplitude;
  Dmp h = random_dmp(10, 5, 1.3, 14);  // more DOFs
  RollOutOptions plain, velocities, all, other_dt, longer, coarse;
  plain.dt = velocities.dt = all.dt = 0.0013;
  velocities.velocities = all.velocities = true;
  all.accelerations = true;
  other_dt.dt = 0.0021;
  longer.dt = 0.0013;
  longer.duration = 2.1;
  coarse.dt = 0.05;  // several internal steps per sample: the general loop
  const std::vector<std::pair<const Dmp*, const RollOutOptions*>> calls = {
      {&a, &plain},  {&a, &plain},  {&b, &plain}, {&b, &velocities}, {&c, &plain}, {&b, &plain},
      {&d, &plain},  {&b, &plain},  {&e, &plain}, {&e, &plain},      {&f, &plain}, {&f, &plain},
      {&b, &plain},  {&g, &plain},  {&b, &all},   {&b, &plain},      {&h, &plain}, {&b, &other_dt},
      {&b, &longer}, {&b, &coarse}, {&b, &plain}, {&a, &coarse},     {&a, &plain}};
  Integrator reused;
  Trajectory kept;
  for (std::size_t i = 0; i < calls.size(); ++i) {
    const auto [m, o] = calls[i];
    reused.roll_out(*m, *o, kept);
    Integrator fresh;
    Trajectory ref;
    fresh.roll_out(*m, *o, ref);
    ASSERT_EQ(kept.samples(), ref.samples()) << "call " << i;
    EXPECT_TRUE(kept.y == ref.y) << "call " << i << ": max difference "
                                 << (kept.y - ref.y).cwiseAbs().maxCoeff();
    EXPECT_TRUE(kept.yd == ref.yd) << "call " << i;
    EXPECT_TRUE(kept.ydd == ref.ydd) << "call " << i;
  }
  // positions_at at other times, then the roll-out's times again.
  Eigen::VectorXd t = Eigen::VectorXd::LinSpaced(300, 0, 1.2);
  Eigen::MatrixXd at_reused, at_fresh;
  reused.positions_at(b, t, at_reused);
  Integrator().positions_at(b, t, at_fresh);
  EXPECT_TRUE(at_reused == at_fresh);
  Trajectory ref;
  reused.roll_out(b, plain, kept);
  Integrator().roll_out(b, plain, ref);
  EXPECT_TRUE(kept.y == ref.y);
}

long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

TEST(RollOut, ManyBasisFunctionsAreMadeABlockAtATime) {
  // 700 basis functions: the basis on the forcing grid (7281 x 700, twice) is over 64 MiB,
  // so it is made a block of rows at a time; the result is still the reference's.
  Dmp m = random_dmp(700, 1, 1.0, 7);
  Integrator integ;
  Trajectory tr;
  RollOutOptions o;
  o.dt = 0.02;
  o.duration = 1.3;
  integ.roll_out(m, o, tr);
  const Eigen::MatrixXd ref = reference(m, 1.3, 0.02, 2000);
  ASSERT_EQ(ref.rows(), tr.samples());
  EXPECT_LT((tr.y - ref).cwiseAbs().maxCoeff(), 1e-5 * range_of(ref));
  // 3000 basis functions (a grid of 24001 rows): whole, the basis would take 1.15 GB.
  [[maybe_unused]] const long before = resident_kib();  // (unused under ASan)
  Dmp big = random_dmp(3000, 1, 1.0, 8);
  Integrator large;
  large.roll_out(big, o, tr);
  EXPECT_TRUE(tr.y.allFinite());
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(resident_kib() - before, 400 * 1024);  // (ASan's quarantine keeps memory resident)
#endif
}

TEST(RollOut, ATrajectoryTooLargeForMemoryIsRefusedBeforeItIsMade) {
  Dmp m = random_dmp(5, 7, 1.0, 9);
  Integrator integ;
  Trajectory tr;
  RollOutOptions o;
  o.dt = 1e-7;  // 1e7 samples of 7 DOFs, with velocities: 3.9 GB
  o.velocities = true;
  try {
    integ.roll_out(m, o, tr);
    FAIL() << "no error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("samples (14 values each), about 3.9 GB in memory"),
              std::string::npos)
        << e.what();
  }
  EXPECT_EQ(tr.samples(), 0);
}

TEST(RollOut, TemporalScaling) {
  Dmp m = random_dmp(25, 3, 1.0, 3);
  Integrator integ;
  Trajectory base, slow, slow_same_dt;
  RollOutOptions o;
  o.dt = 0.002;
  integ.roll_out(m, o, base);
  Dmp m2 = m;
  m2.tau = 2 * m.tau;
  RollOutOptions o2 = o;
  o2.dt = 2 * o.dt;
  integ.roll_out(m2, o2, slow);
  ASSERT_EQ(slow.samples(), base.samples());
  const double range = range_of(base.y);
  EXPECT_LE((slow.y - base.y).cwiseAbs().maxCoeff(), 1e-9 * range);  // y'(2t) = y(t)
  integ.roll_out(m2, o, slow_same_dt);
  ASSERT_EQ(slow_same_dt.samples(), 2 * base.samples() - 1);
  double worst = 0;
  for (Eigen::Index j = 0; j < base.samples(); ++j)
    worst = std::max(worst, (slow_same_dt.y.row(2 * j) - base.y.row(j)).cwiseAbs().maxCoeff());
  EXPECT_LE(worst, 1e-5 * range);
}

TEST(RollOut, VelocityAndAccelerationAgreeWithDifferencesOfPosition) {
  Dmp m = random_dmp(20, 2, 1.0, 4);
  Integrator integ;
  Trajectory tr;
  RollOutOptions o;
  o.dt = 1e-4;
  o.velocities = o.accelerations = true;
  integ.roll_out(m, o, tr);
  for (Eigen::Index j = 1; j + 1 < tr.samples(); j += 97) {
    Eigen::RowVectorXd v = (tr.y.row(j + 1) - tr.y.row(j - 1)) / (2 * o.dt);
    Eigen::RowVectorXd a = (tr.y.row(j + 1) - 2 * tr.y.row(j) + tr.y.row(j - 1)) / (o.dt * o.dt);
    EXPECT_LT((v - tr.yd.row(j)).cwiseAbs().maxCoeff(), 1e-4 * (1 + v.cwiseAbs().maxCoeff()));
    EXPECT_LT((a - tr.ydd.row(j)).cwiseAbs().maxCoeff(), 1e-3 * (1 + a.cwiseAbs().maxCoeff()));
  }
}

TEST(RollOut, ChangedGoalIsReachedBy1Point5Tau) {
  // A minimum-jerk demonstration, fitted, then sent to a new goal.
  Trajectory demo;
  demo.dofs = {"x"};
  const int n = 501;
  demo.t = Eigen::VectorXd::LinSpaced(n, 0, 1);
  demo.y.resize(n, 1);
  for (int i = 0; i < n; ++i) {
    double s = demo.t[i];
    demo.y(i, 0) = 0.2 + 0.5 * s * s * s * (10 - 15 * s + 6 * s * s);
  }
  FitOptions fo;
  Dmp m = fit_dmp(demo, fo);
  for (double goal : {0.9, -0.3, 0.2}) {
    Dmp moved = m;
    moved.g[0] = goal;
    Integrator integ;
    Trajectory tr;
    RollOutOptions o;
    o.dt = 0.002;
    o.duration = 1.5 * m.tau;
    integ.roll_out(moved, o, tr);
    EXPECT_LE(std::abs(tr.y(tr.samples() - 1, 0) - goal), 1e-3 * 0.5) << goal;
  }
}

TEST(RollOut, CarriesTaskParametersIntoMetadata) {
  Dmp m = random_dmp(5, 1, 1.0, 5);
  m.parameters = {{"release", 0.62}};
  Integrator integ;
  Trajectory tr;
  integ.roll_out(m, RollOutOptions{}, tr);
  ASSERT_EQ(tr.metadata.size(), 1u);
  EXPECT_EQ(tr.metadata[0].first, "release");
  EXPECT_EQ(tr.metadata[0].second, "0.62");
  EXPECT_EQ(tr.samples(), 501);  // 0 .. tau in steps of the default 0.002
}
