// Private to libdmptk: the parts that call Ceres Solver (the ceres fit, the GP's hyperparameter
// search) are in a module of their own, libdmptk_ceres.so, loaded when first called. Ceres and
// the ~20 shared libraries it needs (glog, gflags, SuiteSparse, BLAS, LAPACK...) are then not
// loaded and relocated at the start of every tool: most tools never call it (bench/README.md,
// "Speed of the DMP layer").
//
// The module links Ceres but not libdmptk: a tool holds a static libdmptk (doc/design.md §2,
// "Linking"), and a module needing libdmptk.so would load a second copy beside it. So the module
// uses only libdmptk's headers (inline members, types), is given any other function of libdmptk
// as a pointer, and reports failures in its results: no exception crosses its boundary (a tool
// may hold its own static libstdc++ while the module and Ceres use the shared one).
#pragma once

#include "dmptk/dmp/dmp.hpp"
#include "dmptk/dmp/fit.hpp"
#include "dmptk/generalize/gp.hpp"

#include <Eigen/Core>

#include <cmath>

#include <string>

namespace dmptk::detail {

// The address of `name` in libdmptk_ceres.so, found beside libdmptk.so (then on the search
// path). Loaded once per process (RTLD_NODELETE: it stays). Throws a data error if it cannot be
// loaded.
void* ceres_symbol(const char* name);

// The ceres fit's trajectory-space refinement (fit.cpp): samples from `measured` on are the rest
// tail; `all` holds the integrator's responses at the samples. Column d of `solution` becomes
// DOF d's [y0, g, v] (v = amplitude * w), from the start dmp.y0, dmp.g, dmp.w. On failure
// `failed_dof` is the DOF and `message` says why (-1: every DOF solved).
struct FitSolution {
  Eigen::MatrixXd solution;  // (basis + 2) x DOFs
  int failed_dof = -1;
  std::string message;
};
using FitTrajectorySpace = void(const Trajectory& demo, Eigen::Index measured,
                                const FitOptions& options, const Dmp& dmp,
                                const Eigen::VectorXd& amplitude, const Eigen::MatrixXd& all,
                                FitSolution& out);
inline constexpr const char* fit_trajectory_space_name = "dmptk_ceres_fit_trajectory_space";

// The GP's search for its log-hyperparameters from a few starts around `centre` (gp.cpp).
// The log marginal likelihood is given by libdmptk (GaussianProcess::log_marginal_likelihood,
// wrapped so that it does not throw: NaN instead).
struct GpSearch {
  double best = 0;  // the best start's cost (not finite: no usable start)
  bool converged = false;
  std::string message;
  Eigen::VectorXd logs;  // the best start's solution
  std::string error;     // not empty: the search itself failed (an exception in the module)
};
using LogMarginalLikelihood = double(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                     const GpHyperparameters& hyper, double jitter,
                                     Eigen::VectorXd* gradient) noexcept;
using OptimiseGp = void(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                        const GpOptions& options, const Eigen::VectorXd& centre,
                        double noise_variance, LogMarginalLikelihood* log_marginal_likelihood,
                        GpSearch& out);
inline constexpr const char* optimise_gp_name = "dmptk_ceres_optimise_gp";

template <class F>
F* ceres_function(const char* name) {
  return reinterpret_cast<F*>(ceres_symbol(name));
}

// Log-hyperparameters [log l_1..log l_D, log s_f^2, log s_n^2] to hyperparameters.
inline GpHyperparameters gp_from_logs(const double* p, Eigen::Index dims) {
  GpHyperparameters h;
  h.length.resize(dims);
  for (Eigen::Index i = 0; i < dims; ++i) h.length[i] = std::exp(p[i]);
  h.signal_variance = std::exp(p[dims]);
  h.noise_variance = std::exp(p[dims + 1]);
  return h;
}

}  // namespace dmptk::detail
