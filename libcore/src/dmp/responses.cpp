// The traj fit's unit responses, integrated together, and its normal equations on the fly.
// Each operation is the one Integrator::integrate does for a unit DOF (integrator.cpp), so the
// responses are the integrator's; only the order of the sums of the normal equations differs.
#include "responses.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/dmp/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace dmptk::detail {

namespace {

// The forcing grid of the unit DOFs of the weights: the uniform grid of Integrator's
// forcing_on_grid over [0, s_last] in phase time, whose DOF k has f = phi_k x (eq. 4 with
// w = e_k) and df/ds. Its rows are made a block at a time as the integration reaches them, as
// row-major arrays padded to `stride` DOFs (zeros), so that a row is contiguous.
class UnitForcingGrid {
 public:
  UnitForcingGrid(int basis, const DmpConstants& constants, double s_last)
      : basis_(basis, constants), n_(basis), stride_((basis + 1) / 2 * 2) {
    cells_ = std::max<Eigen::Index>(
        1, static_cast<Eigen::Index>(std::ceil(s_last / max_phase_step(basis) - 1e-9)));
    cell_ = s_last / static_cast<double>(cells_);
    grid_.resize(cells_ + 1);
    for (Eigen::Index i = 0; i <= cells_; ++i)
      grid_[i] = i == cells_ ? s_last : static_cast<double>(i) * cell_;
    x_ = (-constants.alpha_x * grid_.array()).exp();  // eq. (3) solved, as the integrator
    alpha_x_ = constants.alpha_x;
    block_ = std::clamp<Eigen::Index>(65536 / basis, 8, 512);
  }

  Eigen::Index cells() const { return cells_; }
  double cell() const { return cell_; }
  double node(Eigen::Index i) const { return grid_[i]; }
  int stride() const { return stride_; }

  // f and df/ds of every unit DOF at grid row i or i + 1 after reach(i).
  const double* f(Eigen::Index i) const { return f_.data() + (i - start_) * stride_; }
  const double* df(Eigen::Index i) const { return df_.data() + (i - start_) * stride_; }
  // Makes the block that holds rows i and i + 1 (when i + 1 is a row).
  void reach(Eigen::Index i) {
    if (start_ >= 0 && i >= start_ && std::min(i + 1, cells_) < start_ + length_) return;
    start_ = i;
    length_ = std::min(block_, cells_ + 1 - i);
    block_x_ = x_.segment(start_, length_);
    basis_.normalised(block_x_, phi_, dphi_, sum_, dsum_);
    f_.setZero(length_ * stride_);
    df_.setZero(length_ * stride_);
    for (Eigen::Index r = 0; r < length_; ++r) {
      const double x = block_x_[r];
      for (int k = 0; k < n_; ++k) {
        // df/ds = (phi + x dphi/dx) dx/ds with dx/ds = -alpha_x x; f = x phi (eq. 4).
        df_[r * stride_ + k] = (phi_(r, k) + x * dphi_(r, k)) * (-alpha_x_ * x);
        f_[r * stride_ + k] = phi_(r, k) * x;
      }
    }
  }

