#include "dmptk/world/pictures.hpp"

#include "dmptk/core/error.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <sstream>
#include <utility>

namespace dmptk {

namespace {

constexpr double degrees = std::numbers::pi / 180;
const Rgba path_colour = {1.0f, 0.85f, 0.1f, 1.0f};

std::string num(double v) {
  char buffer[32];
  std::snprintf(buffer, sizeof buffer, "%.17g", v);
  return buffer;
}

void check(const PictureOptions& o) {
  if (!(o.frames >= 1 && o.frames <= 64)) throw_usage("a picture has 1 to 64 frames per roll-out");
  if (!(o.width >= 16 && o.width <= 4096 && o.height >= 16 && o.height <= 4096))
    throw_usage("a frame is from 16x16 to 4096x4096 pixels");
}

// The sample at time t, linear between the two around it (clamped to the ends).
template <class Sample, class Mix>
Sample at_time(const std::vector<Sample>& samples, double t, Mix mix) {
  auto after = std::upper_bound(samples.begin(), samples.end(), t,
                                [](double x, const Sample& s) { return x < s.t; });
  if (after == samples.begin()) return samples.front();
  if (after == samples.end()) return samples.back();
  const Sample& a = *(after - 1);
  const double u = (t - a.t) / (after->t - a.t);
  return mix(a, *after, u);
}

ThrowSample mix_throw(const ThrowSample& a, const ThrowSample& b, double u) {
  return {(1 - u) * a.t + u * b.t, (1 - u) * a.q + u * b.q, (1 - u) * a.ball + u * b.ball};
}
CupSample mix_cup(const CupSample& a, const CupSample& b, double u) {
  return {(1 - u) * a.t + u * b.t, (1 - u) * a.cup + u * b.cup, (1 - u) * a.ball + u * b.ball};
}
MujocoCupSample mix_cup3(const MujocoCupSample& a, const MujocoCupSample& b, double u) {
  return {(1 - u) * a.t + u * b.t, (1 - u) * a.cup + u * b.cup, (1 - u) * a.ball + u * b.ball,
          (1 - u) * a.ball_velocity + u * b.ball_velocity};
}

// Dots every 1/40 of the roll-out's span along the ball's path up to t.
template <class Sample, class Mix, class Ball>
void add_path(Overlay& overlay, const std::vector<Sample>& samples, double t, double radius,
              Mix mix, Ball ball) {
  const double t0 = samples.front().t, span = samples.back().t - t0;
  if (!(span > 0)) return;
  for (int k = 0; k <= 40 && t0 + k * span / 40 <= t + 1e-12; ++k)
    overlay.spheres.push_back(
        {ball(at_time(samples, t0 + k * span / 40, mix)), radius, path_colour});
}

// The corners of the cup's outline (rim centre `cup`) and of the ball, for fit_camera.
void add_cup_extent(std::vector<Eigen::Vector3d>& points, const CupWorld& w,
                    const Eigen::Vector3d& cup, const Eigen::Vector3d& ball) {
  const double reach = w.rim_half_width + w.wall_radius;
  for (const double dx : {-reach, reach})
    for (const double dz : {w.wall_radius, -w.bottom_depth - w.wall_radius})
      points.push_back(cup + Eigen::Vector3d(dx, 0, dz));
  for (const double d : {-w.ball_radius, w.ball_radius})
    points.push_back(ball + Eigen::Vector3d(d, 0, d));
}

template <class Sample>
void check_rollouts(const std::vector<std::vector<Sample>>& rollouts) {
  if (rollouts.empty()) throw_data("", "no roll-out to draw");
  for (const auto& r : rollouts)
    if (r.empty()) throw_data("", "a roll-out without samples cannot be drawn");
}

}  // namespace

std::vector<double> frame_times(double t0, double t1, int frames) {
  if (frames <= 1) return {t1};
  std::vector<double> times;
  for (int i = 0; i < frames; ++i) times.push_back(t0 + (t1 - t0) * i / (frames - 1));
  return times;
}

double side_azimuth(const Eigen::Vector2d& d) {
  // right = (sin a, -cos a, 0) must point along d.
  return std::atan2(d.x(), -d.y()) / degrees;
}

ViewCamera fit_camera(const std::vector<Eigen::Vector3d>& points, double azimuth, double elevation,
                      double fovy, double aspect) {
  ViewCamera cam;
  cam.azimuth = azimuth;
  cam.elevation = elevation;
  if (points.empty()) return cam;
  Eigen::Vector3d lo = points.front(), hi = points.front();
  for (const auto& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  cam.lookat = (lo + hi) / 2;
  const double a = azimuth * degrees, e = elevation * degrees;
  const Eigen::Vector3d f(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  const Eigen::Vector3d up(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e));
  const Eigen::Vector3d right = f.cross(up);
  const double ty = 0.9 * std::tan(fovy * degrees / 2), tx = ty * aspect;
  // A point at camera coordinates (x, y, z + D) is inside when |x| <= tx (z + D), |y| <= ty (z +
  // D).
  double distance = 0.1;
  for (const auto& p : points) {
    const Eigen::Vector3d r = p - cam.lookat;
    const double x = right.dot(r), y = up.dot(r), z = f.dot(r);
    distance = std::max({distance, std::abs(x) / tx - z, std::abs(y) / ty - z});
  }
  cam.distance = distance;
  return cam;
}

RgbImage throw_picture(const Chain& chain, const MjcfOptions& model,
                       const std::vector<std::vector<ThrowSample>>& rollouts,
                       const PictureOptions& o) {
  check(o);
  check_rollouts(rollouts);
  SceneRenderer renderer(throwing_mjcf(chain, MjcfRole::picture, model, "picture"), o.width,
                         o.height);
  std::vector<int> address;
  for (const std::string& name : chain.joint_names())
    address.push_back(renderer.qpos_address(name));
  const int ball = renderer.qpos_address("ball");
  auto qpos = [&](const ThrowSample& s) {
    Eigen::VectorXd q = Eigen::VectorXd::Zero(renderer.nq());
    for (std::size_t j = 0; j < address.size(); ++j)
      q[address[j]] = s.q[static_cast<Eigen::Index>(j)];
    q.segment<3>(ball) = s.ball;
    q[ball + 3] = 1;  // the ball's orientation: the identity quaternion
    return q;
  };
  // Every frame's sample.
  std::vector<std::vector<ThrowSample>> frames;
  for (const auto& r : rollouts) {
    frames.emplace_back();
    for (const double t : frame_times(r.front().t, r.back().t, o.frames))
      frames.back().push_back(at_time(r, t, mix_throw));
  }
  ViewCamera camera;
  if (o.camera) {
    camera = *o.camera;
  } else {
    std::vector<Eigen::Vector3d> points;
    Eigen::Vector2d direction = Eigen::Vector2d::Zero();
    for (std::size_t i = 0; i < rollouts.size(); ++i) {
      for (const ThrowSample& s : frames[i])
        for (const auto& p : renderer.body_positions(qpos(s))) points.push_back(p);
      for (const ThrowSample& s : rollouts[i]) points.push_back(s.ball);
      direction += (rollouts[i].back().ball - rollouts[i].front().ball).head<2>();
    }
    points.emplace_back(0, 0, model.floor_height);
    if (!(direction.norm() > 1e-6)) direction = Eigen::Vector2d::UnitX();
    camera =
        fit_camera(points, o.azimuth.value_or(side_azimuth(direction)), o.elevation.value_or(-12),
                   renderer.fovy(), static_cast<double>(o.width) / o.height);
  }
  std::vector<RgbImage> images;
  for (std::size_t i = 0; i < rollouts.size(); ++i)
    for (const ThrowSample& s : frames[i]) {
      Overlay overlay;
      if (o.path)
        add_path(overlay, rollouts[i], s.t, 0.35 * model.ball.radius, mix_throw,
                 [](const ThrowSample& x) { return x.ball; });
      images.push_back(renderer.render(qpos(s), camera, overlay));
    }
  return tile(images, o.frames);
}

std::string cup_mjcf(const CupWorld& w) {
  std::ostringstream out;
  const double r = w.wall_radius;
  out << "<mujoco model=\"dmptk-cup-picture\">\n"
      << "  <visual>\n    <headlight ambient=\"0.4 0.4 0.4\" diffuse=\"0.5 0.5 0.5\"/>\n"
      << "  </visual>\n  <asset>\n"
      << "    <texture name=\"wall\" type=\"2d\" builtin=\"checker\" rgb1=\"0.8 0.82 0.85\""
      << " rgb2=\"0.68 0.7 0.75\" width=\"64\" height=\"64\"/>\n"
      << "    <material name=\"wall\" texture=\"wall\" texrepeat=\"30 30\"/>\n  </asset>\n"
      << "  <worldbody>\n"
      << "    <geom name=\"backdrop\" type=\"plane\" pos=\"0 1 0\" zaxis=\"0 -1 0\""
      << " size=\"3 3 0.1\" material=\"wall\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    <body name=\"cup\">\n"
      << "      <joint name=\"cup_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
      << "      <joint name=\"cup_z\" type=\"slide\" axis=\"0 0 1\"/>\n"
      << "      <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>\n";
  // The profile turned about the cup's axis: 12 walls and 12 bottom pieces, and the bottom.
  for (int k = 0; k < 12; ++k) {
    const double a = 2 * std::numbers::pi * k / 12, c = std::cos(a), s = std::sin(a);
    auto point = [&](double radius, double z) {
      return num(radius * c) + " " + num(radius * s) + " " + num(z);
    };
    out << "      <geom type=\"capsule\" size=\"" << num(r) << "\" fromto=\""
        << point(w.rim_half_width, 0) << " " << point(w.rim_half_width, -w.wall_depth)
        << "\" rgba=\"0.2 0.45 0.75 1\" contype=\"0\" conaffinity=\"0\"/>\n"
        << "      <geom type=\"capsule\" size=\"" << num(r) << "\" fromto=\""
        << point(w.rim_half_width, -w.wall_depth) << " "
        << point(w.bottom_half_width, -w.bottom_depth)
        << "\" rgba=\"0.2 0.45 0.75 1\" contype=\"0\" conaffinity=\"0\"/>\n";
  }
  out << "      <geom type=\"cylinder\" size=\"" << num(w.bottom_half_width + r) << " " << num(r)
      << "\" pos=\"0 0 " << num(-w.bottom_depth)
      << "\" rgba=\"0.2 0.45 0.75 1\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    </body>\n    <body name=\"ball\">\n"
      << "      <joint name=\"ball_x\" type=\"slide\" axis=\"1 0 0\"/>\n"
      << "      <joint name=\"ball_z\" type=\"slide\" axis=\"0 0 1\"/>\n"
      << "      <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"0.01 0.01 0.01\"/>\n"
      << "      <geom name=\"ball\" type=\"sphere\" size=\"" << num(w.ball_radius)
      << "\" rgba=\"0.9 0.1 0.05 1\" contype=\"0\" conaffinity=\"0\"/>\n"
      << "    </body>\n  </worldbody>\n</mujoco>\n";
  return out.str();
}

namespace {

// The frames of each roll-out and the camera (the given one, or one that sees every sample's
// cup and ball): what the 2-D and the 3-D cup's strips share. `at3` gives a sample's cup and
// ball in 3-D.
template <class Sample, class Mix, class At3>
std::pair<std::vector<std::vector<Sample>>, ViewCamera> cup_frames(
    const std::vector<std::vector<Sample>>& rollouts, const PictureOptions& o,
    const CupWorld& world, double fovy, Mix mix, At3 at3) {
  std::vector<std::vector<Sample>> frames;
  for (const auto& r : rollouts) {
    frames.emplace_back();
    for (const double t : frame_times(r.front().t, r.back().t, o.frames))
      frames.back().push_back(at_time(r, t, mix));
  }
  if (o.camera) return {std::move(frames), *o.camera};
  std::vector<Eigen::Vector3d> points;
  for (const auto& r : rollouts)
    for (const Sample& s : r) {
      const auto [cup, ball] = at3(s);
      add_cup_extent(points, world, cup, ball);
    }
  return {std::move(frames), fit_camera(points, o.azimuth.value_or(90), o.elevation.value_or(-8),
                                        fovy, static_cast<double>(o.width) / o.height)};
}

}  // namespace

RgbImage cup_picture(const CupWorld& world, const std::vector<std::vector<CupSample>>& rollouts,
                     const PictureOptions& o) {
  check(o);
  check_rollouts(rollouts);
  SceneRenderer renderer(cup_mjcf(world), o.width, o.height);
  const int cx = renderer.qpos_address("cup_x"), cz = renderer.qpos_address("cup_z"),
            bx = renderer.qpos_address("ball_x"), bz = renderer.qpos_address("ball_z");
  auto to3 = [](const Eigen::Vector2d& p) { return Eigen::Vector3d(p.x(), 0, p.y()); };
  const auto [frames, camera] =
      cup_frames(rollouts, o, world, renderer.fovy(), mix_cup, [&](const CupSample& s) {
        return std::pair{to3(s.cup), to3(s.ball)};
      });
  std::vector<RgbImage> images;
  for (std::size_t i = 0; i < rollouts.size(); ++i)
    for (const CupSample& s : frames[i]) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(renderer.nq());
      q[cx] = s.cup.x();
      q[cz] = s.cup.y();
      q[bx] = s.ball.x();
      q[bz] = s.ball.y();
      Overlay overlay;
      const Eigen::Vector3d anchor = to3(s.cup) - Eigen::Vector3d(0, 0, world.anchor_depth);
      overlay.segments.push_back({anchor, to3(s.ball), 0.0015, {0.15f, 0.15f, 0.15f, 1.0f}});
      if (o.path)
        add_path(overlay, rollouts[i], s.t, 0.3 * world.ball_radius, mix_cup,
                 [&](const CupSample& x) { return to3(x.ball); });
      images.push_back(renderer.render(q, camera, overlay));
    }
  return tile(images, o.frames);
}

RgbImage cup_picture(const MujocoCupWorld& world,
                     const std::vector<std::vector<MujocoCupSample>>& rollouts,
                     const PictureOptions& o) {
  check(o);
  check_rollouts(rollouts);
  const CupWorld& c = world.cup;
  SceneRenderer renderer(cup_mjcf(world, true), o.width, o.height);
  const int cx = renderer.qpos_address("cup_x"), cz = renderer.qpos_address("cup_z"),
            ball = renderer.qpos_address("ball");
  const auto [frames, camera] =
      cup_frames(rollouts, o, c, renderer.fovy(), mix_cup3, [](const MujocoCupSample& s) {
        return std::pair{s.cup, s.ball};
      });
  std::vector<RgbImage> images;
  for (std::size_t i = 0; i < rollouts.size(); ++i)
    for (const MujocoCupSample& s : frames[i]) {
      Eigen::VectorXd q = Eigen::VectorXd::Zero(renderer.nq());
      q[cx] = s.cup.x();
      q[cz] = s.cup.z();
      q.segment<3>(ball) = s.ball;
      q[ball + 3] = 1;  // the ball's orientation: the identity quaternion (a plain sphere)
      Overlay overlay;
      const Eigen::Vector3d anchor = s.cup - Eigen::Vector3d(0, 0, c.anchor_depth);
      overlay.segments.push_back({anchor, s.ball, 0.0015, {0.15f, 0.15f, 0.15f, 1.0f}});
      if (o.path)
        add_path(overlay, rollouts[i], s.t, 0.3 * c.ball_radius, mix_cup3,
                 [](const MujocoCupSample& x) { return x.ball; });
      images.push_back(renderer.render(q, camera, overlay));
    }
  return tile(images, o.frames);
}

}  // namespace dmptk
