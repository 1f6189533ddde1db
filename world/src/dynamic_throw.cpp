// The MuJoCo translation unit.
#include "dmptk/world/dynamic_throw.hpp"

#include "dmptk/core/differentiate.hpp"
#include "dmptk/core/error.hpp"
#include "mujoco_model.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <mutex>

namespace dmptk {

namespace {

using mujoco::DataPtr;
using mujoco::hermite;
using mujoco::hermite_rate;
using mujoco::id;
using mujoco::load;
using mujoco::ModelPtr;

// The motion's ball after the release from the flight (linear between its
// steps; at the crossing it ends), then the flight's remaining steps.
void attach_flight(DynamicThrowOutcome& out, double t_release) {
  std::vector<FlightSample> flight = out.flight;
  const PlaneCrossing& c = out.outcome.crossing;
  if (c.found && !flight.empty()) flight.back() = {c.time, c.position, c.velocity};
  if (flight.empty() || out.motion.empty()) return;
  auto ball_at = [&](double tf) -> Eigen::Vector3d {
    if (tf >= flight.back().t) return flight.back().p;
    auto after = std::upper_bound(flight.begin(), flight.end(), tf,
                                  [](double x, const FlightSample& f) { return x < f.t; });
    if (after == flight.begin()) return flight.front().p;
    const FlightSample& a = *(after - 1);
    const double u = (tf - a.t) / (after->t - a.t);
    return (1 - u) * a.p + u * after->p;
  };
  for (ThrowSample& m : out.motion)
    if (m.t >= t_release) m.ball = ball_at(m.t - t_release);
  const ThrowSample last = out.motion.back();
  for (const FlightSample& f : flight)
    if (t_release + f.t > last.t + 1e-12) out.motion.push_back({t_release + f.t, last.q, f.p});
}

bool diverged(const mjData* d) {
  return d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
         d->warning[mjWARN_BADQVEL].number > 0;
}

}  // namespace

struct DynamicWorld::State {
  Chain chain;
  MjcfOptions options;
  ModelPtr plant_model, control_model, flight_model;
  DataPtr plant, control, flight;
  std::vector<int> qpos, dof, actuator;  // plant addresses of the chain's joints
  std::vector<int> control_qpos, control_dof;
  int ball_qpos = 0, ball_dof = 0, ball_body = 0, tip_body = 0, grip = 0;
};

DynamicWorld::DynamicWorld(const Chain& chain, const MjcfOptions& options,
                           const std::string& source)
    : s_(std::make_unique<State>()) {
  if (!(options.timestep > 0 && options.timestep <= 0.1))
    throw_usage("the control period must be from 0 to 0.1 s");
  if (!(options.grip_time_constant >= 2 * options.timestep))
    throw_usage("the grip's time constant must be at least two control periods");
  State& s = *s_;
  s.chain = chain;
  s.options = options;
  s.plant_model = load(throwing_mjcf(chain, MjcfRole::plant, options, source), "plant.xml", source);
  s.control_model =
      load(throwing_mjcf(chain, MjcfRole::controller, options, source), "controller.xml", source);
  s.flight_model = load(flight_mjcf(options.ball, 1e-3, options.gravity), "flight.xml", source);
  s.plant.reset(mj_makeData(s.plant_model.get()));
  s.control.reset(mj_makeData(s.control_model.get()));
  s.flight.reset(mj_makeData(s.flight_model.get()));
  if (!s.plant || !s.control || !s.flight) throw_data(source, "MuJoCo cannot allocate its data");
  const mjModel* pm = s.plant_model.get();
  const mjModel* cm = s.control_model.get();
  for (const std::string& name : chain.joint_names()) {
    const int pj = id(pm, mjOBJ_JOINT, name), cj = id(cm, mjOBJ_JOINT, name);
    s.qpos.push_back(pm->jnt_qposadr[pj]);
    s.dof.push_back(pm->jnt_dofadr[pj]);
    s.actuator.push_back(id(pm, mjOBJ_ACTUATOR, name));
    s.control_qpos.push_back(cm->jnt_qposadr[cj]);
    s.control_dof.push_back(cm->jnt_dofadr[cj]);
  }
  const int ball_joint = id(pm, mjOBJ_JOINT, "ball");
  s.ball_qpos = pm->jnt_qposadr[ball_joint];
  s.ball_dof = pm->jnt_dofadr[ball_joint];
  s.ball_body = id(pm, mjOBJ_BODY, "ball");
  s.tip_body = id(pm, mjOBJ_BODY, chain.tip());
  s.grip = id(pm, mjOBJ_EQUALITY, "grip");
}

DynamicWorld::~DynamicWorld() = default;
DynamicWorld::DynamicWorld(DynamicWorld&&) noexcept = default;
DynamicWorld& DynamicWorld::operator=(DynamicWorld&&) noexcept = default;

const Chain& DynamicWorld::chain() const { return s_->chain; }
const MjcfOptions& DynamicWorld::model_options() const { return s_->options; }

DynamicThrowOutcome DynamicWorld::simulate(const Trajectory& tr, const DynamicThrowOptions& o) {
  State& s = *s_;
  const Chain& chain = s.chain;
  const int dof = chain.dof();
  const std::vector<int> column_of = joint_columns(chain, tr);
  const ThrowOptions& w = o.world;
  if (w.posture.size() != 0 && w.posture.size() != dof)
    throw_usage("the posture has " + std::to_string(w.posture.size()) + " values for " +
                std::to_string(dof) + " joints");
  if (w.joint_offset.size() != 0 && w.joint_offset.size() != dof)
    throw_usage("the joint offset has " + std::to_string(w.joint_offset.size()) + " values for " +
                std::to_string(dof) + " joints");
  if (!(o.bandwidth > 0 && o.bandwidth * s.options.timestep <= 1))
    throw_usage("the controller's bandwidth must be positive and at most the control rate");
  if (!(o.flight_step > 0 && o.flight_step <= 0.1))
    throw_usage("the flight step must be from 0 to 0.1 s");
  const double release = release_fraction(tr, w.release);
  const Eigen::VectorXd offset =
      w.joint_offset.size() ? w.joint_offset : Eigen::VectorXd::Zero(dof);
  const Eigen::VectorXd posture = w.posture.size() ? w.posture : Eigen::VectorXd::Zero(dof);

  const Eigen::Index n = tr.samples();
  Eigen::MatrixXd velocity = tr.yd, acceleration = tr.ydd;
  if (velocity.size() == 0 || acceleration.size() == 0) {
    Eigen::MatrixXd v, a;
    differentiate(tr.t, tr.y, DifferentiatorOptions{}, v, a);
    if (velocity.size() == 0) velocity = v;
    if (acceleration.size() == 0) acceleration = a;
  }
  const double duration = tr.t[n - 1] - tr.t[0];
  const double t_release = release * duration + o.release_delay;  // after the first sample
  if (!(t_release >= 0 && std::isfinite(t_release)))
    throw_data("", "the gripper opens before the trajectory's first sample");

  // The command at time t after the first sample.
  Eigen::Index k = 0;
  Eigen::VectorXd q_cmd(dof), qd_cmd(dof), qdd_cmd(dof);
  auto command = [&](double t) {
    q_cmd = posture;
    qd_cmd.setZero();
    qdd_cmd.setZero();
    const double at = tr.t[0] + t;
    const bool after = t > duration;
    while (k + 2 < n && tr.t[k + 1] < at) ++k;
    const double h = tr.t[k + 1] - tr.t[k];
    const double u = std::clamp((at - tr.t[k]) / h, 0.0, 1.0);
    for (int j = 0; j < dof; ++j) {
      const int c = column_of[static_cast<std::size_t>(j)];
      if (c < 0) continue;
      if (after) {
        q_cmd[j] = tr.y(n - 1, c);
        continue;
      }
      const double y0 = tr.y(k, c), y1 = tr.y(k + 1, c), v0 = velocity(k, c),
                   v1 = velocity(k + 1, c);
      q_cmd[j] = hermite(u, h, y0, v0, y1, v1);
      qd_cmd[j] = hermite_rate(u, h, y0, v0, y1, v1);
      qdd_cmd[j] = (1 - u) * acceleration(k, c) + u * acceleration(k + 1, c);
    }
  };

  mjModel* pm = s.plant_model.get();
  mjData* pd = s.plant.get();
  const mjModel* cm = s.control_model.get();
  mjData* cd = s.control.get();
  const double h = s.options.timestep;
  mj_resetData(pm, pd);
  mj_resetData(cm, cd);
  pm->opt.timestep = h;
  pm->eq_active[s.grip] = 1;

  // Initial state: the commanded one (plus the encoders' offset), the ball in the hand.
  command(0);
  for (int j = 0; j < dof; ++j) {
    pd->qpos[s.qpos[j]] = q_cmd[j] + offset[j];
    pd->qvel[s.dof[j]] = qd_cmd[j];
  }
  mj_forward(pm, pd);
  {
    std::vector<mjtNum> jacp(3 * static_cast<std::size_t>(pm->nv)),
        jacr(3 * static_cast<std::size_t>(pm->nv));
    mj_jacBody(pm, pd, jacp.data(), jacr.data(), s.tip_body);
    Eigen::Map<const Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor>> Jp(jacp.data(), 3,
                                                                                   pm->nv),
        Jr(jacr.data(), 3, pm->nv);
    Eigen::Map<const Eigen::VectorXd> qvel(pd->qvel, pm->nv);
    const Eigen::Vector3d v = Jp * qvel, omega = Jr * qvel;
    Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> R(pd->xmat + 9 * s.tip_body);
    const Eigen::Vector3d omega_local = R.transpose() * omega;
    for (int i = 0; i < 3; ++i) {
      pd->qpos[s.ball_qpos + i] = pd->xpos[3 * s.tip_body + i];
      pd->qvel[s.ball_dof + i] = v[i];
      pd->qvel[s.ball_dof + 3 + i] = omega_local[i];
    }
    for (int i = 0; i < 4; ++i) pd->qpos[s.ball_qpos + 3 + i] = pd->xquat[4 * s.tip_body + i];
  }
  mj_forward(pm, pd);

  DynamicThrowOutcome out;
  const double kp = o.bandwidth * o.bandwidth, kd = 2 * o.bandwidth;
  long steps = 0, limited = 0;
  double t = 0;
  bool released = false;
  auto hold = [&] {
    Eigen::Map<const Eigen::Vector3d> hand(pd->xpos + 3 * s.tip_body),
        ball(pd->xpos + 3 * s.ball_body);
    out.hold_error = std::max(out.hold_error, (hand - ball).norm());
  };
  auto record = [&] {
    if (!o.record_motion) return;
    ThrowSample sample;
    sample.t = t;
    sample.q.resize(dof);
    for (int j = 0; j < dof; ++j) sample.q[j] = pd->qpos[s.qpos[j]];
    // (from qpos alone: the free joint's position is the ball's centre; nothing
    // computed here may touch the simulation's state)
    for (int i = 0; i < 3; ++i) sample.ball[i] = pd->qpos[s.ball_qpos + i];
    out.motion.push_back(std::move(sample));
  };
  record();
  auto control_step = [&](double dt) {
    command(t);
    for (int j = 0; j < dof; ++j) {
      const double qm = pd->qpos[s.qpos[j]] - offset[j], qdm = pd->qvel[s.dof[j]];
      out.tracking_error = std::max(out.tracking_error, std::abs(qm - q_cmd[j]));
      cd->qpos[s.control_qpos[j]] = qm;
      cd->qvel[s.control_dof[j]] = qdm;
      cd->qacc[s.control_dof[j]] = qdd_cmd[j] + kp * (q_cmd[j] - qm) + kd * (qd_cmd[j] - qdm);
    }
    mj_inverse(cm, cd);
    bool at_limit = false;
    for (int j = 0; j < dof; ++j) {
      double tau = cd->qfrc_inverse[s.control_dof[j]];
      if (s.options.torque_limits) {
        const double limit = chain.joint(j).effort;
        if (std::abs(tau) >= limit) {
          tau = std::clamp(tau, -limit, limit);
          at_limit = true;
        }
      }
      pd->ctrl[s.actuator[j]] = tau;
    }
    limited += at_limit;
    ++steps;
    pm->opt.timestep = dt;
    mj_step(pm, pd);
    pm->opt.timestep = h;
    if (!released) hold();  // positions of the step's start, as mj_step computed them
    if (pd->warning[mjWARN_CNSTRFULL].number > 0)  // mjcf.cpp's size() would drop rows
      throw_data("", "internal: more constraint rows than the MuJoCo model was sized for");
    t += dt;
    record();
    for (int j = 0; j < dof; ++j) {
      const ChainJoint& joint = chain.joint(j);
      const double q = pd->qpos[s.qpos[j]], qd = pd->qvel[s.dof[j]];
      if (!std::isfinite(q) || !std::isfinite(qd) || diverged(pd))
        throw_data("", "the dynamic simulation diverged at t = " + std::to_string(t) +
                           " s (joint '" + joint.name + "')");
      if (joint.position_limited)
        out.outcome.limit_position =
            std::max({out.outcome.limit_position, q - joint.upper, joint.lower - q});
      if (joint.velocity > 0)
        out.outcome.limit_velocity =
            std::max(out.outcome.limit_velocity, std::abs(qd) - joint.velocity);
    }
  };
  while (!released) {
    const double left = t_release - t;
    if (left > h * (1 + 1e-9)) {
      control_step(h);
      continue;
    }
    if (left > 1e-12) control_step(left);
    mj_kinematics(pm, pd);
    hold();
    for (int i = 0; i < 3; ++i) {
      out.outcome.release_position[i] = pd->qpos[s.ball_qpos + i];
      out.outcome.release_velocity[i] = pd->qvel[s.ball_dof + i];
    }
    out.held_until = t;
    pm->eq_active[s.grip] = 0;
    released = true;
  }
  while (t < duration - 1e-12) control_step(std::min(h, duration - t));
  pm->eq_active[s.grip] = 1;
  out.outcome.release_time = t_release;
  out.torque_limited = steps ? static_cast<double>(limited) / static_cast<double>(steps) : 0.0;
  out.left_limits = out.outcome.limit_position > 0;
  if (!out.outcome.release_position.allFinite() || !out.outcome.release_velocity.allFinite())
    throw_data("", "the release state is not finite");

  // The flight: the ball alone, RK4.
  const mjModel* fm = s.flight_model.get();
  mjModel* fm_mutable = s.flight_model.get();
  mjData* fd = s.flight.get();
  fm_mutable->opt.timestep = o.flight_step;
  mj_resetData(fm, fd);
  const FlightOptions& f = w.flight;
  fm_mutable->opt.gravity[2] = -f.gravity;
  for (int i = 0; i < 3; ++i) {
    fd->qpos[i] = out.outcome.release_position[i];
    fd->qvel[i] = out.outcome.release_velocity[i];
  }
  const double drag = f.drag ? f.ball.drag_constant() : 0.0;
  const double mass = fm->body_mass[1];
  Eigen::Vector3d p = out.outcome.release_position, v = out.outcome.release_velocity;
  double tf = 0;
  const bool keep_flight = o.record_flight || o.record_motion;
  if (keep_flight) out.flight.push_back({0, p, v});
  PlaneCrossing& c = out.outcome.crossing;
  while (tf < f.max_time) {
    if (f.drag)
      for (int i = 0; i < 3; ++i) fd->xfrc_applied[6 + i] = -mass * drag * v.norm() * v[i];
    mj_step(fm, fd);
    const Eigen::Vector3d p1(fd->qpos[0], fd->qpos[1], fd->qpos[2]),
        v1(fd->qvel[0], fd->qvel[1], fd->qvel[2]);
    if (!p1.allFinite() || !v1.allFinite() || diverged(fd))
      throw_data("", "the flight is not finite (is the drag too strong?)");
    if (p.z() > f.plane_height && p1.z() <= f.plane_height) {
      double lo = 0, hi = 1;  // bisection on the Hermite interpolant of z
      for (int it = 0; it < 60; ++it) {
        const double mid = 0.5 * (lo + hi);
        (hermite(mid, o.flight_step, p.z(), v.z(), p1.z(), v1.z()) > f.plane_height ? lo : hi) =
            mid;
      }
      const double u = 0.5 * (lo + hi);
      c.found = true;
      c.time = tf + u * o.flight_step;
      for (int i = 0; i < 3; ++i) {
        c.position[i] = hermite(u, o.flight_step, p[i], v[i], p1[i], v1[i]);
        c.velocity[i] = hermite_rate(u, o.flight_step, p[i], v[i], p1[i], v1[i]);
      }
      c.position.z() = f.plane_height;
      c.angle = std::atan2(c.velocity.z(), c.velocity.head<2>().norm());
    }
    tf += o.flight_step;
    p = p1;
    v = v1;
    if (keep_flight) out.flight.push_back({tf, p, v});
    if (c.found) break;
  }
  out.outcome.landed = c.found;
  if (o.record_motion) attach_flight(out, t_release);
  if (!o.record_flight) out.flight.clear();
  return out;
}

Eigen::Vector3d flight_position(const std::vector<FlightSample>& flight, double s) {
  if (flight.empty()) throw_data("", "internal: no recorded flight");
  if (flight.size() == 1 || s <= flight.front().t) return flight.front().p;
  if (s >= flight.back().t) return flight.back().p;
  const auto after = std::upper_bound(flight.begin(), flight.end(), s,
                                      [](double t, const FlightSample& f) { return t < f.t; });
  const FlightSample& a = *(after - 1);
  const FlightSample& b = *after;
  const double h = b.t - a.t, u = (s - a.t) / h;
  Eigen::Vector3d p;
  for (int i = 0; i < 3; ++i) p[i] = hermite(u, h, a.p[i], a.v[i], b.p[i], b.v[i]);
  return p;
}

MujocoInspection inspect_mujoco(const std::string& xml, const std::string& file_name,
                                const Eigen::VectorXd& q) {
  ModelPtr m = load(xml, file_name, file_name);
  DataPtr d(mj_makeData(m.get()));
  if (!d) throw_data(file_name, "MuJoCo cannot allocate its data");
  if (q.size() > m->nq) throw_data(file_name, "internal: more joint values than the model has");
  for (Eigen::Index i = 0; i < q.size(); ++i) d->qpos[i] = q[i];
  mj_forward(m.get(), d.get());
  MujocoInspection r;
  for (int b = 0; b < m->nbody; ++b) r.mass += m->body_mass[b];
  std::vector<mjtNum> full(static_cast<std::size_t>(m->nv) * static_cast<std::size_t>(m->nv));
  mj_fullM(m.get(), full.data(), d->qM);
  const Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> M(
      full.data(), m->nv, m->nv);
  r.inertia = M.topLeftCorner(q.size(), q.size());
  for (int j = 0; j < m->njnt; ++j) {
    const char* name = mj_id2name(m.get(), mjOBJ_JOINT, j);
    r.joints.emplace_back(name ? name : "");
  }
  return r;
}

}  // namespace dmptk
