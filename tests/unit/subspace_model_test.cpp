// The model-based stage 3 (subspace_model.hpp) against linear outcomes, where the probes'
// Jacobian is exact and a Gauss-Newton step lands on the target in closed form, and through
// search_policy (power-learn --method model) on a linear and a nonlinear outcome.
#include "dmptk/learn/subspace_model.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/learn/policy_search.hpp"
#include "learner_test_support.hpp"

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <algorithm>

using namespace dmptk;
using namespace dmptk::test;

namespace {

// r(theta) = A theta + b: a linear residual, m x n.
struct Linear {
  Eigen::MatrixXd a;
  Eigen::VectorXd b;
  Eigen::VectorXd operator()(const Eigen::VectorXd& theta) const { return a * theta + b; }
};

Linear linear(int m, int n, unsigned seed) {
  Rng rng(seed);
  Linear f{Eigen::MatrixXd(m, n), Eigen::VectorXd(m)};
  for (int i = 0; i < m; ++i) {
    for (int j = 0; j < n; ++j) f.a(i, j) = rng.normal();
    f.b[i] = rng.normal();
  }
  return f;
}

// Tells the model its proposal's residuals; returns the proposal.
std::vector<Eigen::VectorXd> answer(SubspaceModel& model, const Linear& f) {
  const std::vector<Eigen::VectorXd> thetas = model.propose();
  std::vector<Eigen::VectorXd> residuals;
  for (const Eigen::VectorXd& t : thetas) residuals.push_back(f(t));
  model.tell(thetas, residuals);
  return thetas;
}

// The minimum-norm solution u of M u = -r, by the normal equations of its rows (M full row
// rank): u = -M^T (M M^T)^-1 r; independent of the model's solver.
Eigen::VectorXd min_norm(const Eigen::MatrixXd& m, const Eigen::VectorXd& r) {
  return -m.transpose() * (m * m.transpose()).llt().solve(r);
}

// The model's options for the whole space of n parameters, probes of 1 sigma_0.
ModelOptions whole_space(int n, double radius) {
  ModelOptions o;
  o.directions = n;
  o.probe = 1;
  o.radius = radius;
  return o;
}

}  // namespace

TEST(SubspaceModel, FullSpaceStepIsTheMinimumNormSolution) {
  const int n = 5, m = 3;
  const Linear f = linear(m, n, 3);
  const Eigen::VectorXd theta0 = Eigen::VectorXd::LinSpaced(n, -0.5, 0.5);
  Eigen::VectorXd sigma(n);
  sigma << 0.1, 0.2, 0.05, 0.3, 0.15;
  ModelOptions o = whole_space(n, 1e6);
  SubspaceModel model(theta0, sigma, f(theta0), o, 9);
  EXPECT_TRUE(model.probing());
  const std::vector<Eigen::VectorXd> probes = answer(model, f);
  ASSERT_EQ(probes.size(), static_cast<std::size_t>(n));
  const Eigen::MatrixXd& b = model.basis();
  EXPECT_LT((b.transpose() * b - Eigen::MatrixXd::Identity(n, n)).norm(), 1e-12);
  for (int j = 0; j < n; ++j)  // each probe H = 1 sigma along its direction from the start
    EXPECT_LT(((probes[j] - theta0).cwiseQuotient(sigma) - b.col(j)).norm(), 1e-12);
  // The probes' Jacobian is exact: A diag(sigma) B.
  const Eigen::MatrixXd as = f.a * sigma.asDiagonal();
  EXPECT_LT((model.jacobian() - as * b).norm(), 1e-9);
  // The step from the centre (the best probe): theta_c + sigma (-(A S)^+ r_c), on the target.
  const Eigen::VectorXd centre = model.centre();
  EXPECT_LE(model.centre_error(), f(theta0).norm());
  EXPECT_LT((model.model_residual() - f(centre)).norm(), 1e-9);  // the fit is exact
  ASSERT_FALSE(model.probing());
  ASSERT_EQ(model.propose().size(), 1u);
  const Eigen::VectorXd expected = centre + sigma.cwiseProduct(min_norm(as, f(centre)));
  EXPECT_LT((model.propose()[0] - expected).norm(), 1e-9);
  EXPECT_LT(f(model.propose()[0]).norm(), 1e-9);
}