 private:
  Basis basis_;
  int n_;
  int stride_;
  Eigen::Index cells_ = 1, block_ = 512, start_ = -1, length_ = 0;
  double cell_ = 1, alpha_x_ = 2;
  Eigen::VectorXd grid_, x_, block_x_, sum_, dsum_;
  Eigen::MatrixXd phi_, dphi_;
  Eigen::VectorXd f_, df_;
};

// The Hermite weights of the integrator's forcing_on_grid at relative position u in a cell.
struct Hermite {
  double w[8];
  Hermite(double u, double cell) {
    const double u2 = u * u, u3 = u2 * u;
    w[1] = 2 * u3 - 3 * u2 + 1;
    w[2] = (u3 - 2 * u2 + u) * cell;
    w[3] = 3 * u2 - 2 * u3;
    w[4] = (u3 - u2) * cell;
    w[5] = (6 * u2 - 6 * u) / cell;
    w[6] = 3 * u2 - 4 * u + 1;
    w[7] = 3 * u2 - 2 * u;
  }
};

// One step of every unit DOF of the weights (padded to `count`): the forcing term at the step's
// end is interpolated from its cell's grid rows (f0, d0: row i; f1, d1: row i + 1), then
// [y; z] <- Phi [y; z] + Gamma [u0, h u0', u1, h u1'] with u = f (their constant part is 0), and
// f, df become the end's.
void step_weights(int count, const Hermite& hw, const double* __restrict f0,
                  const double* __restrict d0, const double* __restrict f1,
                  const double* __restrict d1, const Integrator::StepMap& map, double h,
                  double* __restrict y, double* __restrict z, double* __restrict f,
                  double* __restrict df) {
  const double h1 = hw.w[1], h2 = hw.w[2], h3 = hw.w[3], h4 = hw.w[4], h5 = hw.w[5],
               h6 = hw.w[6], h7 = hw.w[7];
  const double p00 = map.phi(0, 0), p01 = map.phi(0, 1), p10 = map.phi(1, 0),
               p11 = map.phi(1, 1);
  const auto& gm = map.gamma;
  const double g00 = gm(0, 0), g01 = gm(0, 1), g02 = gm(0, 2), g03 = gm(0, 3), g10 = gm(1, 0),
               g11 = gm(1, 1), g12 = gm(1, 2), g13 = gm(1, 3);
  for (int k = 0; k < count; ++k) {
    const double fe = h1 * f0[k] + h2 * d0[k] + h3 * f1[k] + h4 * d1[k];
    const double de = h5 * (f0[k] - f1[k]) + h6 * d0[k] + h7 * d1[k];
    const double a = f[k], b = h * df[k], c = fe, e = h * de;
    const double yk = y[k], zk = z[k];
    y[k] = p00 * yk + p01 * zk + (g00 * a + g01 * b + g02 * c + g03 * e);
    z[k] = p10 * yk + p11 * zk + (g10 * a + g11 * b + g12 * c + g13 * e);
    f[k] = fe;
    df[k] = de;
  }
}

// The forcing term of every unit DOF of the weights at point s (the start).
void forcing_at(int count, const Hermite& hw, const double* f0, const double* d0,
                const double* f1, const double* d1, double* f, double* df) {
  for (int k = 0; k < count; ++k) {
    f[k] = hw.w[1] * f0[k] + hw.w[2] * d0[k] + hw.w[3] * f1[k] + hw.w[4] * d1[k];
    df[k] = hw.w[5] * (f0[k] - f1[k]) + hw.w[6] * d0[k] + hw.w[7] * d1[k];
  }
}

// A unit DOF without forcing (y0, z0) or with the constant input alpha_z beta_z (g).
struct Unforced {
  double y, z, constant;
  void step(const Integrator::StepMap& m) {
    const double a = constant + 0.0, b = 0.0, c = constant + 0.0, e = 0.0;
    const double yk = y, zk = z;
    const auto& gm = m.gamma;
    y = m.phi(0, 0) * yk + m.phi(0, 1) * zk +
        (gm(0, 0) * a + gm(0, 1) * b + gm(0, 2) * c + gm(0, 3) * e);
    z = m.phi(1, 0) * yk + m.phi(1, 1) * zk +
        (gm(1, 0) * a + gm(1, 1) * b + gm(1, 2) * c + gm(1, 3) * e);
  }
};

}  // namespace

