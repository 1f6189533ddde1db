// A program outside dmptk, built against an installed libdmptk: integrates a
// DMP with zero shape weights (a critically damped reach, eqs. 1-3) and
// checks that it ends at its goal.
#include <dmptk/dmp/dmp.hpp>
#include <dmptk/dmp/integrator.hpp>

#include <cmath>
#include <cstdio>

int main() {
  dmptk::Dmp dmp;
  dmp.dofs = {"x", "z"};
  dmp.tau = 1;
  dmp.y0 = Eigen::Vector2d(0, 1);
  dmp.g = Eigen::Vector2d(0.5, 0.25);
  dmp.w = Eigen::MatrixXd::Zero(10, 2);
  dmptk::RollOutOptions options;
  options.duration = 2;
  dmptk::Trajectory trajectory;
  dmptk::Integrator().roll_out(dmp, options, trajectory);
  const Eigen::VectorXd end = trajectory.y.bottomRows(1).transpose();
  const double miss = (end - dmp.g).norm();
  std::printf("%ld samples, ends %.3g from the goal\n", static_cast<long>(trajectory.samples()),
              miss);
  return miss < 1e-3 ? 0 : 1;
}
