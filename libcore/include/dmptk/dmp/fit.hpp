// Fitting a DMP to one demonstration.
//
// tau is the demonstration's duration, y0 and g its first and last samples, yd0 its
// velocity at the first sample when it starts moving (see FitOptions::rest_speed; traj
// fits it with the weights), else the DMP starts at rest.
// The forcing-term targets follow from equation (1) with z = tau y':
//   f_target = tau^2 y'' - alpha_z (beta_z (g - y) - tau y')
// with y', y'' from the table or from the smoothing differentiator. A rest tail
// of rest_tail * tau (y = g, y' = y'' = 0) is appended to the demonstration, so
// that the forcing term learns to vanish after tau and the DMP stays at g
// instead of extrapolating the last weights.
//   lwr:   locally weighted regression per basis (Schaal and Atkeson):
//          w_k = sum Psi_k x f / sum Psi_k x^2.
//   ls:    global least squares on the normalised basis of eq. (4), with a ridge
//          lambda = ridge * trace(A^T A) / N.
//   ceres: starts from ls, then fits y0, g and w in trajectory space (the
//          integrated positions against the demonstration's) with a robust loss,
//          for noisy demonstrations such as motion capture.
//   traj:  linear least squares in trajectory space. The integrator's positions are
//          linear in the parameters, y(t_j) = a_j y0 + c_j g + sum_k S_jk v_k
//          (v = amplitude * w), with a, c, S the responses of the discrete integrator
//          itself to each parameter. With y0 and g fixed, the weights minimising
//          sum_j |y(t_j) - y_j|^2 + rest_weight sum_tail |y(t_j) - g|^2 + lambda |v|^2
//          are one linear problem, with lambda = ridge * trace(S^T S) / N as for ls (S^T S
//          with the tail's weight). No derivatives of the demonstration are needed. The default.
#pragma once

#include "dmptk/core/differentiate.hpp"
#include "dmptk/core/trajectory.hpp"
#include "dmptk/dmp/dmp.hpp"

#include <Eigen/Core>

#include <string>

namespace dmptk {

enum class FitMethod { lwr, ls, ceres, traj };
enum class RobustLoss { none, huber, cauchy };

struct FitOptions {
  int basis = 25;
  DmpConstants constants;
  FitMethod method = FitMethod::traj;
  double ridge = 1e-9;
  DifferentiatorOptions differentiator;
  RobustLoss loss = RobustLoss::huber;
  double loss_scale = -1;  // in position units; < 0: 1.345 (Huber) or 2.385 (Cauchy) robust sigmas
  int max_iterations = 100;
  double rest_tail = 0.5;  // fraction of tau; 0: none
  // traj: the weight of each rest-tail sample's squared error against a demonstration
  // sample's (1: all alike). The other methods ignore it. 0.3: the smallest tail error that
  // keeps traj the best reproduction at 10 basis (bench/fit-accuracy.sh, bench/README.md).
  double rest_weight = 0.3;
  // The demonstration starts moving (the DMP gets yd0) when some DOF's initial velocity
  // |yd(0)| tau is at least rest_speed times its range; else it starts at rest.
  double rest_speed = 0.01;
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

// Throws Error if the demonstration cannot be fitted (too few samples, g = y0 with amplitude
// scaling).
Dmp fit_dmp(const Trajectory& demo, const FitOptions& options);
// The demonstration's velocity at its first sample (its yd column, else the differentiator's
// estimate there) when it starts moving (see FitOptions::rest_speed); else empty (at rest).
Eigen::VectorXd initial_velocity(const Trajectory& demo, const FitOptions& options);
FitReport reproduction_error(const Dmp& dmp, const Trajectory& demo);

// The normal equations of the ls fit of one demonstration (with its rest
// tail): normal = sum_j phi_j phi_j^T, rhs = sum_j phi_j f_j^T with phi_j the
// columns phi_k(x_j) x_j of eq. (4) and f_j the forcing-term targets (divided
// by g - y0 with amplitude scaling). Its own tau and g give its targets. The
// ls weights are solve_ridge(normal, rhs); a weighted sum of several
// demonstrations' equations is their joint weighted least-squares problem.
struct NormalEquations {
  Eigen::MatrixXd normal;  // basis x basis, symmetric
  Eigen::MatrixXd rhs;     // basis x DOF
};
NormalEquations ls_normal_equations(const Trajectory& demo, const FitOptions& options);
// (normal + lambda I)^-1 rhs with lambda = ridge * trace(normal) / basis; adds lambda to normal's
// diagonal.
Eigen::MatrixXd solve_ridge(Eigen::MatrixXd& normal, const Eigen::MatrixXd& rhs, double ridge);

// Phase x_j (eq. 3) and forcing-term targets (samples x DOF) of sampled
// positions with their velocities and accelerations.
void forcing_targets(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const Eigen::MatrixXd& yd,
                     const Eigen::MatrixXd& ydd, const DmpConstants& constants, double tau,
                     const Eigen::VectorXd& g, Eigen::VectorXd& x, Eigen::MatrixXd& targets);
// The demonstration with yd, ydd filled (given, or by the differentiator) and
// `tail` seconds of rest at its last position appended at its mean sample interval.
Trajectory with_rest_tail(const Trajectory& demo, const DifferentiatorOptions& differentiator,
                          double tail);

}  // namespace dmptk
