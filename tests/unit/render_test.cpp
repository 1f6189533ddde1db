// The MuJoCo renderer on an EGL context (render.hpp) and the roll-out pictures
// (pictures.hpp). The camera is checked in closed form: the centroid of the red
// ball's pixels is where the pinhole projection of its known centre says, for
// the free camera of render.hpp's comment. Skipped (GTEST_SKIP) only when no GL
// context can be made.
#include "dmptk/world/render.hpp"
#include "dmptk/world/pictures.hpp"

#include "dmptk/world/throw_plan.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <optional>

namespace {

using namespace dmptk;

constexpr double degrees = std::numbers::pi / 180;

// The ball glows (emission 1): evenly red whatever the light, so the centroid
// of its pixels is that of its outline.
const char* ball_scene = R"(<mujoco>
  <asset><material name="glow" emission="1" rgba="0.9 0.1 0.05 1"/></asset>
  <worldbody>
    <body name="ball"><freejoint name="ball"/>
      <geom type="sphere" size="0.1" material="glow"/></body>
  </worldbody>
</mujoco>)";

// Pixel coordinates (x right, y down; pixel i spans [i, i + 1]) of p.
Eigen::Vector2d project(const ViewCamera& c, double fovy, int w, int h, const Eigen::Vector3d& p) {
  const double a = c.azimuth * degrees, e = c.elevation * degrees;
  const Eigen::Vector3d f(std::cos(e) * std::cos(a), std::cos(e) * std::sin(a), std::sin(e));
  const Eigen::Vector3d up(-std::sin(e) * std::cos(a), -std::sin(e) * std::sin(a), std::cos(e));
  const Eigen::Vector3d right = f.cross(up), r = p - (c.lookat - c.distance * f);
  const double focal = (h / 2.0) / std::tan(fovy * degrees / 2);
  return {w / 2.0 + focal * right.dot(r) / f.dot(r), h / 2.0 - focal * up.dot(r) / f.dot(r)};
}

bool red(const std::uint8_t* p) { return p[0] > 90 && p[0] > 2.5 * p[1] && p[0] > 2.5 * p[2]; }

// Centroid of the red pixels of the frame at (x0, y0) of size w x h, and their count.
std::optional<Eigen::Vector2d> red_centroid(const RgbImage& image, int x0 = 0, int y0 = 0,
                                            int w = -1, int h = -1, int* count = nullptr) {
  if (w < 0) w = image.width;
  if (h < 0) h = image.height;
  Eigen::Vector2d sum = Eigen::Vector2d::Zero();
  int n = 0;
  for (int y = y0; y < y0 + h; ++y)
    for (int x = x0; x < x0 + w; ++x)
      if (red(image.at(x, y))) {
        sum += Eigen::Vector2d(x - x0 + 0.5, y - y0 + 0.5);
        ++n;
      }
  if (count) *count = n;
  if (n == 0) return std::nullopt;
  return sum / n;
}

std::optional<SceneRenderer> make(const std::string& xml, int w, int h, std::string& why) {
  try {
    return SceneRenderer(xml, w, h);
  } catch (const RenderUnavailable& e) {
    why = e.what();
    return std::nullopt;
  }
}

#define RENDERER_OR_SKIP(name, xml, w, h)                          \
  std::string why_##name;                                          \
  std::optional<SceneRenderer> name = make(xml, w, h, why_##name); \
  if (!name) GTEST_SKIP() << "no OpenGL context (EGL, Mesa): " << why_##name

Eigen::VectorXd ball_at(const Eigen::Vector3d& p) {
  Eigen::VectorXd q(7);
  q << p.x(), p.y(), p.z(), 1, 0, 0, 0;
  return q;
}

}  // namespace

TEST(Render, TheBallIsWhereTheCameraProjectsIt) {
  RENDERER_OR_SKIP(r, ball_scene, 320, 240);
  EXPECT_EQ(r->nq(), 7);
  EXPECT_DOUBLE_EQ(r->fovy(), 45);
  const ViewCamera cams[] = {{Eigen::Vector3d(0, 0, 0), 3, 90, -15},
                             {Eigen::Vector3d(0.5, -0.2, 1), 4, 30, -40},
                             {Eigen::Vector3d(-1, 2, 0.3), 2.5, 200, 10}};
  const Eigen::Vector3d offsets[] = {
      {0, 0, 0}, {0.4, 0.1, 0.2}, {-0.3, 0.2, -0.25}, {0.1, -0.5, 0.3}};
  for (const ViewCamera& cam : cams)
    for (const Eigen::Vector3d& d : offsets) {
      const Eigen::Vector3d p = cam.lookat + d;
      const RgbImage image = r->render(ball_at(p), cam);
      ASSERT_EQ(image.width, 320);
      ASSERT_EQ(image.height, 240);
      int n = 0;
      const auto seen = red_centroid(image, 0, 0, -1, -1, &n);
      ASSERT_TRUE(seen) << "no ball in the frame";
      EXPECT_GT(n, 150);
      const Eigen::Vector2d expected = project(cam, 45, 320, 240, p);
      EXPECT_LT((*seen - expected).norm(), 0.6)
          << "seen (" << seen->transpose() << "), projected (" << expected.transpose() << ")";
    }
}

