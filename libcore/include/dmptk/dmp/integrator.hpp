// Integration of a DMP (equations (1)-(3)) on a time grid.
//
// Scheme: in phase time s = t / tau the transformation system is linear with
// input u(s) = alpha_z beta_z g + f(x(s)). It is advanced exactly over each
// step (matrix exponential of the system augmented with a cubic input), with
// u over each step the cubic Hermite polynomial of its end values and slopes.
// f and df/ds are computed in closed form (the phase is exact, x = e^{-alpha_x s})
// on a uniform grid of step H <= min(0.01, 1/(8 N)) in s and carried to the
// integration points by that grid's cubic Hermite interpolant; output samples
// further apart than H are split into internal steps of at most H. Only the
// interpolation of f approximates: O(H^4). Start at y0 with z = tau yd0 (at rest without yd0).
#pragma once

#include "dmptk/core/trajectory.hpp"
#include "dmptk/dmp/dmp.hpp"

#include <Eigen/Core>

#include <vector>

namespace dmptk {

struct RollOutOptions {
  double dt = 0.002;           // output sample interval, seconds
  double duration = -1;        // seconds; < 0 means tau
  bool velocities = false;     // fill Trajectory::yd
  bool accelerations = false;  // fill Trajectory::ydd
};

// Reusable workspace: after a first call with the same sizes, the numeric work of
// roll_out allocates nothing (buffers are kept between calls).
class Integrator {
 public:
  // Integrates `dmp` and writes the samples into `out` (t, y and, if asked, yd, ydd).
  void roll_out(const Dmp& dmp, const RollOutOptions& options, Trajectory& out);
  // Positions at arbitrary increasing times t (t[0] is the start: y0, yd0).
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
  // f and df/ds (points x DOF) at the integration points s_.
  void forcing_on_grid(const Dmp& dmp);
  // cell_of_ and hermite_ for the integration points s_ on grid_ (cells of length cell).
  void hermite_weights(Eigen::Index cells, double cell);
  // Samples at times t; yd and ydd are filled when not null.
  void integrate(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y, Eigen::MatrixXd* yd,
                 Eigen::MatrixXd* ydd);

  Basis basis_;
  int basis_size_ = -1;
  DmpConstants constants_;
  StepMap map_;
  std::vector<int> substeps_;              // per sample interval
  Eigen::VectorXd sample_s_;               // samples, phase time
  std::vector<Eigen::Index> cell_of_;      // per integration point: its forcing-grid cell
  Eigen::MatrixXd hermite_;                // per integration point: u and the interpolation weights
  Eigen::VectorXd s_;                      // integration points, phase time
  Eigen::MatrixXd f_, df_;                 // integration points x DOF
  Eigen::VectorXd grid_, x_, sum_, dsum_;  // forcing grid: phase time, phase, scratch
  Eigen::VectorXd block_x_;                // a block of x_, for many basis functions
  Eigen::MatrixXd phi_, dphi_;             // forcing grid x basis
  Eigen::MatrixXd grid_f_, grid_df_;       // forcing grid x DOF
  Eigen::VectorXd amplitude_;
  Eigen::VectorXd y_, z_;  // per DOF, phase time
  // Reuse between calls (issue 16): the integration points, their cells and Hermite weights
  // depend only on the sample times, tau and the basis size; the basis on the forcing grid
  // only on those and the basis. They are kept while these stay the same (compared exactly).
  Eigen::VectorXd cached_t_;
  double cached_tau_ = -1;
  int cached_basis_ = -1;
  bool times_valid_ = false;       // s_, substeps_, grid_, cell_of_, hermite_ are for cached_*
  bool grid_basis_valid_ = false;  // x_, phi_, dphi_ are the basis on grid_
  // The uniform-grid check: from step map scan_from_h_, the steps give scan_map_ (fast or not).
  bool scan_valid_ = false, scan_fast_ = false;
  double scan_from_h_ = -1;
  StepMap scan_map_;
};

// Largest internal step in phase time for N basis functions.
double max_phase_step(int basis);

// A roll-out holds its whole trajectory and the integration's workspace in memory: about
// 110 bytes per sample and 20 per value (measured: 1e6 samples of 1 DOF take 144 MB, of 3 DOFs
// with velocities and accelerations 300 MB). roll_out refuses a trajectory that would take
// more than trajectory_memory_limit (2 GiB: 1.5e7 samples of one DOF).
inline double trajectory_bytes_per_sample(double values) { return 110 + 20 * values; }
inline constexpr double trajectory_memory_limit = 2147483648.0;

}  // namespace dmptk
