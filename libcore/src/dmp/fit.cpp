// The DMP fit (the ceres method's trajectory-space step is in fit_ceres.cpp).
#include "dmptk/dmp/fit.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/dmp/integrator.hpp"

#include "ceres_module.hpp"
#include "responses.hpp"

#include <Eigen/Cholesky>

#include <algorithm>
#include <cmath>
#include <memory>

namespace dmptk {

const char* to_string(FitMethod method) {
  switch (method) {
    case FitMethod::lwr: return "lwr";
    case FitMethod::ls: return "ls";
    case FitMethod::ceres: return "ceres";
    case FitMethod::traj: return "traj";
  }
  return "?";
}

const char* to_string(RobustLoss loss) {
  switch (loss) {
    case RobustLoss::none: return "none";
    case RobustLoss::huber: return "huber";
    case RobustLoss::cauchy: return "cauchy";
  }
  return "?";
}

namespace {

// Columns: response of y(t_j) to y0, to g, to each v_k = amplitude * w_k and to z0 = tau yd0,
// all through the same discrete integrator that dmp-run uses (so the fit is exact for it).
Eigen::MatrixXd sensitivities(const Eigen::VectorXd& t, const DmpConstants& constants, int basis,
                              double tau) {
  Dmp unit;
  unit.constants = constants;
  unit.constants.forcing_scale = ForcingScale::none;
  unit.tau = tau;
  const int size = basis + 3;
  unit.dofs.resize(static_cast<std::size_t>(size), "p");
  unit.y0 = Eigen::VectorXd::Zero(size);
  unit.yd0 = Eigen::VectorXd::Zero(size);
  unit.g = Eigen::VectorXd::Zero(size);
  unit.w = Eigen::MatrixXd::Zero(basis, size);
  unit.y0[0] = 1;
  unit.g[1] = 1;
  for (int k = 0; k < basis; ++k) unit.w(k, k + 2) = 1;
  unit.yd0[size - 1] = 1 / tau;  // z0 = 1
  Integrator integrator;
  Eigen::MatrixXd s;
  integrator.positions_at(unit, t, s);
  return s;
}

// Metadata that must not become a theta column: the dmp table's own keys and names.
bool reserved_parameter(const std::string& key) {
  if (is_dmp_constant_key(key)) return true;
  for (const char* r : {"fit", "sample_dt", "tau", "t", "rollout"})
    if (key == r) return true;
  return key.starts_with("y0.") || key.starts_with("yd0.") || key.starts_with("g.") ||
         (key.size() > 1 && key[0] == 'w' && std::isdigit(static_cast<unsigned char>(key[1])));
}

// Basis::normalised's phi (the same numbers) without its d phi / dx, which the fits do not use.
void normalised_basis(const Basis& basis, const Eigen::VectorXd& x, Eigen::MatrixXd& phi,
                      Eigen::VectorXd& sum) {
  basis.activations(x, phi);
  sum = phi.rowwise().sum();
  for (int k = 0; k < basis.size(); ++k) phi.col(k).array() /= sum.array();
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!(sum[i] > 1e-250)) {  // every Psi_k underflows: the scalar, shifted form
      Eigen::VectorXd p(basis.size()), d(basis.size()), s(basis.size());
      basis.normalised(x[i], p, d, s);
      phi.row(i) = p.transpose();
    }
}

// Normal equations of eq. (4)'s columns phi_k(x) x over every phase in
// `phase` (the first `measured` rows have targets, the rest target 0): returns
// A (lower triangle) and adds the right-hand sides to rhs. Accumulated over
// blocks of rows, so memory stays small whatever the length of the demonstration.
Eigen::MatrixXd ls_normal_matrix(const Basis& basis, const Eigen::VectorXd& phase,
                                 Eigen::Index measured_rows, const Eigen::MatrixXd& targets,
                                 Eigen::MatrixXd& rhs) {
  const int n = basis.size();
  const Eigen::Index rows = phase.size();
  constexpr Eigen::Index block = 256;
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n), rows_basis;
  Eigen::VectorXd x_block, sum;
  for (Eigen::Index start = 0; start < rows; start += block) {
    const Eigen::Index len = std::min(block, rows - start),
                       measured = std::clamp<Eigen::Index>(measured_rows - start, 0, len);
    x_block = phase.segment(start, len);
    normalised_basis(basis, x_block, rows_basis, sum);
    rows_basis.array().colwise() *= x_block.array();
    normal.selfadjointView<Eigen::Lower>().rankUpdate(rows_basis.transpose());
    if (measured > 0)
      rhs.noalias() +=
          rows_basis.topRows(measured).transpose() * targets.middleRows(start, measured);
  }
  return normal;
}