TEST(Render, TheSameSceneGivesTheSameBytes) {
  RENDERER_OR_SKIP(r, ball_scene, 64, 48);
  const ViewCamera cam{Eigen::Vector3d::Zero(), 2, 60, -20};
  const RgbImage a = r->render(ball_at({0.1, 0, 0}), cam), b = r->render(ball_at({0.1, 0, 0}), cam);
  EXPECT_EQ(a.pixels, b.pixels);
  EXPECT_EQ(encode_png(a), encode_png(b));
  std::string why;
  std::optional<SceneRenderer> second = make(ball_scene, 64, 48, why);
  ASSERT_TRUE(second);
  EXPECT_EQ(second->render(ball_at({0.1, 0, 0}), cam).pixels, a.pixels);  // another context
  EXPECT_NE(r->render(ball_at({0.2, 0, 0}), cam).pixels, a.pixels);
}

TEST(Render, OverlaySpheresAndSegmentsAreDrawn) {
  RENDERER_OR_SKIP(r, ball_scene, 160, 120);
  const ViewCamera cam{Eigen::Vector3d::Zero(), 3, 90, 0};
  const Eigen::VectorXd away = ball_at({0, 0, 50});  // behind the camera's back: not seen
  const RgbImage empty = r->render(away, cam);
  for (const std::uint8_t v : empty.pixels) ASSERT_EQ(v, empty.pixels[0]);  // blank
  Overlay o;
  o.spheres.push_back({Eigen::Vector3d(0.5, 0, 0), 0.05, {0.9f, 0.1f, 0.05f, 1}});
  const auto sphere = red_centroid(r->render(away, cam, o));
  ASSERT_TRUE(sphere);
  EXPECT_LT((*sphere - project(cam, 45, 160, 120, {0.5, 0, 0})).norm(), 0.6);
  Overlay line;
  line.segments.push_back(
      {Eigen::Vector3d(-0.5, 0, 0.2), Eigen::Vector3d(0.5, 0, 0.2), 0.02, {0.9f, 0.1f, 0.05f, 1}});
  const auto mid = red_centroid(r->render(away, cam, line));
  ASSERT_TRUE(mid);
  EXPECT_LT((*mid - project(cam, 45, 160, 120, {0, 0, 0.2})).norm(), 0.6);
}

TEST(Render, BadSizesAndModelsAreErrors) {
  EXPECT_THROW(SceneRenderer(ball_scene, 0, 10), Error);
  EXPECT_THROW(SceneRenderer(ball_scene, 10, 5000), Error);
  EXPECT_THROW(SceneRenderer("<mujoco><nonsense/></mujoco>", 10, 10), Error);
}

TEST(Render, TileLaysFramesInRowsWithAGap) {
  std::vector<RgbImage> frames;
  for (int k = 0; k < 5; ++k) frames.emplace_back(4, 3, static_cast<std::uint8_t>(10 * k));
  const RgbImage t = tile(frames, 3, 2);
  EXPECT_EQ(t.width, 2 + 3 * 6);
  EXPECT_EQ(t.height, 2 + 2 * 5);
  EXPECT_EQ(t.at(0, 0)[0], 255);
  EXPECT_EQ(t.at(2, 2)[0], 0);
  EXPECT_EQ(t.at(2 + 6 + 3, 2 + 2)[0], 10);
  EXPECT_EQ(t.at(2 + 6, 2 + 5)[0], 40);    // frame 4: second row, second column
  EXPECT_EQ(t.at(2 + 12, 2 + 5)[0], 255);  // no sixth frame
  frames.back() = RgbImage(5, 3);
  EXPECT_THROW(tile(frames, 3), Error);
}

TEST(Pictures, FrameTimesAreEvenAndEndAtTheLastSample) {
  EXPECT_EQ(frame_times(1, 3, 5), (std::vector<double>{1, 1.5, 2, 2.5, 3}));
  EXPECT_EQ(frame_times(1, 3, 1), (std::vector<double>{3}));
}