TEST(SubspaceModel, SubspaceStepStaysInTheSubspaceAndLands) {
  const int n = 8, m = 2;
  const Linear f = linear(m, n, 4);
  const Eigen::VectorXd theta0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(n, 0.1);
  ModelOptions o;
  o.directions = 3;
  o.probe = 1;
  o.radius = 1e6;
  SubspaceModel model(theta0, sigma, f(theta0), o, 5);
  answer(model, f);
  EXPECT_EQ(model.dimension(), 3);
  const Eigen::MatrixXd b = model.basis();
  const Eigen::MatrixXd asb = f.a * sigma.asDiagonal() * b;
  EXPECT_LT((model.jacobian() - asb).norm(), 1e-9);
  const Eigen::VectorXd centre = model.centre();
  const Eigen::VectorXd step = model.propose()[0];
  // theta_c + sigma B dz, dz the minimum-norm solution of A S B dz = -r_c.
  const Eigen::VectorXd expected = centre + sigma.cwiseProduct(b * min_norm(asb, f(centre)));
  EXPECT_LT((step - expected).norm(), 1e-9);
  EXPECT_LT(f(step).norm(), 1e-9);
}

TEST(SubspaceModel, TrustRadiusShortensTheStepAndDoublesAfterIt) {
  const int n = 4, m = 2;
  Linear f = linear(m, n, 6);
  f.b *= 100;  // far away: the Gauss-Newton step is much longer than the radius
  const Eigen::VectorXd theta0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(n, 0.1);
  ModelOptions o = whole_space(n, 0.5);
  SubspaceModel model(theta0, sigma, f(theta0), o, 7);
  answer(model, f);
  const Eigen::VectorXd centre = model.centre();
  ASSERT_GT(min_norm(f.a * sigma.asDiagonal(), f(centre)).norm(), 0.5);
  const Eigen::VectorXd step = model.propose()[0];
  const Eigen::VectorXd du = (step - centre).cwiseQuotient(sigma);
  EXPECT_NEAR(du.norm(), 0.5, 1e-9);
  // The step minimises the linear residual on the sphere of the radius: no point of 20000
  // random ones on it does better.
  Rng rng(11);
  const double got = f(step).norm();
  for (int i = 0; i < 20000; ++i) {
    Eigen::VectorXd v(n);
    for (int j = 0; j < n; ++j) v[j] = rng.normal();
    EXPECT_GE(f(centre + sigma.cwiseProduct(0.5 * v.normalized())).norm(), got - 1e-9);
  }
  answer(model, f);
  EXPECT_DOUBLE_EQ(model.radius(), 1.0);
  EXPECT_LT((model.centre() - step).norm(), 1e-15);  // the step was taken
}

TEST(SubspaceModel, TrustStepIsLevenbergMarquardts) {
  // |dz| = radius and (J^T J + l I) dz = -J^T r for one l > 0: dz is parallel to J^T (J J^T +
  // l)^-1 r, checked through l recovered from one component.
  Eigen::MatrixXd j(2, 3);
  j << 1, 0.5, 0, 0, 2, 1;
  const Eigen::Vector2d r(3, -4);
  const Eigen::VectorXd dz = SubspaceModel::trust_step(j, r, 0.3);
  EXPECT_NEAR(dz.norm(), 0.3, 1e-9);
  // dz = -J^T y with (J J^T + l) y = r: y = -(J J^T)^-1 ... solve y from J^T y = -dz.
  const Eigen::VectorXd y = (j * j.transpose()).ldlt().solve(-j * dz);
  const Eigen::VectorXd l = (r - j * j.transpose() * y).cwiseQuotient(y);
  EXPECT_GT(l[0], 0);
  EXPECT_NEAR(l[0], l[1], 1e-6 * l[0]);
  EXPECT_LT((j.transpose() * y + dz).norm(), 1e-12);
}

