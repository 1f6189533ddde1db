#include "dmptk/world/mjcf.hpp"

#include "dmptk/core/error.hpp"

#include <Eigen/Eigenvalues>

#include <cstdio>
#include <sstream>

namespace dmptk {

namespace {

// Shortest round-trip text of a double.
std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

std::string vec(const Eigen::Vector3d& v) {
  return num(v.x()) + " " + num(v.y()) + " " + num(v.z());
}

std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  return num(q.w()) + " " + num(q.x()) + " " + num(q.y()) + " " + num(q.z());
}

void inertial(std::ostringstream& out, const LinkInertial& in, const std::string& indent) {
  const Eigen::Matrix3d& i = in.inertia;
  out << indent << "<inertial pos=\"" << vec(in.com) << "\" mass=\"" << num(in.mass)
      << "\" fullinertia=\"" << num(i(0, 0)) << " " << num(i(1, 1)) << " " << num(i(2, 2)) << " "
      << num(i(0, 1)) << " " << num(i(0, 2)) << " " << num(i(1, 2)) << "\"/>\n";
}

std::string option(double timestep, double gravity, const char* integrator) {
  return "  <option timestep=\"" + num(timestep) + "\" gravity=\"0 0 " + num(-gravity) +
         "\" integrator=\"" + integrator + "\"/>\n";
}

// The constraint rows a model can have at once (MuJoCo 2.2.2 sizes its arena,
// which mj_resetData clears on every roll-out, for njmax rows: 500 by default,
// about 10 MB). None of the models has a geom, so no contacts.
std::string size(int rows) {
  return "  <size njmax=\"" + std::to_string(rows) + "\" nconmax=\"0\"/>\n";
}

// The picture's headlight, floor texture (0.5 m squares) and sky.
void picture_assets(std::ostringstream& out) {
  out << "  <visual>\n    <headlight ambient=\"0.35 0.35 0.35\" diffuse=\"0.5 0.5 0.5\"/>\n"
      << "  </visual>\n  <asset>\n"
      << "    <texture name=\"floor\" type=\"2d\" builtin=\"checker\" rgb1=\"0.78 0.8 0.82\""
      << " rgb2=\"0.62 0.65 0.7\" width=\"64\" height=\"64\"/>\n"
      << "    <material name=\"floor\" texture=\"floor\" texrepeat=\"10 10\"/>\n"
      << "    <texture type=\"skybox\" builtin=\"gradient\" rgb1=\"0.55 0.65 0.8\""
      << " rgb2=\"0.15 0.2 0.3\" width=\"32\" height=\"32\"/>\n"
      << "  </asset>\n";
}

// The floor (10 m square), a light above and the pedestal: a capsule from the
// base's origin to the first joint's.
void picture_ground(std::ostringstream& out, const Chain& chain, double floor) {
  out << "    <light pos=\"0 0 6\" dir=\"0 0 -1\" directional=\"true\" diffuse=\"0.4 0.4 0.4\""
      << " castshadow=\"false\"/>\n"
      << "    <geom name=\"floor\" type=\"plane\" pos=\"0 0 " << num(floor)
      << "\" size=\"5 5 0.1\" material=\"floor\" contype=\"0\" conaffinity=\"0\"/>\n";
  if (chain.joints().empty()) return;
  const Eigen::Vector3d top = chain.joints().front().origin.translation();
  if (top.norm() > 1e-6)
    out << "    <geom type=\"capsule\" fromto=\"0 0 0 " << vec(top)
        << "\" size=\"0.1\" rgba=\"0.3 0.3 0.32 1\" contype=\"0\" conaffinity=\"0\"/>\n";
}

// A capsule of radius 0.045 m from the body's origin towards `end`, stopping
// `short_by` before it.
void link_capsule(std::ostringstream& out, const Eigen::Vector3d& end, double short_by,
                  std::size_t k, const std::string& indent) {
  if (end.norm() <= short_by + 1e-6) return;
  const Eigen::Vector3d to = end * (1 - short_by / end.norm());
  static const char* colours[] = {"0.25 0.4 0.7 1", "0.85 0.85 0.88 1"};
  out << indent << "<geom type=\"capsule\" fromto=\"0 0 0 " << vec(to)
      << "\" size=\"0.045\" rgba=\"" << colours[k % 2] << "\" contype=\"0\" conaffinity=\"0\"/>\n";
}

}  // namespace