TrajEquations traj_normal_equations(const Trajectory& demo, Eigen::Index tail, double tail_dt,
                                    const DmpConstants& constants, int basis, double tau,
                                    const Eigen::VectorXd& y0, const Eigen::VectorXd& g,
                                    bool moving, double rest_weight) {
  const Eigen::Index samples = demo.samples(), rows = samples + tail;
  const Eigen::Index dofs = demo.y.cols();
  const int n = basis, unknowns = n + (moving ? 1 : 0);
  const double t0 = demo.t[0];
  const auto phase_time = [&](Eigen::Index j) {  // of row j, as the integrator's sample_s
    const double t = j < samples ? demo.t[j]
                                 : demo.t[samples - 1] + static_cast<double>(j - samples + 1) *
                                                             tail_dt;
    return (t - t0) / tau;
  };
  const double az = constants.alpha_z, bz = constants.beta_z;
  const double max_step = max_phase_step(n);
  UnitForcingGrid grid(n, constants, phase_time(rows - 1));
  const int stride = grid.stride();
  const double cell = grid.cell();
  const Eigen::Index cells = grid.cells();

  // The state of the unit DOFs: the weights' (padded), then y0's, g's and z0's.
  Eigen::VectorXd y = Eigen::VectorXd::Zero(stride), z = Eigen::VectorXd::Zero(stride), f(stride),
                  df(stride);
  Unforced unit_y0{1, tau * 0.0, 0}, unit_g{0, tau * 0.0, az * bz * 1.0},
      unit_z0{0, tau * (1 / tau), 0};
  Eigen::Index i = 0;  // the current forcing-grid cell
  {
    const double u = std::clamp((0.0 - grid.node(0)) / cell, 0.0, 1.0);
    grid.reach(0);
    forcing_at(stride, Hermite(u, cell), grid.f(0), grid.df(0), grid.f(1), grid.df(1), f.data(),
               df.data());
  }

  // Rows are gathered in blocks (row-major: a row is contiguous) and folded into the normal
  // equations a block at a time, never across the end of the demonstration (its weight).
  const Eigen::Index block = std::clamp<Eigen::Index>(16384 / (unknowns + 1), 16, 256);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> s_block(block, unknowns);
  Eigen::MatrixXd r_block(block, dofs);
  TrajEquations eq;
  eq.normal = Eigen::MatrixXd::Zero(unknowns, unknowns);
  eq.rhs = Eigen::MatrixXd::Zero(unknowns, dofs);
  Eigen::Index filled = 0;
  const auto flush = [&](double weight) {
    if (filled == 0) return;
    const auto s = s_block.topRows(filled);
    eq.normal.selfadjointView<Eigen::Lower>().rankUpdate(s.transpose(), weight);
    eq.rhs.noalias() += weight * (s.transpose() * r_block.topRows(filled));
    filled = 0;
  };
  const auto record = [&](Eigen::Index j) {
    for (int k = 0; k < n; ++k) s_block(filled, k) = y[k];
    if (moving) s_block(filled, n) = unit_z0.y;
    // Targets less the free response: r_j = y_j - (a_j y0 + c_j g); in the tail y_j = g.
    for (Eigen::Index d = 0; d < dofs; ++d)
      r_block(filled, d) =
          (j < samples ? demo.y(j, d) : g[d]) - (unit_y0.y * y0[d] + unit_g.y * g[d]);
    if (++filled == block || j + 1 == samples) flush(j < samples ? 1.0 : rest_weight);
  };
  record(0);

  Integrator::StepMap map;
  double s0 = 0;
  for (Eigen::Index j = 1; j < rows; ++j) {
    const double s1 = phase_time(j), hs = s1 - s0;
    if (!(hs > 0)) throw_data("", "internal: sample times must increase");
    const int m = hs <= max_step ? 1 : static_cast<int>(std::ceil(hs / max_step - 1e-9));
    const double h = (s1 - s0) / m;
    if (!(std::abs(h - map.h) <= 1e-9 * h)) map = Integrator::step_map(az, bz, h);
    for (int q = 1; q <= m; ++q) {
      const double s = q < m ? s0 + q * ((s1 - s0) / m) : s1;
      while (i + 1 < cells && s > grid.node(i + 1)) ++i;
      const double u = std::clamp((s - grid.node(i)) / cell, 0.0, 1.0);
      grid.reach(i);
      step_weights(stride, Hermite(u, cell), grid.f(i), grid.df(i), grid.f(i + 1),
                   grid.df(i + 1), map, h, y.data(), z.data(), f.data(), df.data());
      unit_y0.step(map);
      unit_g.step(map);
      unit_z0.step(map);
    }
    record(j);
    s0 = s1;
  }
  flush(rest_weight);
  return eq;
}

}  // namespace dmptk::detail
