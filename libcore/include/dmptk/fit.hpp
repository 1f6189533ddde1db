// Fitting a DMP to one demonstration.
//
// tau is the demonstration's duration, y0 and g its first and last samples.
// The forcing-term targets follow from equation (1) with z = tau y':
//   f_target = tau^2 y'' - alpha_z (beta_z (g - y) - tau y')
// with y', y'' from the table or from the smoothing differentiator.
//   lwr:   locally weighted regression per basis (Schaal and Atkeson):
//          w_k = sum Psi_k x f / sum Psi_k x^2.
//   ls:    global least squares on the normalised basis of eq. (4), with a ridge
//          lambda = ridge * trace(A^T A) / N.
//   ceres: starts from ls, then fits y0, g and w in trajectory space (the
//          integrated positions against the demonstration's) with a robust loss,
//          for noisy demonstrations such as motion capture.
#pragma once

#include "dmptk/differentiate.hpp"
#include "dmptk/dmp.hpp"
#include "dmptk/trajectory.hpp"

#include <Eigen/Core>

#include <string>

namespace dmptk {

enum class FitMethod { lwr, ls, ceres };
enum class RobustLoss { none, huber, cauchy };

struct FitOptions {
  int basis = 25;
  DmpConstants constants;
  FitMethod method = FitMethod::ls;
  double ridge = 1e-9;
  DifferentiatorOptions differentiator;
  RobustLoss loss = RobustLoss::huber;
  double loss_scale = -1;  // in position units; < 0: 1.345 (Huber) or 2.385 (Cauchy) robust sigmas
  int max_iterations = 100;
};

// How well the fitted DMP, integrated at the demonstration's times, reproduces it.
struct FitReport {
  Eigen::VectorXd range;    // per DOF: max - min of the demonstration
  Eigen::VectorXd rms;      // per DOF
  Eigen::VectorXd max_abs;  // per DOF
  int iterations = 0;       // Ceres iterations (ceres method)
};

const char* to_string(FitMethod method);
const char* to_string(RobustLoss loss);

// Throws Error if the demonstration cannot be fitted (too few samples, g = y0 with amplitude scaling).
Dmp fit_dmp(const Trajectory& demo, const FitOptions& options);
FitReport reproduction_error(const Dmp& dmp, const Trajectory& demo);

// Phase x_j (eq. 3) and forcing-term targets (samples x DOF) of a demonstration.
void forcing_targets(const Trajectory& demo, const DmpConstants& constants, double tau, const Eigen::VectorXd& g,
                     const DifferentiatorOptions& differentiator, Eigen::VectorXd& x, Eigen::MatrixXd& targets);

}  // namespace dmptk
