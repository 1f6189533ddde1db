// The Ceres translation unit of the throw planner.
#include "dmptk/world/throw_plan.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/core/table.hpp"

#include "quiet_ceres.hpp"

#include <ceres/ceres.h>

#include <cmath>

namespace dmptk {

namespace {

constexpr double min_jerk_peak = 1.875;  // peak of s'(u) for s = 10u^3 - 15u^4 + 6u^5

struct Family {
  const Chain* chain;
  const ThrowOptions* world;
  const ThrowPlanOptions* options;
  std::array<int, 3> joint;  // chain indices of yaw, shoulder, elbow
  Eigen::VectorXd posture;

  double amplitude(double omega) const { return omega * options->swing_time / min_jerk_peak; }

  // Worst position-limit excess of the swing (the profile is monotone: its ends are the extremes).
  double position_excess(double yaw, double omega, double phi) const {
    const double a = amplitude(omega);
    double worst = 0;
    auto check = [&](int j, double lo, double hi) {
      const ChainJoint& joint_j = chain->joint(j);
      if (!joint_j.position_limited) return;
      worst = std::max({worst, hi - joint_j.upper, joint_j.lower - lo});
    };
    check(joint[0], yaw - options->yaw_swing / 2, yaw + options->yaw_swing / 2);
    check(joint[1], phi - a / 2, phi + a / 2);
    check(joint[2], phi - options->elbow_ratio * a / 2, phi + options->elbow_ratio * a / 2);
    return worst;
  }

  PlaneCrossing land(double yaw, double omega, double phi, Eigen::Vector3d* p = nullptr,
                     Eigen::Vector3d* v = nullptr) const {
    Eigen::VectorXd q = posture, qd = Eigen::VectorXd::Zero(posture.size());
    q[joint[0]] = yaw;
    q[joint[1]] = phi;
    q[joint[2]] = phi;
    qd[joint[0]] = options->yaw_swing * min_jerk_peak / options->swing_time;
    qd[joint[1]] = omega;
    qd[joint[2]] = options->elbow_ratio * omega;
    const Eigen::Vector3d p0 = chain->forward(q).translation();
    const Eigen::Vector3d v0 = chain->jacobian(q).topRows<3>() * qd;
    if (p) *p = p0;
    if (v) *v = v0;
    return plane_crossing(p0, v0, world->flight);
  }

  Trajectory trajectory(double yaw, double omega, double phi) const {
    const double t_end = options->swing_time;
    const auto steps = static_cast<Eigen::Index>(std::llround(t_end / options->sample_dt));
    Trajectory tr;
    for (int j : joint) tr.dofs.push_back(chain->joint_names()[static_cast<std::size_t>(j)]);
    tr.t.resize(steps + 1);
    tr.y.resize(steps + 1, 3);
    tr.yd.resize(steps + 1, 3);
    tr.ydd.resize(steps + 1, 3);
    const double a = amplitude(omega);
    const std::array<double, 3> centre{yaw, phi, phi},
        amp{options->yaw_swing, a, options->elbow_ratio * a};
    for (Eigen::Index i = 0; i <= steps; ++i) {
      const double t = i == steps ? t_end : static_cast<double>(i) * options->sample_dt;
      const double u = t / t_end, u2 = u * u, u3 = u2 * u;
      const double s = u3 * (10 - 15 * u + 6 * u2), sd = 30 * u2 * (1 - 2 * u + u2),
                   sdd = 60 * u * (1 - 3 * u + 2 * u2);
      tr.t[i] = t;
      for (int d = 0; d < 3; ++d) {
        const auto k = static_cast<std::size_t>(d);
        tr.y(i, d) = centre[k] + amp[k] * (s - 0.5);
        tr.yd(i, d) = amp[k] * sd / t_end;
        tr.ydd(i, d) = amp[k] * sdd / (t_end * t_end);
      }
    }
    tr.metadata.emplace_back("release", "0.5");
    return tr;
  }
};

// Residuals: landing minus target (m), [angle minus target angle (rad)], 100 x position-limit
// excess.
struct PlanResidual {
  const Family* family;
  Eigen::Vector2d target;
  std::optional<double> angle;
  double fixed_phi;

