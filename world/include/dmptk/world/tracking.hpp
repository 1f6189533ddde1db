// Estimating a ball's flight from camera observations: a robust ballistic fit.
//
// Model (no drag, the default): p(t) = p0 + v0 (t - t0) - g/2 (t - t0)^2 z, with t0 the first
// observation time. It is linear in (p0, v0): a plain least-squares solution
// starts a Ceres fit with a robust loss on each observation's 3-D residual, so
// that gross outliers (wrong blobs, reflections) do not pull the estimate.
#pragma once

#include "dmptk/dmp/fit.hpp"
#include "dmptk/world/ballistics.hpp"

#include <Eigen/Core>

namespace dmptk {

struct TrackOptions {
  RobustLoss loss = RobustLoss::huber;
  double loss_scale =
      0.01;  // m: residuals beyond it count as outliers (Huber: linear; Cauchy: fading)
  double gravity = standard_gravity;
  // With drag, the model is throw-sim's flight with quadratic drag (integrated
  // by RK4 at `step`), fitted by Ceres from the drag-free solution.
  bool drag = false;
  Ball ball;
  double step = 5e-3;
  int max_iterations = 50;
  FlightOptions flight() const;
};

struct BallisticFit {
  double t0 = 0;
  Eigen::Vector3d p0 = Eigen::Vector3d::Zero();  // position at t0
  Eigen::Vector3d v0 = Eigen::Vector3d::Zero();  // velocity at t0
  double rms = 0;                                // RMS residual norm over the inliers, m
  int inliers = 0;                               // observations within 3 loss scales of the fit
};

// t (n), xyz (n x 3); needs at least 3 observations at distinct times. Throws Error otherwise.
BallisticFit fit_ballistic(const Eigen::VectorXd& t, const Eigen::MatrixXd& xyz,
                           const TrackOptions& options);

}  // namespace dmptk