std::string throwing_mjcf(const Chain& chain, MjcfRole role, const MjcfOptions& o,
                          const std::string& source) {
  const bool picture = role == MjcfRole::picture;
  const bool plant = role == MjcfRole::plant || picture;
  for (const ChainJoint& j : chain.joints()) {
    if (picture) break;
    if (j.type == ChainJoint::Type::fixed) continue;
    const LinkInertial& in = j.inertial;
    if (!in.given)
      throw_data(source, "link '" + j.child + "' (moved by joint '" + j.name +
                             "') has no <inertial>: the dynamic world needs the mass, centre of "
                             "mass and inertia of every moved link");
    const Eigen::Vector3d principal =
        Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(in.inertia, Eigen::EigenvaluesOnly)
            .eigenvalues();
    if (!(in.mass > 0) || !(principal.minCoeff() > 0))
      throw_data(source, "link '" + j.child + "' has no positive mass and inertia (mass " +
                             num(in.mass) + " kg): the dynamic world needs them");
    if (o.torque_limits && !(j.effort > 0))
      throw_data(source, "joint '" + j.name + "' has effort limit " + num(j.effort) +
                             ": the dynamic world needs a positive torque limit on every joint");
  }
  std::ostringstream out;
  out << "<mujoco model=\"dmptk-"
      << (picture ? "picture"
          : plant ? "plant"
                  : "controller")
      << "\">\n"
      << "  <compiler angle=\"radian\"/>\n"
      << option(o.timestep, o.gravity, "Euler");
  // The weld's 6 rows, and per joint its friction loss and a limit (one side at a time).
  if (!picture) out << size(6 + 2 * static_cast<int>(chain.joints().size()));
  if (picture) picture_assets(out);
  out << "  <worldbody>\n";
  if (picture) picture_ground(out, chain, o.floor_height);
  std::string indent = "    ";
  Eigen::Isometry3d fixed = Eigen::Isometry3d::Identity();  // fixed joints since the last body
  int open = 0;
  const double ball_inertia = 2.0 / 3.0 * o.ball.mass * o.ball.radius * o.ball.radius;
  const std::vector<ChainJoint>& joints = chain.joints();
  for (std::size_t k = 0; k < joints.size(); ++k) {
    const ChainJoint& j = joints[k];
    const Eigen::Isometry3d frame = fixed * j.origin;
    out << indent << "<body name=\"" << j.child << "\" pos=\"" << vec(frame.translation())
        << "\" quat=\"" << quat(frame.linear()) << "\">\n";
    indent += "  ";
    ++open;
    fixed = Eigen::Isometry3d::Identity();
    if (j.type != ChainJoint::Type::fixed) {
      const bool limited = plant && !picture && j.position_limited;
      out << indent << "<joint name=\"" << j.name << "\" type=\""
          << (j.type == ChainJoint::Type::prismatic ? "slide" : "hinge") << "\" axis=\""
          << vec(j.axis) << "\" limited=\"" << (limited ? "true" : "false") << "\"";
      // A hard stop: stiff (a time constant of five steps) and nearly rigid.
      if (limited)
        out << " range=\"" << num(j.lower) << " " << num(j.upper) << "\" solreflimit=\""
            << num(5 * o.timestep) << " 1\" solimplimit=\"0.99 0.999 0.001\"";
      out << " damping=\"" << num(j.damping) << "\"";
      if (plant && !picture && j.friction > 0) out << " frictionloss=\"" << num(j.friction) << "\"";
      out << "/>\n";
    }
    if (picture) {
      if (j.type != ChainJoint::Type::fixed)
        out << indent << "<inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>\n";
      // The last link ends short of the tip, where the ball is held, so the ball shows.
      if (k + 1 < joints.size())
        link_capsule(out, joints[k + 1].origin.translation(),
                     k + 2 == joints.size() ? 0.045 + 1.2 * o.ball.radius : 0.0, k, indent);
    } else if (j.inertial.given && j.inertial.mass > 0) {
      inertial(out, j.inertial, indent);
    }
    if (k + 1 == joints.size() && !plant) {
      out << indent << "<body name=\"ball\">\n"
          << indent << "  <inertial pos=\"0 0 0\" mass=\"" << num(o.ball.mass)
          << "\" diaginertia=\"" << num(ball_inertia) << " " << num(ball_inertia) << " "
          << num(ball_inertia) << "\"/>\n"
          << indent << "</body>\n";
    }
  }
  for (; open > 0; --open) {
    indent.resize(indent.size() - 2);
    out << indent << "</body>\n";
  }
  if (plant) {
    const Eigen::Vector3d tip = chain.forward(Eigen::VectorXd::Zero(chain.dof())).translation();
    const Eigen::Matrix3d tip_rotation = chain.forward(Eigen::VectorXd::Zero(chain.dof())).linear();
    out << "    <body name=\"ball\" pos=\"" << vec(tip) << "\" quat=\"" << quat(tip_rotation)
        << "\">\n"
        << "      <freejoint name=\"ball\"/>\n"
        << "      <inertial pos=\"0 0 0\" mass=\"" << num(o.ball.mass) << "\" diaginertia=\""
        << num(ball_inertia) << " " << num(ball_inertia) << " " << num(ball_inertia) << "\"/>\n";
    if (picture)
      out << "      <geom name=\"ball\" type=\"sphere\" size=\"" << num(o.ball.radius)
          << "\" rgba=\"0.9 0.1 0.05 1\" contype=\"0\" conaffinity=\"0\"/>\n";
    out << "    </body>\n";
  }
  out << "  </worldbody>\n";
  if (plant && !picture) {
    out << "  <equality>\n    <weld name=\"grip\" body1=\"" << chain.tip() << "\" body2=\"ball\""
        << " solref=\"" << num(o.grip_time_constant) << " 1\"/>\n  </equality>\n"
        << "  <actuator>\n";
    for (int i = 0; i < chain.dof(); ++i) {
      const ChainJoint& j = chain.joint(i);
      out << "    <motor name=\"" << j.name << "\" joint=\"" << j.name << "\" gear=\"1\"";
      if (o.torque_limits)
        out << " ctrllimited=\"true\" ctrlrange=\"" << num(-j.effort) << " " << num(j.effort)
            << "\"";
      else
        out << " ctrllimited=\"false\"";
      out << "/>\n";
    }
    out << "  </actuator>\n";
  }
  out << "</mujoco>\n";
  return out.str();
}

std::string flight_mjcf(const DynamicBall& ball, double timestep, double gravity) {
  const double inertia = 2.0 / 3.0 * ball.mass * ball.radius * ball.radius;
  // Nothing but gravity and the applied drag acts on the ball: the rest of the
  // pipeline is switched off.
  std::string options = option(timestep, gravity, "RK4");
  options.replace(options.size() - 3, 3,
                  ">\n    <flag constraint=\"disable\" contact=\"disable\" passive=\"disable\" "
                  "actuation=\"disable\"/>\n  </option>\n");
  return "<mujoco model=\"dmptk-flight\">\n" + options + size(1) +
         "  <worldbody>\n    <body name=\"ball\">\n      <freejoint name=\"ball\"/>\n"
         "      <inertial pos=\"0 0 0\" mass=\"" +
         num(ball.mass) + "\" diaginertia=\"" + num(inertia) + " " + num(inertia) + " " +
         num(inertia) + "\"/>\n    </body>\n  </worldbody>\n</mujoco>\n";
}

}  // namespace dmptk