TEST(Pictures, TheFittedCameraKeepsEveryPointInsideAndOneOnTheMargin) {
  const std::vector<Eigen::Vector3d> points = {
      {0, 0, 0}, {3, 0.5, 0}, {1, -0.4, 2.2}, {2, 0.1, 1.5}, {0.2, 0.3, 0.9}};
  for (const auto& [az, el] : {std::pair{90.0, -12.0}, {45.0, -30.0}, {180.0, 5.0}}) {
    const ViewCamera cam = fit_camera(points, az, el, 45, 4.0 / 3);
    EXPECT_EQ(cam.azimuth, az);
    EXPECT_EQ(cam.elevation, el);
    double margin = 1;  // the least room left, as a fraction of the half frame
    for (const auto& p : points) {
      const Eigen::Vector2d px = project(cam, 45, 400, 300, p);
      const double room =
          std::min(1 - std::abs(px.x() - 200) / 200, 1 - std::abs(px.y() - 150) / 150);
      EXPECT_GE(room, 0.1 - 1e-9) << p.transpose();
      margin = std::min(margin, room);
    }
    EXPECT_NEAR(margin, 0.1, 1e-9);
  }
  EXPECT_NEAR(side_azimuth({1, 0}), 90, 1e-12);
  EXPECT_NEAR(side_azimuth({0, 1}), 180, 1e-12);
}