  bool operator()(double const* const* x, double* r) const {
    const double yaw = x[0][0], omega = x[0][1], phi = angle ? x[0][2] : fixed_phi;
    Eigen::Vector3d p0, v0;
    const PlaneCrossing c = family->land(yaw, omega, phi, &p0, &v0);
    Eigen::Vector2d at;
    double slope = 0;
    if (c.found) {
      at = c.position.head<2>();
      slope = c.angle;
    } else {  // never comes down through the plane: steer by the apex
      const double t_apex = std::max(0.0, v0.z() / family->world->flight.gravity);
      at = (p0 + v0 * t_apex).head<2>();
    }
    r[0] = at.x() - target.x();
    r[1] = at.y() - target.y();
    int k = 2;
    if (angle) r[k++] = slope - *angle;
    r[k] = 100 * family->position_excess(yaw, omega, phi);
    return true;
  }
};

}  // namespace

void check(const ThrowPlanOptions& options) {
  if (!(options.swing_time > 0) || !(options.sample_dt > 0) ||
      options.sample_dt > options.swing_time / 4)
    throw_usage("the swing time must be positive and at least 4 samples long");
  const double half_steps = options.swing_time / options.sample_dt / 2;
  if (!(half_steps <= 5e6))
    throw_usage("the swing time would give more than 10^7 samples at this " +
                parameter("dt", "sample interval"));
  if (std::abs(half_steps - std::round(half_steps)) > 1e-9)
    throw_usage(
        "the swing time must be an even number of sample steps, so that the release is a sample");
}

PlannedThrow plan_throw(const Chain& chain, const ThrowOptions& world,
                        const Eigen::Vector2d& target, std::optional<double> angle,
                        const ThrowPlanOptions& options) {
  check(options);
  Family family{&chain, &world, &options, {}, {}};
  for (int k = 0; k < 3; ++k) {
    const auto ku = static_cast<std::size_t>(k);
    family.joint[ku] = chain.index(options.joints[ku]);
    if (family.joint[ku] < 0)
      throw_usage("the robot has no joint '" + options.joints[ku] + "' to throw with (see " +
                  parameter("joints", "the joints") + ")");
  }
  family.posture = world.posture.size() ? world.posture : Eigen::VectorXd::Zero(chain.dof());
  if (family.posture.size() != chain.dof())
    throw_usage("the posture has " + std::to_string(family.posture.size()) + " values for " +
                std::to_string(chain.dof()) + " joints");

  // Bounds: yaw and phi within the joints' position limits, omega within both velocity limits.
  const ChainJoint &yaw_joint = chain.joint(family.joint[0]),
                   &shoulder = chain.joint(family.joint[1]), &elbow = chain.joint(family.joint[2]);
  double omega_max = 20;
  if (shoulder.velocity > 0) omega_max = std::min(omega_max, shoulder.velocity);
  if (elbow.velocity > 0)
    omega_max = std::min(omega_max, elbow.velocity / std::abs(options.elbow_ratio));

  detail::quiet_ceres();
  PlanResidual residual{&family, target, angle, options.release_pitch};
  const int n_params = angle ? 3 : 2;
  double best_cost = INFINITY;
  std::array<double, 3> best{};
  for (double start_fraction : {0.6, 0.3, 0.9}) {
    std::array<double, 3> x{std::atan2(target.y(), target.x()), start_fraction * omega_max,
                            options.release_pitch};
    ceres::Problem problem;
    auto* cost = new ceres::DynamicNumericDiffCostFunction<PlanResidual, ceres::CENTRAL>(
        new PlanResidual(residual), ceres::TAKE_OWNERSHIP);
    cost->AddParameterBlock(n_params);
    cost->SetNumResiduals(n_params + 1);
    problem.AddResidualBlock(cost, nullptr, x.data());
    if (yaw_joint.position_limited) {
      problem.SetParameterLowerBound(x.data(), 0, yaw_joint.lower);
      problem.SetParameterUpperBound(x.data(), 0, yaw_joint.upper);
    }
    problem.SetParameterLowerBound(x.data(), 1, 1e-3);
    problem.SetParameterUpperBound(x.data(), 1, omega_max);
    if (angle && shoulder.position_limited) {
      problem.SetParameterLowerBound(x.data(), 2, shoulder.lower);
      problem.SetParameterUpperBound(x.data(), 2, shoulder.upper);
    }
    ceres::Solver::Options solver;
    solver.max_num_iterations = 200;
    solver.function_tolerance = 1e-16;
    solver.parameter_tolerance = 1e-14;
    solver.gradient_tolerance = 1e-16;
    solver.logging_type = ceres::SILENT;
    ceres::Solver::Summary summary;
    ceres::Solve(solver, &problem, &summary);
    if (summary.final_cost < best_cost) {
      best_cost = summary.final_cost;
      best = x;
    }
    if (best_cost < 1e-20) break;
  }

  PlannedThrow plan;
  plan.yaw = best[0];
  plan.omega = best[1];
  plan.phi = angle ? best[2] : options.release_pitch;
  plan.trajectory = family.trajectory(plan.yaw, plan.omega, plan.phi);
  ThrowOptions execute = world;
  execute.release = -1;  // the trajectory's own release metadata
  execute.posture = family.posture;
  plan.outcome = simulate_throw(chain, plan.trajectory, execute);
  const PlaneCrossing& c = plan.outcome.crossing;
  const double miss = c.found ? (c.position.head<2>() - target).norm() : INFINITY;
  const bool angle_ok = !angle || std::abs(c.angle - *angle) <= options.tolerance;
  if (!(miss <= options.tolerance) || !angle_ok || plan.outcome.limit_position > 0 ||
      plan.outcome.limit_velocity > 0) {
    std::string message = "no throw of the family hits (";
    message.append(format_number(target.x())).append(", ").append(format_number(target.y()));
    if (angle) message.append(", angle ").append(format_number(*angle));
    message.append(") within the joint limits; best landing ");
    if (c.found)
      message.append("(")
          .append(format_number(c.position.x()))
          .append(", ")
          .append(format_number(c.position.y()))
          .append("), angle ")
          .append(format_number(c.angle));
    else
      message.append("none (the ball does not come down through the plane)");
    throw_data("", message);
  }
  return plan;
}

}  // namespace dmptk