// The phases of a demonstration's samples followed by those of its rest tail.
Eigen::VectorXd phases_with_tail(const Eigen::VectorXd& x, double alpha_x, Eigen::Index tail) {
  const Eigen::Index samples = x.size();
  Eigen::VectorXd all(samples + tail);
  all.head(samples) = x;
  for (Eigen::Index k = 1; k <= tail; ++k)
    all[samples + k - 1] =
        std::exp(-alpha_x * (1.0 + static_cast<double>(k) / static_cast<double>(samples - 1)));
  return all;
}

Eigen::Index tail_samples(double rest_tail, Eigen::Index samples) {
  return static_cast<Eigen::Index>(std::floor(rest_tail * static_cast<double>(samples - 1) + 1e-9));
}

// The traj fit: the sample times followed by `tail` samples of rest at the mean interval; the
// responses S of the integrator to y0, g, each v_k and z0 there, folded into the normal
// equations as they are integrated (responses.hpp); then one ridge least-squares problem for
// all DOFs at once (S is the same for every DOF): in v, and in z0 too when the DMP starts
// moving (then dmp.yd0 is set to the fitted z0 / tau). Returns v.
Eigen::MatrixXd fit_traj(const Trajectory& demo, Eigen::Index tail, const FitOptions& options,
                         Dmp& dmp) {
  const Eigen::Index samples = demo.samples();
  const int n = options.basis;  // (dmp.w is not made yet)
  const double dt = dmp.tau / static_cast<double>(samples - 1);
  const bool moving = dmp.starts_moving();
  // sum over the samples + rest_weight * sum over the tail
  detail::TrajEquations eq =
      detail::traj_normal_equations(demo, tail, dt, dmp.constants, n, dmp.tau, dmp.y0, dmp.g,
                                    moving, tail == 0 ? 1.0 : options.rest_weight);
  Eigen::MatrixXd& normal = eq.normal;
  const Eigen::MatrixXd& rhs = eq.rhs;
  // The ridge on the weights only: lambda = ridge * trace(S_v^T S_v) / N, as for ls.
  const double lambda = options.ridge * normal.diagonal().head(n).sum() / n;
  if (!std::isfinite(lambda))
    throw_data("", "the ridge (" + format_number(options.ridge) +
                       " times the mean of the normal matrix's diagonal) is not a finite number; "
                       "give a smaller " +
                       parameter("ridge", "ridge"));
  normal.diagonal().head(n).array() += lambda;
  const Eigen::MatrixXd solution = normal.selfadjointView<Eigen::Lower>().ldlt().solve(rhs);
  if (moving) dmp.yd0 = solution.row(n).transpose() / dmp.tau;
  return solution.topRows(n);
}

}  // namespace

Eigen::MatrixXd solve_ridge(Eigen::MatrixXd& normal, const Eigen::MatrixXd& rhs, double ridge) {
  const double lambda = ridge * normal.trace() / static_cast<double>(normal.rows());
  if (!std::isfinite(lambda) || !std::isfinite(normal.trace() + lambda))
    throw_data("", "the ridge (" + format_number(ridge) +
                       " times the mean of the normal matrix's diagonal) is not a finite number; "
                       "give a smaller " +
                       parameter("ridge", "ridge"));
  normal.diagonal().array() += lambda;
  return normal.selfadjointView<Eigen::Lower>().ldlt().solve(rhs);
}

