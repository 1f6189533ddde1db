// Stage 2 (section III): learning on the manifold of the examples, a search
// over the query q of the generalization G(Z, q) (eq. 6).
//   fd:     eqs. (10)-(12): I = dim(q) axis perturbations dq_i, central
//           differences of the reward, gradient dQ^+ dJ (pseudo-inverse),
//           then a step of length alpha_m along it (see manifold.cpp).
//   const:  eq. (14): q_{m+1} = q_m + alpha e_m, e_m = target - outcome, when
//           the query and the target name the same quantities (throwing).
//   secant: ours: q_{m+1} = q_m + J^+ (target - outcome) with J, the Jacobian
//           of the outcome with respect to q, updated by Broyden's rule from
//           the roll-outs made; J_0 = I when query and target coincide, else
//           one finite-difference roll-out per query dimension.
// Every q stays in the convex hull of the example queries (projected onto it).
#pragma once

#include "dmptk/generalize.hpp"
#include "dmptk/rollouts.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <vector>

namespace dmptk {

enum class ManifoldMethod { fd, const_rate, secant };

struct ManifoldOptions {
  ManifoldMethod method = ManifoldMethod::secant;
  double precision = 0.01;      // stop when the error is at most this
  long max_rollouts = 100;
  double rate = 1.0;            // alpha of eq. (14); the fd step's damping
  double perturbation = 0.02;   // fd and the secant's start: dq_i as a fraction of the query range
  std::string success;          // if set: stop when this outcome column is nonzero (e.g. caught)
  double dt = -1;               // roll-out sample interval; < 0: the DMP's sample_dt
};

struct ManifoldResult {
  Eigen::VectorXd query;  // the best roll-out's
  Dmp dmp;                // its movement
  double error = 0;
  long rollouts = 0;      // in this search (replayed ones included)
  long updates = 0;       // parameter updates
  bool reached = false;
};

// `names`: the query's parameter names (the database's); `initial`: the start.
ManifoldResult learn_on_manifold(const Generalizer& generalizer, const Eigen::MatrixXd& example_queries,
                                 const std::vector<std::string>& names, const Eigen::VectorXd& initial,
                                 Rollouts& rollouts, const ManifoldOptions& options,
                                 const std::function<void(const std::string&)>& progress);

}  // namespace dmptk