TEST(SubspaceModel, WidensWhenTheSubspaceCannotMeetTheTarget) {
  // Three outcome dimensions, two directions: the least-squares step in the subspace, then a
  // zero step; two directions more, all four probed again, and the step lands:
  // 1 + 2 + 1 + 4 + 1 roll-outs.
  const int n = 6, m = 3;
  const Linear f = linear(m, n, 8);
  const Dmp start = [] {
    Dmp d;
    d.dofs = {"x"};
    d.tau = 1;
    d.y0 = Eigen::VectorXd::Zero(1);
    d.g = Eigen::VectorXd::Constant(1, 0.5);
    d.w = Eigen::MatrixXd::Zero(6, 1);
    d.check("");
    return d;
  }();
  const ThetaLayout layout(start, {"w"});
  Recorder world;
  world.outcome = [&](const Eigen::VectorXd& theta) { return f(theta); };
  FunctionEvaluation evaluation = world.evaluation({"a", "b", "c"});
  Search::Options so;
  so.max_rollouts = 100;
  Search search(evaluation, target_of({"a", "b", "c"}, Eigen::Vector3d::Zero()), Goal(1e-9),
                layout.names(), RolloutLog(), so);
  PolicySearchOptions po;
  po.method = PolicyMethod::model;
  po.model.directions = 2;
  po.model.probe = 1;
  po.model.radius = 1e6;
  const PolicySearchResult r = search_policy(start, layout, search, po);
  EXPECT_TRUE(r.reached);
  EXPECT_EQ(r.rollouts, 9);
  EXPECT_EQ(r.updates, 4);  // probes, step, probes, step
  EXPECT_LT(f(layout.get(r.dmp)).norm(), 1e-9);
  EXPECT_LT(r.mean_error, 0);  // no mean to evaluate
}

// A nonlinear outcome through search_policy: r_i = (A theta)_i + c_i |theta|^2 + b_i, a root
// near the start; the search reaches 1e-8 in a few steps, and the same seed gives the same
// roll-outs.
TEST(SubspaceModel, ReachesANonlinearTargetDeterministically) {
  const int n = 10, m = 3;
  const Linear f = linear(m, n, 10);
  const Eigen::Vector3d c(0.5, -0.3, 0.8);
  Dmp start;
  start.dofs = {"x"};
  start.tau = 1;
  start.y0 = Eigen::VectorXd::Zero(1);
  start.g = Eigen::VectorXd::Constant(1, 0.5);
  start.w = Eigen::MatrixXd::Constant(n, 1, 0.2);
  start.check("");
  const ThetaLayout layout(start, {"w"});
  auto learn = [&](long budget) {
    Recorder world;
    world.outcome = [&](const Eigen::VectorXd& theta) -> Eigen::VectorXd {
      return f.a * theta + c * theta.squaredNorm() + 0.3 * f.b;
    };
    FunctionEvaluation evaluation = world.evaluation({"a", "b", "d"});
    Search::Options so;
    so.max_rollouts = budget;
    Search search(evaluation, target_of({"a", "b", "d"}, Eigen::Vector3d::Zero()), Goal(1e-8),
                  layout.names(), RolloutLog(), so);
    PolicySearchOptions po;
    po.method = PolicyMethod::model;
    po.model.probe = 1;  // the scale of this outcome's curvature (sigma_0 = 0.02)
    po.model.radius = 4;
    po.seed = 3;
    const PolicySearchResult r = search_policy(start, layout, search, po);
    return std::pair{r, world.asked};
  };
  const auto [r, asked] = learn(200);
  EXPECT_TRUE(r.reached);
  EXPECT_LE(r.error, 1e-8);
  EXPECT_LT(r.rollouts, 60);  // 45 when written
  EXPECT_EQ(static_cast<long>(asked.size()), r.rollouts);
  const auto [again, asked_again] = learn(200);
  EXPECT_EQ(asked, asked_again);
  // A budget too small: it ends at the budget, with the best roll-out as the result.
  const auto [cut, asked_cut] = learn(5);
  EXPECT_FALSE(cut.reached);
  EXPECT_EQ(cut.rollouts, 5);
  EXPECT_LT(cut.mean_error, 0);
  double best = INFINITY;
  for (const Eigen::VectorXd& theta : asked_cut)
    best = std::min(best, (f.a * theta + c * theta.squaredNorm() + 0.3 * f.b).norm());
  EXPECT_NEAR(cut.error, best, 1e-15);
}

