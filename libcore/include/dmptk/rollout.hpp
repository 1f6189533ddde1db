// Integration of a DMP (equations (1)-(3)) on a time grid.
//
// Scheme: in phase time s = t / tau the transformation system is linear with
// input u(s) = alpha_z beta_z g + f(x(s)). It is advanced exactly over each
// step (matrix exponential of the system augmented with a cubic input), with
// u interpolated between step ends by a cubic Hermite polynomial built from
// u and du/ds, both known in closed form. The phase is exact (x = e^{-alpha_x s}).
// Only the interpolation of f approximates: O(h^4). Output samples are split
// into internal steps of at most min(0.01, 1/(8 N)) in s. Start at rest (z = 0).
#pragma once

#include "dmptk/dmp.hpp"
#include "dmptk/trajectory.hpp"

#include <Eigen/Core>

namespace dmptk {

struct RollOutOptions {
  double dt = 0.002;            // output sample interval, seconds
  double duration = -1;         // seconds; < 0 means tau
  bool velocities = false;      // fill Trajectory::yd
  bool accelerations = false;   // fill Trajectory::ydd
};

// Reusable workspace: after the first call with a given size, roll_out allocates nothing.
class Integrator {
 public:
  // Integrates `dmp` and writes the samples into `out` (t, y and, if asked, yd, ydd).
  void roll_out(const Dmp& dmp, const RollOutOptions& options, Trajectory& out);
  // Positions at arbitrary increasing times t (t[0] is the start, at rest in y0).
  void positions_at(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y);

  // The linear map of one step of length h (in s) for given constants:
  // [y; z](h) = Phi [y; z](0) + G.col(0) u0 + G.col(1) h u0' + G.col(2) u1 + G.col(3) h u1'.
  struct StepMap {
    double h = -1;
    Eigen::Matrix2d phi;
    Eigen::Matrix<double, 2, 4> gamma;
  };
  static StepMap step_map(double alpha_z, double beta_z, double h);

 private:
  void prepare(const Dmp& dmp);
  void forcing(const Dmp& dmp, double s);  // fills f_, df_ for phase time s
  // Samples at times t; yd and ydd are filled when not null.
  void integrate(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y, Eigen::MatrixXd* yd,
                 Eigen::MatrixXd* ydd);

  Basis basis_;
  int basis_size_ = -1;
  DmpConstants constants_;
  StepMap map_;
  Eigen::VectorXd phi_, dphi_, scratch_;
  Eigen::VectorXd f_, df_;  // per DOF: f and df/ds
  Eigen::VectorXd amplitude_;
  Eigen::VectorXd y_, z_, u0_, du0_;  // per DOF, phase time
};

// Largest internal step in phase time for N basis functions.
double max_phase_step(int basis);

}  // namespace dmptk