NormalEquations ls_normal_equations(const Trajectory& demo, const FitOptions& options) {
  const Eigen::Index samples = demo.samples();
  if (samples < 2) throw_data("", "a demonstration needs at least two samples");
  if (options.basis > samples)
    throw_data("", std::to_string(options.basis) +
                       " basis functions need at least as many samples; the demonstration has " +
                       std::to_string(samples));
  const double tau = demo.t[samples - 1] - demo.t[0];
  if (!(std::isfinite(tau) && tau > 0))
    throw_data("", "the demonstration's duration is not a finite positive number of seconds");
  const Eigen::VectorXd y0 = demo.y.row(0).transpose(), g = demo.y.row(samples - 1).transpose();
  Eigen::MatrixXd velocity, acceleration;
  if (demo.yd.size() == 0 || demo.ydd.size() == 0)
    differentiate(demo.t, demo.y, options.differentiator, velocity, acceleration);
  Eigen::VectorXd x;
  Eigen::MatrixXd targets;
  forcing_targets(demo.t, demo.y, demo.yd.size() ? demo.yd : velocity,
                  demo.ydd.size() ? demo.ydd : acceleration, options.constants, tau, g, x, targets);
  if (options.constants.forcing_scale == ForcingScale::amplitude)
    for (Eigen::Index d = 0; d < targets.cols(); ++d) {
      if (g[d] == y0[d])
        throw_data("", "forcing_scale=amplitude needs g != y0, but DOF '" +
                           demo.dofs[static_cast<std::size_t>(d)] + "' ends where it starts");
      targets.col(d) /= g[d] - y0[d];
    }
  const Basis basis(options.basis, options.constants);
  NormalEquations ne;
  ne.rhs = Eigen::MatrixXd::Zero(options.basis, demo.dof_count());
  ne.normal = ls_normal_matrix(
      basis,
      phases_with_tail(x, options.constants.alpha_x, tail_samples(options.rest_tail, samples)),
      samples, targets, ne.rhs);
  ne.normal.triangularView<Eigen::StrictlyUpper>() = ne.normal.transpose();
  return ne;
}

void forcing_targets(const Eigen::VectorXd& t, const Eigen::MatrixXd& y, const Eigen::MatrixXd& yd,
                     const Eigen::MatrixXd& ydd, const DmpConstants& c, double tau,
                     const Eigen::VectorXd& g, Eigen::VectorXd& x, Eigen::MatrixXd& targets) {
  x = (-(c.alpha_x / tau) * (t.array() - t[0])).exp();
  targets.resize(y.rows(), y.cols());
  // Equation (1) with z = tau y' solved for f.
  for (Eigen::Index d = 0; d < y.cols(); ++d)
    targets.col(d).array() =
        tau * tau * ydd.col(d).array() -
        c.alpha_z * (c.beta_z * (g[d] - y.col(d).array()) - tau * yd.col(d).array());
}

Trajectory with_rest_tail(const Trajectory& demo, const DifferentiatorOptions& differentiator,
                          double tail) {
  Trajectory out = demo;
  if (out.yd.size() == 0 || out.ydd.size() == 0) {
    Eigen::MatrixXd vel, acc;
    differentiate(demo.t, demo.y, differentiator, vel, acc);
    if (out.yd.size() == 0) out.yd = vel;
    if (out.ydd.size() == 0) out.ydd = acc;
  }
  const Eigen::Index n = demo.samples();
  const double duration = demo.t[n - 1] - demo.t[0];
  const double dt = duration / static_cast<double>(n - 1);
  const auto extra = static_cast<Eigen::Index>(std::floor(tail * duration / dt + 1e-9));
  if (extra <= 0) return out;
  const auto grow = [&](Eigen::MatrixXd& m, const Eigen::RowVectorXd& rest) {
    m.conservativeResize(n + extra, Eigen::NoChange);
    m.bottomRows(extra).rowwise() = rest;
  };
  out.t.conservativeResize(n + extra);
  for (Eigen::Index i = n; i < n + extra; ++i)
    out.t[i] = demo.t[n - 1] + static_cast<double>(i - n + 1) * dt;
  const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(demo.y.cols());
  grow(out.y, demo.y.row(n - 1));
  grow(out.yd, zero);
  grow(out.ydd, zero);
  return out;
}