TEST(SubspaceModel, BroydenUpdateIsTheLeastChangeThatMeetsTheSecant) {
  // J' dz = dr (the secant), J' v = J v for v orthogonal to dz, and |J' - J|_F equals
  // |dr - J dz| / |dz|, the least any J' with J' dz = dr can change J (Cauchy-Schwarz).
  Rng rng(21);
  Eigen::MatrixXd j(3, 5);
  Eigen::VectorXd dz(5), dr(3), v(5);
  for (Eigen::Index i = 0; i < j.size(); ++i) j.data()[i] = rng.normal();
  for (int i = 0; i < 5; ++i) dz[i] = rng.normal(), v[i] = rng.normal();
  for (int i = 0; i < 3; ++i) dr[i] = rng.normal();
  v -= dz * (dz.dot(v) / dz.squaredNorm());
  const Eigen::MatrixXd k = SubspaceModel::broyden_update(j, dz, dr);
  EXPECT_LT((k * dz - dr).norm(), 1e-12);
  EXPECT_LT((k * v - j * v).norm(), 1e-12);
  EXPECT_NEAR((k - j).norm(), (dr - j * dz).norm() / dz.norm(), 1e-12);
}

TEST(SubspaceModel, BroydenStepsOnALinearOutcomeNeedNoNewProbes) {
  // A linear outcome far away (radius 0.5 sigma_0): one probe set, then steps of the trust
  // radius only; Broyden keeps the probes' exact Jacobian, the model's a is the centre's
  // residual, and every step is the one that minimises the linear residual at the radius,
  // until the minimum-norm step fits inside it and lands.
  const int n = 4, m = 2;
  Linear f = linear(m, n, 6);
  f.b *= 4;
  const Eigen::VectorXd theta0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(n, 0.1);
  ModelOptions o = whole_space(n, 0.5);
  o.broyden = true;
  SubspaceModel model(theta0, sigma, f(theta0), o, 7);
  answer(model, f);
  const Eigen::MatrixXd exact = f.a * sigma.asDiagonal() * model.basis();
  int steps = 0;
  while (model.centre_error() > 1e-9 && steps < 60) {
    ASSERT_FALSE(model.probing());
    ASSERT_EQ(model.propose().size(), 1u);
    EXPECT_LT((model.jacobian() - exact).norm(), 1e-9);
    EXPECT_LT((model.model_residual() - f(model.centre())).norm(), 1e-12);
    const Eigen::VectorXd centre = model.centre();
    const Eigen::VectorXd du = (model.propose()[0] - centre).cwiseQuotient(sigma);
    const Eigen::VectorXd gn = min_norm(f.a * sigma.asDiagonal(), f(centre));
    if (gn.norm() <= model.radius()) {
      EXPECT_LT((du - gn).norm(), 1e-9);
    } else {
      const Eigen::VectorXd lm = SubspaceModel::trust_step(exact, f(centre), model.radius());
      EXPECT_LT((du - model.basis() * lm).norm(), 1e-9);
    }
    answer(model, f);
    ++steps;
  }
  EXPECT_LE(model.centre_error(), 1e-9);
  EXPECT_GT(steps, 2);
  EXPECT_EQ(model.updates(), steps + 1);  // one probe set
}

