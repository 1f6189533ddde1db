// The MuJoCo ball in a cup (cup_mujoco.hpp).
#include "dmptk/world/cup_mujoco.hpp"

#include "mujoco_model.hpp"

#include "dmptk/core/differentiate.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"

#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <sstream>

namespace dmptk {

namespace {

using mujoco::DataPtr;
using mujoco::hermite;
using mujoco::hermite_rate;
using mujoco::id;
using mujoco::ModelPtr;

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void check(const MujocoCupWorld& w) {
  const CupWorld& c = w.cup;
  if (!(c.rope > 0) || !std::isfinite(c.rope)) throw_usage("the rope length must be positive");
  if (!(c.ball_radius > 0 && c.wall_radius > 0 && c.rim_half_width > c.wall_radius &&
        c.bottom_half_width > 0 && c.bottom_depth > c.wall_depth && c.wall_depth > 0))
    throw_usage("the cup's dimensions must be positive and its bottom below its walls");
  if (!(w.density > 0 && w.force_limit > 0 && w.bandwidth > 0 && w.timestep > 0 &&
        w.timestep <= 0.01 && w.bandwidth * w.timestep <= 1))
    throw_usage(
        "density, force limit and bandwidth must be positive, the step at most 0.01 s "
        "and 1/bandwidth");
  if (!(w.string_time_constant >= 2 * w.timestep && w.contact_time_constant >= 2 * w.timestep))
    throw_usage("the string's and the contacts' time constants must be at least two steps");
  if (w.segments < 6 || w.segments > 256) throw_usage("the cup needs 6 to 256 segments");
  if (!(w.rest_speed >= 0) || !std::isfinite(w.initial_angle))
    throw_usage("the rest speed must not be negative and the start angle finite");
}

}  // namespace

std::string cup_mjcf(const MujocoCupWorld& w, bool picture) {
  check(w);
  const CupWorld& c = w.cup;
  std::ostringstream o;
  o << "<mujoco model=\"dmptk-cup\">\n"
    << "  <option timestep=\"" << num(w.timestep) << "\" gravity=\"0 0 " << num(-c.gravity)
    << "\" integrator=\"Euler\"" << (picture ? "" : " collision=\"predefined\"") << "/>\n"
    << "  <default>\n    <geom density=\"" << num(w.density) << "\" solref=\""
    << num(w.contact_time_constant) << " 1\"";
  if (picture) o << " contype=\"0\" conaffinity=\"0\" rgba=\"0.2 0.45 0.75 1\"";
  o << "/>\n  </default>\n";
  if (picture)
    o << "  <visual>\n    <headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.5 0.5 0.5\"/>\n"
      << "  </visual>\n  <asset>\n"
      << "    <texture name=\"wall\" type=\"2d\" builtin=\"checker\" rgb1=\"0.8 0.82 0.85\""
      << " rgb2=\"0.68 0.7 0.75\" width=\"64\" height=\"64\"/>\n"
      << "    <material name=\"wall\" texture=\"wall\" texrepeat=\"30 30\"/>\n  </asset>\n";
  o << "  <worldbody>\n";
  if (picture)
    o << "    <geom name=\"backdrop\" type=\"plane\" pos=\"0 1 0\" zaxis=\"0 -1 0\""
      << " size=\"3 3 0.1\" material=\"wall\" rgba=\"1 1 1 1\"/>\n";
  o << "    <body name=\"cup\">\n"
    << "      <joint name=\"cup_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
    << "      <joint name=\"cup_z\" type=\"slide\" axis=\"0 0 1\"/>\n";
  auto capsule = [&](const char* part, int k, const Eigen::Vector3d& a, const Eigen::Vector3d& b) {
    o << "      <geom name=\"" << part << k << "\" type=\"capsule\" size=\"" << num(c.wall_radius)
      << "\" fromto=\"" << num(a.x()) << " " << num(a.y()) << " " << num(a.z()) << " " << num(b.x())
      << " " << num(b.y()) << " " << num(b.z()) << "\"/>\n";
  };
  for (int k = 0; k < w.segments; ++k) {
    const double angle = 2 * std::numbers::pi * k / w.segments;
    const Eigen::Vector3d dir(std::cos(angle), std::sin(angle), 0);
    const Eigen::Vector3d rim = c.rim_half_width * dir,
                          knee = rim - Eigen::Vector3d(0, 0, c.wall_depth),
                          foot = c.bottom_half_width * dir - Eigen::Vector3d(0, 0, c.bottom_depth);
    capsule("wall", k, rim, knee);
    capsule("slant", k, knee, foot);
    capsule("spoke", k, Eigen::Vector3d(0, 0, -c.bottom_depth), foot);
  }
  o << "      <site name=\"anchor\" pos=\"0 0 " << num(-c.anchor_depth) << "\" size=\"0.005\"/>\n"
    << "    </body>\n"
    << "    <body name=\"ball\">\n      <freejoint name=\"ball\"/>\n"
    << "      <geom name=\"ball\" type=\"sphere\" size=\"" << num(c.ball_radius) << "\""
    << (picture ? " rgba=\"0.9 0.1 0.05 1\"" : "") << "/>\n"
    << "      <site name=\"ball\" size=\"0.005\"/>\n    </body>\n  </worldbody>\n";
  if (picture) return o.str() + "</mujoco>\n";
  o << "  <tendon>\n    <spatial name=\"string\" limited=\"true\" range=\"0 " << num(c.rope)
    << "\" solreflimit=\"" << num(w.string_time_constant) << " 1\" width=\"0.002\">\n"
    << "      <site site=\"anchor\"/>\n      <site site=\"ball\"/>\n    </spatial>\n"
    << "  </tendon>\n  <actuator>\n";
  for (const char* axis : {"x", "z"})
    o << "    <motor name=\"" << axis << "\" joint=\"cup_" << axis
      << "\" ctrllimited=\"true\" ctrlrange=\"" << num(-w.force_limit) << " " << num(w.force_limit)
      << "\"/>\n";
  o << "  </actuator>\n";
  // The only contacts are the ball's with the cup's capsules: listed as pairs (in the
  // cup's geom order, with the parameters the geoms would mix to), so that MuJoCo
  // skips its broad phase over the 3 x segments geoms (collision="predefined").
  o << "  <contact>\n";
  for (int k = 0; k < w.segments; ++k)
    for (const char* part : {"wall", "slant", "spoke"})
      o << "    <pair geom1=\"ball\" geom2=\"" << part << k << "\" condim=\"3\""
        << " friction=\"1 1 0.005 0.0001 0.0001\" solref=\"" << num(w.contact_time_constant)
        << " 1\"/>\n";
  o << "  </contact>\n</mujoco>\n";
  return o.str();
}

struct MujocoCup::State {
  MujocoCupWorld world;
  ModelPtr model;
  DataPtr data;
  int cup_body = 0, ball_body = 0, x_qpos = 0, z_qpos = 0, x_dof = 0, z_dof = 0, ball_qpos = 0,
      ball_dof = 0, x_motor = 0, z_motor = 0, string = 0;
};

MujocoCup::MujocoCup(const MujocoCupWorld& world) : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.world = world;
  s.model = mujoco::load(cup_mjcf(world), "cup.xml", "");
  s.data.reset(mj_makeData(s.model.get()));
  if (!s.data) throw_data("", "MuJoCo cannot allocate the cup's data");
  const mjModel* m = s.model.get();
  s.cup_body = id(m, mjOBJ_BODY, "cup");
  s.ball_body = id(m, mjOBJ_BODY, "ball");
  const int jx = id(m, mjOBJ_JOINT, "cup_x"), jz = id(m, mjOBJ_JOINT, "cup_z"),
            jb = id(m, mjOBJ_JOINT, "ball");
  s.x_qpos = m->jnt_qposadr[jx];
  s.z_qpos = m->jnt_qposadr[jz];
  s.x_dof = m->jnt_dofadr[jx];
  s.z_dof = m->jnt_dofadr[jz];
  s.ball_qpos = m->jnt_qposadr[jb];
  s.ball_dof = m->jnt_dofadr[jb];
  s.x_motor = id(m, mjOBJ_ACTUATOR, "x");
  s.z_motor = id(m, mjOBJ_ACTUATOR, "z");
  s.string = id(m, mjOBJ_TENDON, "string");
}