namespace {

// The demonstration's numeric metadata as task parameters, and the fit's own metadata.
void finish_fit(const Trajectory& demo, const FitOptions& options, Dmp& dmp) {
  for (const auto& [key, value] : demo.metadata) {
    if (reserved_parameter(key)) continue;
    if (auto number = parse_number(value)) dmp.parameters.emplace_back(key, *number);
  }
  dmp.extra_metadata.emplace_back("fit", to_string(options.method));
  dmp.extra_metadata.emplace_back("sample_dt",
                                  format_number(dmp.tau / static_cast<double>(demo.samples() - 1)));
}

}  // namespace

Eigen::VectorXd initial_velocity(const Trajectory& demo, const FitOptions& options) {
  const Eigen::Index samples = demo.samples();
  if (samples < 2) return {};
  const double tau = demo.t[samples - 1] - demo.t[0];
  const Eigen::VectorXd range = demo.y.colwise().maxCoeff() - demo.y.colwise().minCoeff();
  const bool given = demo.yd.size() > 0;  // a given velocity is trusted
  Eigen::VectorXd yd0;
  const Eigen::Index head =
      std::min<Eigen::Index>(samples, 2 * options.differentiator.half_window + 1);
  Eigen::MatrixXd velocity, acceleration;
  if (given) {
    yd0 = demo.yd.row(0).transpose();
  } else {
    // The differentiator's window at the first sample is the first 2K+1 samples.
    differentiate(demo.t.head(head), demo.y.topRows(head), options.differentiator, velocity,
                  acceleration);
    yd0 = velocity.row(0).transpose();
  }
  const double dt = demo.t[1] - demo.t[0];
  double gain = -1;  // of the estimate: |c| with yd0 = c . (first 2K+1 samples)
  for (Eigen::Index d = 0; d < yd0.size(); ++d) {
    // Moving: |yd0| tau >= rest_speed * range, the first step going that way at least half
    // as far as yd0 says (a polynomial through a few coarse samples of a start at rest can
    // give a slope that the samples do not show), and an estimate at least 4 times its noise.
    const double step = demo.y(1, d) - demo.y(0, d);
    if (!(range[d] > 0 && std::abs(yd0[d]) * tau >= options.rest_speed * range[d] &&
          step * yd0[d] > 0 && std::abs(step) >= 0.5 * std::abs(yd0[d]) * dt))
      continue;
    if (given || samples < 4) return yd0;
    // Its noise is sigma |c|, with sigma the samples' noise from their third differences
    // (which remove a smooth movement): sigma = 1.4826 median|d3 y| / sqrt(20), robust.
    if (gain < 0) {
      differentiate(demo.t.head(head), Eigen::MatrixXd::Identity(head, head),
                    options.differentiator, velocity, acceleration);
      gain = velocity.row(0).norm();
    }
    const auto y = demo.y.col(d);
    Eigen::VectorXd third = (y.segment(3, samples - 3) - 3 * y.segment(2, samples - 3) +
                             3 * y.segment(1, samples - 3) - y.head(samples - 3))
                                .cwiseAbs();
    const auto middle = third.data() + third.size() / 2;
    std::nth_element(third.data(), middle, third.data() + third.size());
    const double noise = 1.4826 * *middle / std::sqrt(20.0) * gain;
    if (std::abs(yd0[d]) >= 4 * noise) return yd0;
  }
  return {};
}