TEST(SubspaceModel, BroydenMeetsTheSecantOfANonlinearStep) {
  // r = A theta + c |theta|^2 + b: after a step, the model's Jacobian maps the step (in z)
  // to the observed change of the residual, whether the step was taken or not.
  const int n = 5, m = 3;
  const Linear f = linear(m, n, 12);
  const Eigen::Vector3d c(0.5, -0.3, 0.8);
  auto g = [&](const Eigen::VectorXd& t) -> Eigen::VectorXd {
    return f.a * t + c * t.squaredNorm() + f.b;
  };
  const Eigen::VectorXd theta0 = Eigen::VectorXd::Constant(n, 0.3);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(n, 0.05);
  ModelOptions o = whole_space(n, 6);
  o.broyden = true;
  o.stall = 100;
  SubspaceModel model(theta0, sigma, g(theta0), o, 4);
  auto tell = [&] {
    const std::vector<Eigen::VectorXd> thetas = model.propose();
    std::vector<Eigen::VectorXd> rs;
    for (const Eigen::VectorXd& t : thetas) rs.push_back(g(t));
    model.tell(thetas, rs);
  };
  tell();
  for (int k = 0; k < 4; ++k) {
    ASSERT_FALSE(model.probing());
    const Eigen::VectorXd from = model.centre(), to = model.propose()[0];
    const Eigen::VectorXd dz = model.basis().transpose() * (to - from).cwiseQuotient(sigma);
    tell();
    EXPECT_LT((model.jacobian() * dz - (g(to) - g(from))).norm(), 1e-9);
  }
}

TEST(SubspaceModel, ShrinkScalesTheProbesAndTheRadiusWithTheError) {
  // Three outcome dimensions, two directions (as WidensWhenTheSubspaceCannotMeetTheTarget):
  // the probes, the least-squares step (the error falls), a zero step, so the subspace widens;
  // its probes are H max(e_c / e_0, F) from the centre and the radius is D times the same.
  const int n = 6, m = 3;
  const Linear f = linear(m, n, 8);
  const Eigen::VectorXd theta0 = Eigen::VectorXd::Zero(n);
  const Eigen::VectorXd sigma = Eigen::VectorXd::Constant(n, 0.1);
  for (const double floor : {0.01, 0.99}) {
    ModelOptions o;
    o.directions = 2;
    o.probe = 2;
    o.radius = 1e6;
    o.shrink = floor;
    SubspaceModel model(theta0, sigma, f(theta0), o, 5);
    for (const Eigen::VectorXd& p : model.propose())  // the first set: the full H
      EXPECT_NEAR((p - theta0).cwiseQuotient(sigma).norm(), 2, 1e-12);
    answer(model, f);
    ASSERT_FALSE(model.probing());
    answer(model, f);
    ASSERT_TRUE(model.probing());
    ASSERT_EQ(model.propose().size(), 4u);
    const double ratio = model.centre_error() / f(theta0).norm();
    ASSERT_LT(ratio, 0.99);
    const double scale = std::max(ratio, floor);
    for (const Eigen::VectorXd& p : model.propose())
      EXPECT_NEAR((p - model.centre()).cwiseQuotient(sigma).norm(), 2 * scale, 1e-12);
    EXPECT_NEAR(model.radius(), 1e6 * scale, 1e-6);
  }
}

TEST(SubspaceModel, RejectsBadOptions) {
  const Eigen::VectorXd theta = Eigen::VectorXd::Zero(3), sigma = Eigen::VectorXd::Ones(3);
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(2);
  ModelOptions o;
  o.directions = 0;
  EXPECT_THROW(SubspaceModel(theta, sigma, r, o, 1), Error);
  o = {};
  o.probe = 0;
  EXPECT_THROW(SubspaceModel(theta, sigma, r, o, 1), Error);
  o = {};
  o.radius = -1;
  EXPECT_THROW(SubspaceModel(theta, sigma, r, o, 1), Error);
  o = {};
  o.stall = 0;
  EXPECT_THROW(SubspaceModel(theta, sigma, r, o, 1), Error);
  for (const double shrink : {0.0, -0.5, 1.5}) {
    o = {};
    o.shrink = shrink;
    EXPECT_THROW(SubspaceModel(theta, sigma, r, o, 1), Error);
  }
  EXPECT_THROW(SubspaceModel(theta, Eigen::VectorXd::Zero(3), r, {}, 1), Error);
  EXPECT_THROW(SubspaceModel(theta, sigma, Eigen::VectorXd(0), {}, 1), Error);
  // More directions than parameters: the subspace is the whole space.
  o = {};
  o.directions = 10;
  EXPECT_EQ(SubspaceModel(theta, sigma, r, o, 1).dimension(), 3);
}
