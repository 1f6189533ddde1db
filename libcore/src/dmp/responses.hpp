// The traj fit's normal equations, accumulated while the responses they are made of are
// integrated (private to libdmptk; fit.cpp uses it).
//
// The integrator's positions are linear in the parameters: at each row j (the demonstration's
// samples, then its rest tail) y(t_j) = a_j y0 + c_j g + sum_k S_jk v_k + S_jz z0, with a, c, S
// the responses of the discrete integrator (Integrator: the same phase grid, forcing grid,
// Hermite interpolation and step maps) to y0, g, each v_k = amplitude * w_k and z0 = tau yd0.
// They are those of N + 3 unit DOFs, shared by every DOF of the demonstration, so they are
// integrated together, one sample after the other, and each row is folded into
// sum_j w_j s_j s_j^T and sum_j w_j s_j (y_j - a_j y0 - c_j g)^T as it is made: memory is
// O(N^2 + N DOF), nothing of size samples x N is made.
#pragma once

#include "dmptk/core/trajectory.hpp"
#include "dmptk/dmp/dmp.hpp"

#include <Eigen/Core>

namespace dmptk::detail {

struct TrajEquations {
  Eigen::MatrixXd normal;  // unknowns x unknowns, the lower triangle only
  Eigen::MatrixXd rhs;     // unknowns x DOF
};

// Rows: the demonstration's samples (target y_j) then `tail` rows at tail_dt intervals after its
// last sample (target g). s_j = (S_j1 .. S_jN), and S_jz last when `moving`. w_j = 1 on the
// samples and rest_weight on the tail. The unit responses use `constants` without amplitude
// scaling (v is amplitude * w) and the DMP's tau.
TrajEquations traj_normal_equations(const Trajectory& demo, Eigen::Index tail, double tail_dt,
                                    const DmpConstants& constants, int basis, double tau,
                                    const Eigen::VectorXd& y0, const Eigen::VectorXd& g,
                                    bool moving, double rest_weight);

}  // namespace dmptk::detail
