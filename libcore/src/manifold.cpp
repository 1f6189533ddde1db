#include "dmptk/manifold.hpp"

#include "dmptk/error.hpp"
#include "dmptk/hull.hpp"
#include "dmptk/io.hpp"

#include <Eigen/QR>

#include <cmath>
#include <limits>

namespace dmptk {

ManifoldResult learn_on_manifold(const Generalizer& generalizer, const Eigen::MatrixXd& domain,
                                 const std::vector<std::string>& names, const Eigen::VectorXd& initial,
                                 Rollouts& rollouts, const ManifoldOptions& o,
                                 const std::function<void(const std::string&)>& progress) {
  const Eigen::Index dims = initial.size();
  const Target& target = rollouts.target();
  // Query and target in the same space: each query name is a target column.
  std::vector<int> column_of(static_cast<std::size_t>(dims), -1);
  bool same_space = static_cast<Eigen::Index>(target.columns.size()) == dims;
  for (Eigen::Index i = 0; i < dims && same_space; ++i) {
    for (std::size_t c = 0; c < target.columns.size(); ++c)
      if (target.columns[c] == names[static_cast<std::size_t>(i)]) column_of[static_cast<std::size_t>(i)] = static_cast<int>(c);
    same_space = column_of[static_cast<std::size_t>(i)] >= 0;
  }
  if (o.method == ManifoldMethod::const_rate && !same_space)
    throw_usage("--method const needs a target over the query's own quantities (" + [&] {
      std::string n;
      for (const auto& s : names) n += (n.empty() ? "" : ",") + s;
      return n;
    }() + "); use secant or fd");
  const Eigen::VectorXd range = query_scale(domain);

  ManifoldResult best;
  best.error = std::numeric_limits<double>::infinity();
  bool done = false;
  Goal goal(o.precision, o.success);
  Integrator integrator;
  auto run = [&](const Eigen::VectorXd& q) {
    Generalized g = generalizer.query(q);
    const Dmp dmp = g.dmp;
    const Rollouts::Result r = rollouts.roll_out(q, [&] { return movement_table(integrator, dmp, o.dt); });
    ++best.rollouts;
    const bool success = goal.reached(rollouts, r);
    if (becomes_result(success, r.error, best.reached, best.error)) {
      best.query = q;
      best.dmp = dmp;
      best.error = r.error;
      best.reached = success;
    }
    if (success || best.rollouts >= o.max_rollouts) done = true;
    if (progress) {
      std::string text = "roll-out ";
      text.append(std::to_string(rollouts.count())).append(r.replayed ? " (from the log)" : "").append(": q =");
      for (Eigen::Index i = 0; i < q.size(); ++i) text.append(" ").append(format_number(q[i]));
      text.append(", error ").append(format_number(r.error)).append(success ? ", reached" : "");
      progress(text);
    }
    return r;
  };
  auto in_domain = [&](const Eigen::VectorXd& q) { return project_to_hull(domain, q); };

  Eigen::VectorXd q = in_domain(initial);
  Rollouts::Result r = run(q);
  if (done) return best;

  if (o.method == ManifoldMethod::const_rate) {
    while (!done) {
      Eigen::VectorXd e(dims);
      const Eigen::VectorXd measured = rollouts.targeted(r.outcome);
      for (Eigen::Index i = 0; i < dims; ++i) {
        const int c = column_of[static_cast<std::size_t>(i)];
        e[i] = target.values[c] - measured[c];
      }
      q = in_domain(q + o.rate * e);  // eq. (14)
      ++best.updates;
      r = run(q);
    }
  } else if (o.method == ManifoldMethod::secant) {
    const auto outputs = static_cast<Eigen::Index>(target.columns.size());
    Eigen::MatrixXd jacobian = Eigen::MatrixXd::Zero(outputs, dims);
    Eigen::VectorXd measured = rollouts.targeted(r.outcome);
    if (same_space) {
      for (Eigen::Index i = 0; i < dims; ++i) jacobian(column_of[static_cast<std::size_t>(i)], i) = 1;
    } else {
      for (Eigen::Index i = 0; i < dims && !done; ++i) {  // one finite-difference roll-out per dimension
        Eigen::VectorXd step = Eigen::VectorXd::Zero(dims);
        step[i] = o.perturbation * range[i];
        Eigen::VectorXd probe = in_domain(q + step);
        if ((probe - q).norm() < 1e-12) probe = in_domain(q - step);
        if ((probe - q).norm() < 1e-12) continue;  // the hull has no extent here: no information
        const Rollouts::Result rp = run(probe);
        jacobian.col(i) = (rollouts.targeted(rp.outcome) - measured) / (probe - q).squaredNorm() * (probe[i] - q[i]);
      }
    }
    const Eigen::VectorXd root_weights = target.weights.cwiseSqrt();
    while (!done) {
      // The step that makes the weighted error vanish under the present Jacobian.
      const Eigen::VectorXd residual = root_weights.cwiseProduct(target.values - measured);
      const Eigen::MatrixXd weighted = root_weights.asDiagonal() * jacobian;
      const Eigen::VectorXd dq = weighted.completeOrthogonalDecomposition().solve(residual);
      const Eigen::VectorXd next = in_domain(q + dq);
      if ((next - q).norm() <= 1e-12 * std::max(1.0, range.norm())) break;  // it cannot move: stop
      ++best.updates;
      const Rollouts::Result rn = run(next);
      const Eigen::VectorXd measured_next = rollouts.targeted(rn.outcome);
      const Eigen::VectorXd step = next - q;
      if (step.squaredNorm() > 0)  // Broyden's update
        jacobian += (measured_next - measured - jacobian * step) * step.transpose() / step.squaredNorm();
      q = next;
      measured = measured_next;
      r = rn;
    }
  } else {  // fd, eqs. (10)-(12)
    double alpha = o.rate;
    while (!done) {
      // Central differences of the reward over the axis perturbations dq_i.
      Eigen::MatrixXd dQ(dims, dims);
      Eigen::VectorXd dJ(dims);
      for (Eigen::Index i = 0; i < dims && !done; ++i) {
        Eigen::VectorXd step = Eigen::VectorXd::Zero(dims);
        step[i] = o.perturbation * range[i];
        const Eigen::VectorXd plus = in_domain(q + step), minus = in_domain(q - step);
        const double r_plus = run(plus).reward;
        if (done) break;
        const double r_minus = run(minus).reward;
        dQ.row(i) = (plus - minus).transpose();
        dJ[i] = r_plus - r_minus;
      }
      if (done) break;
      const Eigen::VectorXd gradient = dQ.completeOrthogonalDecomposition().solve(dJ);  // eq. (12)
      // alpha_m: the step that would bring the error to zero if it fell along
      // the gradient at its present slope: error / |grad error|, with
      // grad error = (de/dr) grad r from the reward's shape.
      const double error = r.error;
      const double de_dr = target.reward_scale * (target.reward_shape == Target::Reward::exp ? -1 / r.reward : -1 / (r.reward * r.reward));
      const Eigen::VectorXd grad_error = de_dr * gradient;
      if (!(grad_error.squaredNorm() > 0)) break;
      const Eigen::VectorXd next = in_domain(q - alpha * error * grad_error / grad_error.squaredNorm());
      ++best.updates;
      const Rollouts::Result rn = run(next);
      if (rn.error < r.error) {
        q = next;
        r = rn;
        alpha = std::min(o.rate, 2 * alpha);
      } else {
        alpha /= 2;  // overshoot: a shorter step from the same q next time
      }
    }
  }
  return best;
}

}  // namespace dmptk