Dmp fit_dmp(const Trajectory& demo, const FitOptions& options) {
  if (std::string why = constants_problem(options.constants, options.basis); !why.empty())
    throw_usage(why);
  const Eigen::Index samples = demo.samples();
  if (samples < 2) throw_data("", "a demonstration needs at least two samples");
  if (options.basis > samples)
    throw_data("", std::to_string(options.basis) +
                       " basis functions need at least as many samples; the demonstration has " +
                       std::to_string(samples));
  Dmp dmp;
  dmp.constants = options.constants;
  dmp.dofs = demo.dofs;
  dmp.tau = demo.t[samples - 1] - demo.t[0];
  if (!(std::isfinite(dmp.tau) && dmp.tau > 0 &&
        std::isfinite(dmp.tau / static_cast<double>(samples - 1))))
    throw_data("", "the demonstration's duration is not a finite positive number of seconds");
  dmp.y0 = demo.y.row(0).transpose();
  dmp.g = demo.y.row(samples - 1).transpose();
  const int n = options.basis;
  const int dofs = demo.dof_count();

  Eigen::VectorXd amplitude = Eigen::VectorXd::Ones(dofs);
  if (options.constants.forcing_scale == ForcingScale::amplitude) {
    amplitude = dmp.g - dmp.y0;
    for (int d = 0; d < dofs; ++d)
      if (amplitude[d] == 0)
        throw_data("", "forcing_scale=amplitude needs g != y0, but DOF '" +
                           demo.dofs[static_cast<std::size_t>(d)] + "' ends where it starts");
  }

  if (!(options.rest_tail >= 0 && options.rest_tail <= 10))
    throw_usage("the rest tail must be from 0 to 10 (times tau)");
  if (!(options.rest_weight >= 0 && options.rest_weight <= 1e6))
    throw_usage("the rest tail's weight must be from 0 to 1e6");
  dmp.yd0 = initial_velocity(demo, options);
  if (options.method == FitMethod::traj) {
    const Eigen::MatrixXd v =
        fit_traj(demo, tail_samples(options.rest_tail, samples), options, dmp);
    dmp.w = v * amplitude.cwiseInverse().asDiagonal();
    if (!dmp.w.allFinite())
      throw_data("",
                 "the fit gave non-finite weights; try fewer basis functions or a larger ridge");
    finish_fit(demo, options, dmp);
    return dmp;
  }
  Eigen::MatrixXd velocity, acceleration;
  if (demo.yd.size() == 0 || demo.ydd.size() == 0)
    differentiate(demo.t, demo.y, options.differentiator, velocity, acceleration);
  const Eigen::MatrixXd& yd = demo.yd.size() ? demo.yd : velocity;
  const Eigen::MatrixXd& ydd = demo.ydd.size() ? demo.ydd : acceleration;
  Eigen::VectorXd x;
  Eigen::MatrixXd targets;
  forcing_targets(demo.t, demo.y, yd, ydd, options.constants, dmp.tau, dmp.g, x, targets);
  // The rest tail's samples (at the mean interval after tau) have target 0: they
  // only add to the normal equations, so they are not built as data.
  const Eigen::Index tail = tail_samples(options.rest_tail, samples);
  const Eigen::Index rows = samples + tail;
  const Eigen::VectorXd phase_all = phases_with_tail(x, options.constants.alpha_x, tail);
  const Basis basis(n, options.constants);
  Eigen::MatrixXd v(n, dofs);  // amplitude * w
  // Both regressions accumulate their normal equations over blocks of rows, so that
  // memory stays small whatever the length of the demonstration.
  constexpr Eigen::Index block = 256;
  Eigen::MatrixXd rows_basis, dphi, rhs = Eigen::MatrixXd::Zero(n, dofs);
  Eigen::VectorXd x_block, sum, dsum;
  if (options.method == FitMethod::lwr) {
    // w_k = sum_j Psi_k(x_j) x_j f_j / sum_j Psi_k(x_j) x_j^2
    targets.array().colwise() *= x.array();
    Eigen::VectorXd denominator = Eigen::VectorXd::Zero(n);
    for (Eigen::Index start = 0; start < rows; start += block) {
      const Eigen::Index len = std::min(block, rows - start),
                         measured = std::clamp<Eigen::Index>(samples - start, 0, len);
      x_block = phase_all.segment(start, len);
      basis.activations(x_block, rows_basis);
      denominator.noalias() += rows_basis.transpose() * x_block.array().square().matrix();
      if (measured > 0)
        rhs.noalias() +=
            rows_basis.topRows(measured).transpose() * targets.middleRows(start, measured);
    }
    for (int k = 0; k < n; ++k) {
      if (!(denominator[k] > 0))
        throw_data("", "basis function " + std::to_string(k + 1) +
                           " covers no sample; use fewer basis functions");
      v.row(k) = rhs.row(k) / denominator[k];
    }
  } else {
    const Eigen::MatrixXd normal = ls_normal_matrix(basis, phase_all, samples, targets, rhs);
    Eigen::MatrixXd regularised = normal;
    v = solve_ridge(regularised, rhs, options.ridge);
  }
  dmp.w = v * amplitude.cwiseInverse().asDiagonal();
  if (!dmp.w.allFinite())
    throw_data("", "the fit gave non-finite weights; try fewer basis functions or a larger ridge");
  if (options.method == FitMethod::ceres) {
    Trajectory differentiated = demo;  // with the derivatives above, so they are not computed again
    differentiated.yd = yd;
    differentiated.ydd = ydd;
    const Trajectory tailed =
        with_rest_tail(differentiated, options.differentiator, options.rest_tail);
    const Eigen::MatrixXd all = sensitivities(tailed.t, dmp.constants, n, dmp.tau);
    detail::FitSolution refined;
    detail::ceres_function<detail::FitTrajectorySpace>(detail::fit_trajectory_space_name)(
        tailed, samples, options, dmp, amplitude, all, refined);
    if (refined.failed_dof >= 0)
      throw_data("", "ceres fit of DOF '" + dmp.dofs[static_cast<std::size_t>(refined.failed_dof)] +
                         "' failed: " + refined.message);
    for (int d = 0; d < dmp.dof_count(); ++d) {
      const auto p = refined.solution.col(d);
      dmp.y0[d] = p[0];
      dmp.g[d] = p[1];
      // The fit is linear in v = amplitude * w; with amplitude scaling, w follows the refined
      // g - y0.
      const double divisor =
          dmp.constants.forcing_scale == ForcingScale::amplitude ? p[1] - p[0] : amplitude[d];
      if (divisor == 0)
        throw_data("", "ceres fit of DOF '" + dmp.dofs[static_cast<std::size_t>(d)] +
                           "' moved g onto y0; use " +
                           parameter("forcing-scale", "the forcing scale") + " none");
      dmp.w.col(d) = p.tail(n) / divisor;
    }
  }

  finish_fit(demo, options, dmp);
  return dmp;
}

FitReport reproduction_error(const Dmp& dmp, const Trajectory& demo) {
  Integrator integrator;
  Eigen::MatrixXd y;
  integrator.positions_at(dmp, demo.t, y);
  FitReport report;
  const Eigen::MatrixXd error = y - demo.y;
  report.range = demo.y.colwise().maxCoeff() - demo.y.colwise().minCoeff();
  report.rms = (error.array().square().colwise().sum() / static_cast<double>(demo.samples()))
                   .sqrt()
                   .transpose();
  report.max_abs = error.array().abs().colwise().maxCoeff().transpose();
  return report;
}

}  // namespace dmptk