// The throw's strip: one row of frames, the ball in each frame where the
// projection of the roll-out's ball at that frame's time says.
TEST(Pictures, TheThrowsBallIsWhereTheRollOutPutsIt) {
  const Chain chain = Chain::load(DMPTK_SOURCE_DIR "/data/robots/pa10.urdf");
  ThrowOptions world;
  const PlannedThrow planned = plan_throw(chain, world, {2.5, 0.3}, std::nullopt, {});
  const ThrowOutcome outcome = simulate_throw(chain, planned.trajectory, world);
  const std::vector<ThrowSample> motion =
      throw_motion(chain, planned.trajectory, world, outcome, 0.002);
  PictureOptions o;
  o.frames = 4;
  o.width = 400;
  o.height = 300;
  o.path = false;
  o.camera = ViewCamera{Eigen::Vector3d(1.3, 0, 0.8), 4, 90, -10};
  MjcfOptions model;
  model.floor_height = -1;   // below the ball where it crosses z = 0
  model.ball.radius = 0.08;  // large enough to measure
  RgbImage strip;
  try {
    strip = throw_picture(chain, model, {motion}, o);
  } catch (const RenderUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  ASSERT_EQ(strip.width, 2 + 4 * 402);
  ASSERT_EQ(strip.height, 2 + 302);
  const std::vector<double> times = frame_times(motion.front().t, motion.back().t, 4);
  EXPECT_NEAR(times.back(), outcome.release_time + outcome.crossing.time, 1e-12);
  int checked = 0;
  for (int k = 0; k < 4; ++k) {
    // The ball at the frame's time, linear between the samples around it.
    std::size_t i = 1;
    while (i + 1 < motion.size() && motion[i].t < times[k]) ++i;
    const double u = (times[k] - motion[i - 1].t) / (motion[i].t - motion[i - 1].t);
    const Eigen::Vector3d ball = (1 - u) * motion[i - 1].ball + u * motion[i].ball;
    int n = 0;
    const auto seen = red_centroid(strip, 2 + k * 402, 2, 400, 300, &n);
    if (times[k] > outcome.release_time) {
      ASSERT_TRUE(seen) << "frame " << k;
    }
    if (!seen || n < 150) continue;  // (in the hand it may hide behind the arm)
    const Eigen::Vector2d expected = project(*o.camera, 45, 400, 300, ball);
    EXPECT_LT((*seen - expected).norm(), 1.0) << "frame " << k << ": seen (" << seen->transpose()
                                              << "), projected (" << expected.transpose() << ")";
    ++checked;
  }
  EXPECT_GE(checked, 2);
  EXPECT_NEAR(motion.back().ball.z(), 0, 1e-9);  // it came down through the plane z = 0
}

TEST(Pictures, TheDefaultCameraShowsTheWholeThrowGoingRight) {
  const Chain chain = Chain::load(DMPTK_SOURCE_DIR "/data/robots/pa10.urdf");
  ThrowOptions world;
  const PlannedThrow planned = plan_throw(chain, world, {2.0, -1.0}, std::nullopt, {});
  const ThrowOutcome outcome = simulate_throw(chain, planned.trajectory, world);
  PictureOptions o;
  o.frames = 3;
  o.width = 320;
  o.height = 240;
  RgbImage strip;
  try {
    strip = throw_picture(chain, MjcfOptions{},
                          {throw_motion(chain, planned.trajectory, world, outcome, 0.002)}, o);
  } catch (const RenderUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  const auto first = red_centroid(strip, 2, 2, 320, 240);
  const auto last = red_centroid(strip, 2 + 2 * 322, 2, 320, 240);
  ASSERT_TRUE(first && last);
  EXPECT_GT(last->x(), first->x() + 60);  // thrown to the right, seen from the side
  int yellow = 0;                         // the path's dots in the last frame
  for (int y = 2; y < 242; ++y)
    for (int x = 2 + 2 * 322; x < 2 + 2 * 322 + 320; ++x) {
      const std::uint8_t* p = strip.at(x, y);
      yellow += p[0] > 150 && p[1] > 120 && p[2] < 80;
    }
  EXPECT_GT(yellow, 30);
}

TEST(Pictures, TheCupStripShowsTheBallOnItsTrace) {
  CupWorld world;
  const Trajectory swing = cup_swing(CupSwing{});
  std::vector<CupSample> trace;
  simulate_cup(swing.t, swing.y.col(0), swing.y.col(1), world, &trace);
  ASSERT_FALSE(trace.empty());
  PictureOptions o;
  o.frames = 5;
  o.width = 240;
  o.height = 320;
  o.path = false;
  o.camera = ViewCamera{Eigen::Vector3d(0, 0, -0.1), 1.5, 90, 0};
  RgbImage strip;
  try {
    strip = cup_picture(world, {trace}, o);
  } catch (const RenderUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  ASSERT_EQ(strip.width, 2 + 5 * 242);
  const std::vector<double> times = frame_times(trace.front().t, trace.back().t, 5);
  int checked = 0;
  for (int k = 0; k < 5; ++k) {
    std::size_t i = 1;
    while (i + 1 < trace.size() && trace[i].t < times[k]) ++i;
    const double u = (times[k] - trace[i - 1].t) / (trace[i].t - trace[i - 1].t);
    const Eigen::Vector2d b = (1 - u) * trace[i - 1].ball + u * trace[i].ball;
    int n = 0;
    const auto seen = red_centroid(strip, 2 + k * 242, 2, 240, 320, &n);
    // Inside the cup, or behind the string, the ball is partly hidden and its centroid moves.
    if (!seen || n < 100) continue;
    const Eigen::Vector2d expected = project(*o.camera, 45, 240, 320, {b.x(), 0, b.y()});
    EXPECT_LT((*seen - expected).norm(), 1.0) << "frame " << k;
    ++checked;
  }
  EXPECT_GE(checked, 2);
}

// The 3-D cup's strip: the ball of the MuJoCo roll-out in each frame where the
// projection of its traced position at that frame's time says (closed form, as above).
TEST(Pictures, TheMujocoCupStripShowsTheSimulatedBall) {
  MujocoCupWorld world;
  MujocoCup cup(world);
  const Trajectory swing = cup_stroke(CupStroke{});
  std::vector<MujocoCupSample> trace;
  cup.simulate(swing.t, swing.y.col(0), swing.y.col(1), &trace);
  ASSERT_GT(trace.size(), 10u);
  PictureOptions o;
  o.frames = 6;
  o.width = 640;
  o.height = 480;
  o.path = false;
  o.camera = ViewCamera{Eigen::Vector3d(0, 0, 0), 1.6, 90, 0};
  RgbImage strip;
  try {
    strip = cup_picture(world, {trace}, o);
  } catch (const RenderUnavailable& e) {
    GTEST_SKIP() << e.what();
  }
  ASSERT_EQ(strip.width, 2 + 6 * 642);
  ASSERT_EQ(strip.height, 2 + 482);
  const std::vector<double> times = frame_times(trace.front().t, trace.back().t, 6);
  int checked = 0;
  for (int k = 0; k < 6; ++k) {
    std::size_t i = 1;
    while (i + 1 < trace.size() && trace[i].t < times[k]) ++i;
    const double u = (times[k] - trace[i - 1].t) / (trace[i].t - trace[i - 1].t);
    const Eigen::Vector3d b = (1 - u) * trace[i - 1].ball + u * trace[i].ball;
    int n = 0;
    const auto seen = red_centroid(strip, 2 + k * 642, 2, 640, 480, &n);
    // Inside the cup, or behind the string, the ball is partly hidden and its centroid moves.
    if (!seen || n < 150) continue;  // (a full ball: about 250 pixels)
    const Eigen::Vector2d expected = project(*o.camera, 45, 640, 480, b);
    EXPECT_LT((*seen - expected).norm(), 1.0) << "frame " << k << ": seen (" << seen->transpose()
                                              << "), projected (" << expected.transpose() << ")";
    ++checked;
  }
  EXPECT_GE(checked, 4);
  // The same roll-out drawn again, by a renderer of its own, gives the same bytes.
  const RgbImage again = cup_picture(world, {trace}, o);
  EXPECT_TRUE(again.pixels == strip.pixels);
}
