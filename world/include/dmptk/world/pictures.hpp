// Pictures of roll-outs (throw-sim --render, cup-sim --render): a strip of
// frames at evenly spaced times from the first sample to the last, one row of
// frames per roll-out, drawn by render.hpp's MuJoCo renderer. The ball's path
// so far is drawn as small yellow dots.
#pragma once

#include "dmptk/world/cup.hpp"
#include "dmptk/world/cup_mujoco.hpp"
#include "dmptk/world/kinematics.hpp"
#include "dmptk/world/mjcf.hpp"
#include "dmptk/world/render.hpp"
#include "dmptk/world/throwing.hpp"

#include <optional>
#include <vector>

namespace dmptk {

struct PictureOptions {
  int frames = 6;                 // per roll-out, 1 to 64
  int width = 320, height = 240;  // of one frame, pixels
  // Default: fitted to everything shown (fit_camera), at `azimuth` and
  // `elevation` when given, else from the side of the throw (or of the cup's plane).
  std::optional<ViewCamera> camera;
  std::optional<double> azimuth, elevation;
  bool path = true;
};

// The times of the frames: frames evenly from t0 to t1 (t1 alone for one frame).
std::vector<double> frame_times(double t0, double t1, int frames);

// The free camera at `azimuth` and `elevation` that looks at the centre of the
// points' bounding box from the least distance that keeps every point inside
// 90% of the frame's width and height (fovy degrees, aspect width/height).
ViewCamera fit_camera(const std::vector<Eigen::Vector3d>& points, double azimuth, double elevation,
                      double fovy, double aspect);
// The azimuth (degrees) that shows the horizontal direction d going to the right.
double side_azimuth(const Eigen::Vector2d& d);

// The throwing world (MjcfRole::picture of the chain): every roll-out a row.
// Throws Error when there is no roll-out or one is empty, RenderUnavailable
// when no GL context can be made.
RgbImage throw_picture(const Chain& chain, const MjcfOptions& model,
                       const std::vector<std::vector<ThrowSample>>& rollouts,
                       const PictureOptions& options);

// The cup world: the cup (its profile in the x-z plane and the same turned
// about its axis), the ball and the string, in the vertical plane y = 0.
std::string cup_mjcf(const CupWorld& world);
RgbImage cup_picture(const CupWorld& world, const std::vector<std::vector<CupSample>>& rollouts,
                     const PictureOptions& options);

// The 3-D MuJoCo cup (cup_mjcf's picture model): the cup at each sample's rim
// centre, the ball where it was, the string straight from the anchor under the
// cup's bottom to the ball's centre (the tendon, limited but never wrapped, is
// that segment). The default camera faces the plane of the swing (azimuth 90,
// elevation -8), fitted to the cup and the ball over the whole roll-out.
RgbImage cup_picture(const MujocoCupWorld& world,
                     const std::vector<std::vector<MujocoCupSample>>& rollouts,
                     const PictureOptions& options);

}  // namespace dmptk
