// The ceres fit's refinement in trajectory space, in libdmptk_ceres.so (ceres_module.hpp): the
// one translation unit of the DMP fit that calls Ceres Solver.
#include "ceres_module.hpp"
#include "dmptk/core/table.hpp"
#include "quiet_ceres.hpp"

#include <ceres/ceres.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>

namespace dmptk {

namespace {

// Residual of one sample in trajectory space: s_j . p - y_j, linear in p = [y0, g, v].
class SampleResidual final : public ceres::CostFunction {
 public:
  SampleResidual(const double* sensitivity, int size, double target)
      : s_(sensitivity), target_(target) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(size);
  }
  bool Evaluate(double const* const* p, double* residual, double** jacobian) const override {
    const int size = parameter_block_sizes()[0];
    double r = -target_;
    for (int i = 0; i < size; ++i) r += s_[i] * p[0][i];
    residual[0] = r;
    if (jacobian && jacobian[0])
      for (int i = 0; i < size; ++i) jacobian[0][i] = s_[i];
    return true;
  }

 private:
  const double* s_;
  double target_;
};

// sqrt(lambda) v: the ridge on the forcing weights (not on y0 and g).
class RidgeResidual final : public ceres::CostFunction {
 public:
  RidgeResidual(int size, double root_lambda) : size_(size), root_lambda_(root_lambda) {
    set_num_residuals(size - 2);
    mutable_parameter_block_sizes()->push_back(size);
  }
  bool Evaluate(double const* const* p, double* residual, double** jacobian) const override {
    for (int i = 2; i < size_; ++i) residual[i - 2] = root_lambda_ * p[0][i];
    if (jacobian && jacobian[0]) {
      std::fill(jacobian[0], jacobian[0] + (size_ - 2) * size_, 0.0);
      for (int i = 2; i < size_; ++i) jacobian[0][(i - 2) * size_ + i] = root_lambda_;
    }
    return true;
  }

 private:
  int size_;
  double root_lambda_;
};

double median(Eigen::VectorXd v) {
  std::sort(v.data(), v.data() + v.size());
  const Eigen::Index n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

// Samples from `measured` on are the rest tail, where the target is the goal itself: y(t) - g = 0.
// `all`: the responses of y at the samples (fit.cpp's sensitivities()).
extern "C" void dmptk_ceres_fit_trajectory_space(const Trajectory& demo, Eigen::Index measured,
                                                 const FitOptions& options, const Dmp& dmp,
                                                 const Eigen::VectorXd& amplitude,
                                                 const Eigen::MatrixXd& all,
                                                 detail::FitSolution& out) {
  int d = 0;
  try {
    detail::quiet_ceres();
    const int n = dmp.basis_size();
    const int size = n + 2;
    const Eigen::VectorXd z0_response = all.col(size);  // yd0 stays as the ls fit estimated it
    Eigen::MatrixXd s = all.leftCols(size);
    s.col(1).tail(demo.samples() - measured).array() -= 1.0;
    // Row-major copy so that each residual sees its contiguous row.
    const RowMatrix rows = s;
    const double lambda = options.ridge * s.rightCols(n).squaredNorm() / n;  // trace of S^T S
    out.solution.resize(size, dmp.dof_count());
    for (d = 0; d < dmp.dof_count(); ++d) {
      Eigen::VectorXd p(size);
      p[0] = dmp.y0[d];
      p[1] = dmp.g[d];
      p.tail(n) = dmp.w.col(d) * amplitude[d];
      Eigen::VectorXd target = demo.y.col(d);
      target.tail(demo.samples() - measured).setZero();
      target -= z0_response * (dmp.tau * dmp.start_velocity(d));
      const Eigen::VectorXd residual = s * p - target;
      double scale = options.loss_scale;
      if (scale < 0) {
        const double sigma = 1.4826 * median((residual.array() - median(residual)).abs().matrix());
        const double range =
            demo.y.col(d).head(measured).maxCoeff() - demo.y.col(d).head(measured).minCoeff();
        scale = (options.loss == RobustLoss::cauchy ? 2.385 : 1.345) *
                std::max(sigma, 1e-9 * range + 1e-12);
      }
      std::unique_ptr<ceres::LossFunction> loss;
      if (options.loss == RobustLoss::huber) loss = std::make_unique<ceres::HuberLoss>(scale);
      if (options.loss == RobustLoss::cauchy) loss = std::make_unique<ceres::CauchyLoss>(scale);
      ceres::Problem::Options problem_options;
      problem_options.loss_function_ownership = ceres::DO_NOT_TAKE_OWNERSHIP;
      ceres::Problem problem(problem_options);
      for (Eigen::Index j = 0; j < rows.rows(); ++j)
        problem.AddResidualBlock(new SampleResidual(rows.row(j).data(), size, target[j]),
                                 loss.get(), p.data());
      if (lambda > 0)
        problem.AddResidualBlock(new RidgeResidual(size, std::sqrt(lambda)), nullptr, p.data());
      // Without a rest tail nothing separates g from the last weights: keep g at the last sample.
      if (measured == demo.samples())
        problem.SetManifold(p.data(), new ceres::SubsetManifold(size, {1}));
      ceres::Solver::Options solver;
      solver.linear_solver_type = ceres::DENSE_QR;
      solver.max_num_iterations = options.max_iterations;
      solver.function_tolerance = 1e-12;
      solver.parameter_tolerance = 1e-12;
      solver.gradient_tolerance = 1e-14;
      solver.logging_type = ceres::SILENT;
      solver.num_threads = 1;
      ceres::Solver::Summary summary;
      ceres::Solve(solver, &problem, &summary);
      if (!summary.IsSolutionUsable() || !p.allFinite()) {
        out.failed_dof = d;
        out.message = summary.message;
        return;
      }
      out.solution.col(d) = p;
    }
  } catch (const std::exception& e) {
    out.failed_dof = d;
    out.message = e.what();
  } catch (...) {
    out.failed_dof = d;
    out.message = "unknown error";
  }
}

}  // namespace dmptk
