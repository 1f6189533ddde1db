// A model-based stage 3 (our addition, power-learn --method model): a trust-region
// Gauss-Newton step on a local linear model of the few targeted outcome dimensions, fitted to
// the roll-outs already made, in a subspace of theta.
//
// Coordinates: u = (theta - theta_0) / sigma_0 entry by entry (sigma_0 the exploration scale
// that PoWER and CMA-ES use), and z = B^T u, B an n x k orthonormal basis of k seeded random
// directions (Gaussian vectors, Gram-Schmidt; k = n: the whole space). The residual of a
// roll-out is r = sqrt(w) (o - t) over the target's columns, so that |r| is the error
// (target.hpp).
//  - Probes: theta_c + sigma_0 (H B_j) for each direction j (independent roll-outs); the centre
//    c then moves to the best of them.
//  - Model: r ~ a + J z, z = B^T (u - u_c), by least squares over every roll-out told, weighted
//    by exp(-|u - u_c|^2 / (2 rho^2)), rho = max(D, 2 H), leaving out those whose error is more
//    than 3 times the centre's (exact for a linear outcome; for a rough one, an average).
//  - Step: dz = -J^+ a, the minimum-norm Gauss-Newton step (the least-squares one when the
//    target cannot be met in the subspace); when longer than the trust radius D, the step of
//    length D that minimises the model's |r| (Levenberg-Marquardt: dz = -J^T (J J^T + l)^-1 a).
//    The step is taken (the centre moves) when the error falls, and D doubles when the step
//    was at the radius; else D halves.
//  - Stall: after `stall` steps in a row that did not lower the error, or a step of less than
//    1e-9 (the subspace holds no better point by the model), k more directions join B (up to
//    n): B keeps J's rows lifted to u (B J^T) and the last step, and random directions fill
//    it; all of B is probed at the centre, and D is reset. A subspace that is already the whole
//    space gets a new random basis instead.
//  - Broyden (option): the model is fitted after a probe set only; after each step dz with
//    the residual's change dr, taken or not, J += (dr - J dz) dz^T / |dz|^2 (Broyden's rank-1
//    "good" update: the least change of J, in the Frobenius norm, that satisfies the secant
//    J dz = dr), and the model's a is the centre's residual r_c itself.
//  - Shrink (option, F < 1): a probe set's H and the radius D it resets to are scaled by
//    max(e_c / e_0, F), e_c the centre's error and e_0 the start's: near the target the
//    probes measure the outcome at the scale of the step still to make.
#pragma once

#include "dmptk/core/rng.hpp"

#include <Eigen/Core>

#include <cstdint>
#include <vector>

namespace dmptk {

struct ModelOptions {
  int directions = 34;   // k: the subspace's first size, and its growth at a stall
  double probe = 8.0;    // H: a probe's length, in units of sigma_0
  double radius = 8.0;   // the first trust radius D, in units of sigma_0
  int stall = 2;         // failed steps in a row before the subspace grows
  bool broyden = false;  // between probe sets, rank-1 updates of J instead of fits
  double shrink = 1;     // F: probes and reset radius times max(e_c / e_0, F); 1: fixed
};

class SubspaceModel {
 public:
  // `theta` the start (already executed), `residual` its residual.
  SubspaceModel(Eigen::VectorXd theta, Eigen::VectorXd sigma, Eigen::VectorXd residual,
                ModelOptions options, std::uint64_t seed);

  // The next roll-outs: the probes (independent of each other) or one step.
  const std::vector<Eigen::VectorXd>& propose() const { return proposal_; }
  // The thetas executed for the proposal (the learner's, after the movement's limits) and
  // their residuals, in order; fewer than proposed only when the run is over.
  void tell(const std::vector<Eigen::VectorXd>& thetas,
            const std::vector<Eigen::VectorXd>& residuals);

  bool probing() const { return probing_; }  // the proposal is a set of probes
  const Eigen::VectorXd& centre() const { return theta_c_; }  // the best theta told
  double centre_error() const { return r_c_.norm(); }
  int dimension() const { return static_cast<int>(b_.cols()); }
  double radius() const { return radius_; }
  long updates() const { return updates_; }  // steps and probe sets told
  const Eigen::MatrixXd& jacobian() const { return j_; }  // of r in z, the model's
  const Eigen::VectorXd& model_residual() const { return a_; }  // the model's a
  const Eigen::MatrixXd& basis() const { return b_; }     // B, in u coordinates
  // The step of length `radius` that minimises |r + J dz| (Levenberg-Marquardt's).
  static Eigen::VectorXd trust_step(const Eigen::MatrixXd& j, const Eigen::VectorXd& r,
                                    double radius);
  // Broyden's update of J for the step dz (nonzero) and the residual's change dr.
  static Eigen::MatrixXd broyden_update(const Eigen::MatrixXd& j, const Eigen::VectorXd& dz,
                                        const Eigen::VectorXd& dr);

 private:
  Eigen::VectorXd to_u(const Eigen::VectorXd& theta) const;
  double scale() const;  // max(e_c / e_0, F)
  Eigen::VectorXd to_theta(const Eigen::VectorXd& u) const;
  void grow(int count);
  void add_direction(Eigen::VectorXd v);
  void rebase();
  void fit();
  std::vector<Eigen::VectorXd> us_, rs_;
  Eigen::VectorXd a_;
  void probe_all();
  void propose_step();
  void widen();
  void move_centre(const Eigen::VectorXd& theta, const Eigen::VectorXd& residual);
  ModelOptions options_;
  Eigen::VectorXd theta0_, sigma_, theta_c_, r_c_, u_c_, step_u_;
  Eigen::MatrixXd b_, j_;
  std::vector<Eigen::VectorXd> proposal_;
  bool probing_ = true;
  double radius_, probe_;  // D, and the probe set's H
  int failures_ = 0, size_ = 0;
  long updates_ = 0;
  Rng rng_;
};

}  // namespace dmptk
