#include "dmptk/rollout.hpp"

#include "dmptk/error.hpp"
#include "dmptk/io.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

namespace dmptk {

double max_phase_step(int basis) { return std::min(0.01, 1.0 / (8.0 * basis)); }

Integrator::StepMap Integrator::step_map(double alpha_z, double beta_z, double h) {
  // Augmented system in the step's unit time sigma = s / h: state [y, z, q0..q3]
  // with q_k the k-th sigma-derivative of the cubic input u (q0 = u enters z').
  Eigen::Matrix<double, 6, 6> m = Eigen::Matrix<double, 6, 6>::Zero();
  m(0, 1) = h;
  m(1, 0) = -h * alpha_z * beta_z;
  m(1, 1) = -h * alpha_z;
  m(1, 2) = h;
  m(2, 3) = 1;
  m(3, 4) = 1;
  m(4, 5) = 1;
  const Eigen::Matrix<double, 6, 6> e = m.exp();
  const auto e0 = e.block<2, 1>(0, 2), e1 = e.block<2, 1>(0, 3), e2 = e.block<2, 1>(0, 4), e3 = e.block<2, 1>(0, 5);
  // Hermite cubic on [0, 1] from u0, h u0', u1, h u1' expressed through q0..q3.
  StepMap map;
  map.h = h;
  map.phi = e.block<2, 2>(0, 0);
  map.gamma.col(0) = e0 - 6 * e2 + 12 * e3;
  map.gamma.col(1) = e1 - 4 * e2 + 6 * e3;
  map.gamma.col(2) = 6 * e2 - 12 * e3;
  map.gamma.col(3) = -2 * e2 + 6 * e3;
  return map;
}

void Integrator::prepare(const Dmp& dmp) {
  const int n = dmp.basis_size();
  const DmpConstants& c = dmp.constants;
  if (n != basis_size_ || c.alpha_x != constants_.alpha_x || c.width_scale != constants_.width_scale) {
    basis_ = Basis(n, c);
    basis_size_ = n;
    phi_.resize(n);
    dphi_.resize(n);
    scratch_.resize(n);
  }
  if (c.alpha_z != constants_.alpha_z || c.beta_z != constants_.beta_z) map_.h = -1;
  constants_ = c;
  const auto d = static_cast<Eigen::Index>(dmp.dofs.size());
  f_.resize(d);
  df_.resize(d);
  amplitude_.resize(d);
  if (c.forcing_scale == ForcingScale::amplitude)
    amplitude_ = dmp.g - dmp.y0;
  else
    amplitude_.setOnes();
}

void Integrator::forcing(const Dmp& dmp, double s) {
  const double ax = dmp.constants.alpha_x;
  const double x = std::exp(-ax * s);
  basis_.normalised(x, phi_, dphi_, scratch_);
  f_.noalias() = dmp.w.transpose() * phi_;    // sum w phi
  df_.noalias() = dmp.w.transpose() * dphi_;  // sum w dphi/dx
  // f = x sum(w phi) (eq. 4); df/ds = (sum(w phi) + x sum(w dphi/dx)) dx/ds, dx/ds = -alpha_x x.
  df_.array() = amplitude_.array() * (f_.array() + x * df_.array()) * (-ax * x);
  f_.array() = amplitude_.array() * x * f_.array();
}

void Integrator::roll_out(const Dmp& dmp, const RollOutOptions& options, Trajectory& out) {
  if (!(options.dt > 0) || !std::isfinite(options.dt)) throw_usage("dt must be a positive number");
  const double duration = options.duration < 0 ? dmp.tau : options.duration;
  const double steps_real = std::floor(duration / options.dt + 1e-9);
  if (!(steps_real <= 1e8))
    throw_data("", "a duration of " + format_number(duration) + " s at dt = " + format_number(options.dt) +
                       " s would give more than 1e8 samples");
  const auto steps = static_cast<Eigen::Index>(steps_real);
  out.t.resize(steps + 1);
  for (Eigen::Index j = 0; j <= steps; ++j) out.t[j] = static_cast<double>(j) * options.dt;
  if (!options.velocities) out.yd.resize(0, 0);
  if (!options.accelerations) out.ydd.resize(0, 0);
  integrate(dmp, out.t, out.y, options.velocities ? &out.yd : nullptr, options.accelerations ? &out.ydd : nullptr);
  if (!out.y.allFinite() || !out.yd.allFinite() || !out.ydd.allFinite())
    throw_data("", "the integration overflowed (parameters too large to give finite positions)");
  out.dofs = dmp.dofs;
  out.metadata.clear();
  for (const auto& [name, value] : dmp.parameters) out.metadata.emplace_back(name, format_number(value));
}

void Integrator::positions_at(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y) {
  integrate(dmp, t, y, nullptr, nullptr);
}

void Integrator::integrate(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y, Eigen::MatrixXd* yd,
                           Eigen::MatrixXd* ydd) {
  prepare(dmp);
  const double tau = dmp.tau;
  const double az = dmp.constants.alpha_z, bz = dmp.constants.beta_z;
  const auto d = static_cast<Eigen::Index>(dmp.dofs.size());
  const Eigen::Index n = t.size();
  y.resize(n, d);
  if (yd) yd->resize(n, d);
  if (ydd) ydd->resize(n, d);
  if (n == 0) return;
  const double max_step = max_phase_step(dmp.basis_size());
  y_ = dmp.y0;
  z_.setZero(d);
  forcing(dmp, 0.0);
  u0_ = az * bz * dmp.g + f_;
  du0_ = df_;
  // y' = z / tau (eq. 2); y'' = z' / tau = (u - alpha_z beta_z y - alpha_z z) / tau^2 (eq. 1).
  auto record = [&](Eigen::Index j) {
    y.row(j) = y_.transpose();
    if (yd) yd->row(j) = (z_ / tau).transpose();
    if (ydd) ydd->row(j) = ((u0_.array() - az * bz * y_.array() - az * z_.array()) / (tau * tau)).matrix().transpose();
  };
  record(0);
  double s0 = 0;
  for (Eigen::Index j = 1; j < n; ++j) {
    const double s_end = (t[j] - t[0]) / tau;
    const double hs = s_end - s0;
    if (!(hs > 0)) throw_data("", "internal: sample times must increase");
    const int m = std::max(1, static_cast<int>(std::ceil(hs / max_step - 1e-9)));
    const double h = hs / m;
    if (!(std::abs(h - map_.h) <= 1e-9 * h)) map_ = step_map(az, bz, h);
    const Eigen::Matrix2d& p = map_.phi;
    const Eigen::Matrix<double, 2, 4>& gm = map_.gamma;
    for (int i = 1; i <= m; ++i) {
      forcing(dmp, i == m ? s_end : s0 + i * h);
      for (Eigen::Index k = 0; k < d; ++k) {
        const double u1 = az * bz * dmp.g[k] + f_[k];
        const double yk = y_[k], zk = z_[k];
        const double a = u0_[k], b = h * du0_[k], c = u1, e = h * df_[k];
        y_[k] = p(0, 0) * yk + p(0, 1) * zk + gm(0, 0) * a + gm(0, 1) * b + gm(0, 2) * c + gm(0, 3) * e;
        z_[k] = p(1, 0) * yk + p(1, 1) * zk + gm(1, 0) * a + gm(1, 1) * b + gm(1, 2) * c + gm(1, 3) * e;
        u0_[k] = u1;
        du0_[k] = df_[k];
      }
    }
    s0 = s_end;
    record(j);
  }
}

}  // namespace dmptk