MujocoCup::~MujocoCup() = default;
MujocoCup::MujocoCup(MujocoCup&&) noexcept = default;
MujocoCup& MujocoCup::operator=(MujocoCup&&) noexcept = default;

const MujocoCupWorld& MujocoCup::world() const { return s_->world; }
double MujocoCup::cup_mass() const { return s_->model->body_mass[s_->cup_body]; }
double MujocoCup::ball_mass() const { return s_->model->body_mass[s_->ball_body]; }

MujocoCupOutcome MujocoCup::simulate(const Eigen::VectorXd& t, const Eigen::VectorXd& x,
                                     const Eigen::VectorXd& z, std::vector<MujocoCupSample>* trace,
                                     int trace_every) {
  State& s = *s_;
  const MujocoCupWorld& w = s.world;
  const CupWorld& c = w.cup;
  const Eigen::Index n = t.size();
  if (n < 2) throw_data("", "a cup trajectory needs at least 2 samples");
  const double duration = t[n - 1] - t[0], h = w.timestep;
  const double steps_real = std::floor(duration / h);
  if (!(steps_real >= 1))
    throw_data(
        "", "the cup trajectory is shorter than one integration step (" + format_number(h) + " s)");
  if (!(steps_real <= 1e9))
    throw_data("", "the cup trajectory would take more than 10^9 integration steps");
  const auto steps = static_cast<long>(steps_real);
  Eigen::MatrixXd y(n, 2), v, a;
  y << x, z;
  differentiate(t, y, DifferentiatorOptions{}, v, a);

  // The command at time `now` (absolute, as t).
  Eigen::Index k = 0;
  Eigen::Vector2d p_cmd, v_cmd, a_cmd;
  auto command = [&](double now) {
    v_cmd.setZero();
    a_cmd.setZero();
    if (now >= t[n - 1]) {
      p_cmd = y.row(n - 1).transpose();
      return;
    }
    while (k + 2 < n && t[k + 1] < now) ++k;
    const double dt = t[k + 1] - t[k];
    const double u = std::clamp((now - t[k]) / dt, 0.0, 1.0);
    for (int j = 0; j < 2; ++j) {
      p_cmd[j] = hermite(u, dt, y(k, j), v(k, j), y(k + 1, j), v(k + 1, j));
      v_cmd[j] = hermite_rate(u, dt, y(k, j), v(k, j), y(k + 1, j), v(k + 1, j));
      a_cmd[j] = (1 - u) * a(k, j) + u * a(k + 1, j);
    }
  };

  mjModel* m = s.model.get();
  mjData* d = s.data.get();
  mj_resetData(m, d);
  command(t[0]);
  d->qpos[s.x_qpos] = p_cmd[0];
  d->qpos[s.z_qpos] = p_cmd[1];
  d->qvel[s.x_dof] = v_cmd[0];
  d->qvel[s.z_dof] = v_cmd[1];
  const Eigen::Vector3d anchor0(p_cmd[0], 0, p_cmd[1] - c.anchor_depth);
  const Eigen::Vector3d ball0 =
      anchor0 + c.rope * Eigen::Vector3d(std::sin(w.initial_angle), 0, -std::cos(w.initial_angle));
  for (int i = 0; i < 3; ++i) {
    d->qpos[s.ball_qpos + i] = ball0[i];
    d->qvel[s.ball_dof + i] = 0;
  }
  d->qpos[s.ball_qpos + 3] = 1;  // identity quaternion
  mj_forward(m, d);

  const double mass = m->body_mass[s.cup_body];
  const double kp = w.bandwidth * w.bandwidth, kd = 2 * w.bandwidth;
  MujocoCupOutcome result;
  CupOutcome& out = result.outcome;
  out.miss = std::numeric_limits<double>::quiet_NaN();
  out.closest = std::numeric_limits<double>::infinity();
  bool crossed = false;
  double highest = -std::numeric_limits<double>::infinity(), approach = 1;
  long limited = 0;
  auto cup_at = [&] { return Eigen::Vector3d(d->qpos[s.x_qpos], 0, d->qpos[s.z_qpos]); };
  auto cup_velocity = [&] { return Eigen::Vector3d(d->qvel[s.x_dof], 0, d->qvel[s.z_dof]); };
  auto ball_at = [&] {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->qpos + s.ball_qpos));
  };
  auto ball_velocity = [&] {
    return Eigen::Vector3d(Eigen::Map<const Eigen::Vector3d>(d->qvel + s.ball_dof));
  };
  Eigen::Vector3d rel_before = ball_at() - cup_at();
  for (long i = 1; i <= steps; ++i) {
    const double now = t[0] + static_cast<double>(i - 1) * h,
                 next = t[0] + static_cast<double>(i) * h;
    command(now);
    const Eigen::Vector2d q(d->qpos[s.x_qpos], d->qpos[s.z_qpos]),
        qd(d->qvel[s.x_dof], d->qvel[s.z_dof]);
    result.tracking_error = std::max(result.tracking_error, (q - p_cmd).norm());
    Eigen::Vector2d f = mass * (a_cmd + kp * (p_cmd - q) + kd * (v_cmd - qd));
    f.y() += mass * c.gravity;
    bool at_limit = false;
    for (int j = 0; j < 2; ++j)
      if (std::abs(f[j]) >= w.force_limit) {
        f[j] = std::clamp(f[j], -w.force_limit, w.force_limit);
        at_limit = true;
      }
    limited += at_limit;
    d->ctrl[s.x_motor] = f.x();
    d->ctrl[s.z_motor] = f.y();
    mj_step(m, d);
    if (d->warning[mjWARN_BADQACC].number > 0 || d->warning[mjWARN_BADQPOS].number > 0 ||
        d->warning[mjWARN_BADQVEL].number > 0 || !std::isfinite(d->qpos[s.ball_qpos]))
      throw_data("", "the cup simulation diverged at t = " + format_number(next) + " s");
    // mj_step leaves the tendon's length of the step's start; good enough for the maximum.
    result.stretch = std::max(result.stretch, d->ten_length[s.string] - c.rope);
    const Eigen::Vector3d cup = cup_at(), ball = ball_at();
    const Eigen::Vector3d rel = ball - cup, rel_v = ball_velocity() - cup_velocity();
    out.closest = std::min(out.closest, (rel - Eigen::Vector3d(0, 0, -0.05)).norm());
    if (!crossed && rel_before.z() > 0 && rel.z() <= 0 && rel_v.z() < 0) {
      crossed = true;
      out.miss = rel.x() * approach;
      out.time = next - t[0];
    }
    if (rel.z() > highest) {
      highest = rel.z();
      approach = rel_v.x() >= 0 ? 1.0 : -1.0;
    }
    rel_before = rel;
    if (trace && i % trace_every == 0) trace->push_back({next, cup, ball, ball_velocity()});
  }
  const Eigen::Vector3d rel = ball_at() - cup_at();
  result.end_speed = (ball_velocity() - cup_velocity()).norm();
  out.caught = rel.z() < 0 && rel.z() > -c.bottom_depth &&
               rel.head<2>().norm() < c.rim_half_width - c.wall_radius &&
               result.end_speed < w.rest_speed;
  if (!crossed) {
    out.miss = std::min(highest, 0.0) - c.ball_radius;
    out.time = duration;
  }
  result.force_limited = static_cast<double>(limited) / static_cast<double>(steps);
  return result;
}

Trajectory cup_stroke(const CupStroke& s) {
  auto min_jerk = [](double u) {
    u = std::clamp(u, 0.0, 1.0);
    return u * u * u * (10 - 15 * u + 6 * u * u);
  };
  if (!(s.stroke_time > 0 && s.back_time > 0 && s.sample_dt > 0 && s.duration > 0))
    throw_usage("the stroke's times must be positive");
  const auto samples = static_cast<Eigen::Index>(std::llround(s.duration / s.sample_dt));
  Trajectory tr;
  tr.dofs = {"x", "z"};
  tr.t.resize(samples + 1);
  tr.y.resize(samples + 1, 2);
  for (Eigen::Index i = 0; i <= samples; ++i) {
    const double now = static_cast<double>(i) * s.sample_dt;
    const double stroke = min_jerk((now - s.back_time) / s.stroke_time);
    tr.t[i] = now;
    tr.y(i, 0) = -s.back * min_jerk(now / s.back_time) + (s.back + s.forward) * stroke;
    tr.y(i, 1) = s.lift * stroke;
  }
  return tr;
}

}  // namespace dmptk
