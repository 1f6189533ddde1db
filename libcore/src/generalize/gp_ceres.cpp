// The GP's hyperparameter search, in libdmptk_ceres.so (ceres_module.hpp): the one translation
// unit of the Gaussian process that calls Ceres Solver.
#include "ceres_module.hpp"
#include "dmptk/generalize/gp.hpp"
#include "quiet_ceres.hpp"

#include <ceres/ceres.h>

#include <cmath>
#include <exception>

namespace dmptk {

namespace {

// Negative log posterior (or likelihood) of the log-hyperparameters, for Ceres.
class NegativeLogPosterior final : public ceres::FirstOrderFunction {
 public:
  NegativeLogPosterior(const Eigen::MatrixXd& x, const Eigen::VectorXd& y, const GpOptions& o,
                       const Eigen::VectorXd& prior_centre,
                       detail::LogMarginalLikelihood* log_marginal_likelihood)
      : x_(x), y_(y), o_(o), centre_(prior_centre), log_ml_(log_marginal_likelihood) {}
  int NumParameters() const override { return static_cast<int>(centre_.size()); }
  bool Evaluate(const double* p, double* cost, double* gradient) const override {
    for (int i = 0; i < NumParameters(); ++i)
      if (!(std::abs(p[i]) < 25))
        return false;  // beyond e^25 of any sensible scale: reject the step
    Eigen::VectorXd g;
    const double ll =
        log_ml_(x_, y_, detail::gp_from_logs(p, x_.cols()), o_.jitter, gradient ? &g : nullptr);
    if (!std::isfinite(ll)) return false;
    // Per example, so that the first line-search step is of sensible size.
    const double m = static_cast<double>(y_.size());
    *cost = -ll / m;
    if (gradient)
      for (int i = 0; i < NumParameters(); ++i) gradient[i] = -g[i] / m;
    if (o_.prior) {
      const double w2 = o_.prior_width * o_.prior_width;
      for (int i = 0; i < NumParameters(); ++i) {
        const double d = p[i] - centre_[i];
        *cost += 0.5 * d * d / w2 / m;
        if (gradient) gradient[i] += d / w2 / m;
      }
    }
    return true;
  }

 private:
  const Eigen::MatrixXd& x_;
  const Eigen::VectorXd& y_;
  const GpOptions& o_;
  Eigen::VectorXd centre_;
  detail::LogMarginalLikelihood* log_ml_;
};

}  // namespace

extern "C" void dmptk_ceres_optimise_gp(const Eigen::MatrixXd& x, const Eigen::VectorXd& y,
                                        const GpOptions& options, const Eigen::VectorXd& centre,
                                        double noise_variance,
                                        detail::LogMarginalLikelihood* log_marginal_likelihood,
                                        detail::GpSearch& out) try {
  const Eigen::Index dims = x.cols();
  ceres::GradientProblemSolver::Options solver;
  solver.max_num_iterations = options.max_iterations;
  solver.logging_type = ceres::SILENT;
  solver.function_tolerance = 1e-12;
  solver.gradient_tolerance = 1e-10;
  detail::quiet_ceres();
  ceres::GradientProblem problem(
      new NegativeLogPosterior(x, y, options, centre, log_marginal_likelihood));
  // The likelihood has several maxima (a smooth fit, or all noise): a few
  // starts, shorter length scales and more noise, keep the best.
  out.best = INFINITY;
  for (double length_factor : {1.0, 0.3, 0.1})
    for (double noise : {noise_variance, 0.1}) {
      Eigen::VectorXd p = centre;
      p.head(dims).array() += std::log(length_factor);
      p[dims + 1] = std::log(noise);
      ceres::GradientProblemSolver::Summary summary;
      ceres::Solve(solver, problem, p.data(), &summary);
      if (!summary.IsSolutionUsable() || !(summary.final_cost < out.best)) continue;
      out.best = summary.final_cost;
      out.converged = summary.termination_type == ceres::CONVERGENCE;
      out.message = out.converged ? "" : summary.message;
      out.logs = p;
    }
} catch (const std::exception& e) {
  out.error = e.what();
} catch (...) {
  out.error = "unknown error";
}

}  // namespace dmptk
