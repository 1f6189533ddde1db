// Smoothing differentiator for sampled trajectories.
//
// Local polynomial least squares (Savitzky-Golay generalised to uneven
// sampling): at each sample a polynomial of degree `degree` (default 3) is
// fitted to the 2k+1 nearest samples (k = half_window, default 3; the window is
// shifted inward at the ends), and its first and second derivatives there are
// the estimates. Exact for polynomials up to the degree.
#pragma once

#include <Eigen/Core>

namespace dmptk {

struct DifferentiatorOptions {
  int half_window = 3;
  int degree = 3;
};

// yd and ydd get the shape of y (samples x DOF). t must be strictly increasing.
void differentiate(const Eigen::VectorXd& t, const Eigen::MatrixXd& y,
                   const DifferentiatorOptions& options, Eigen::MatrixXd& yd, Eigen::MatrixXd& ydd);

}  // namespace dmptk
