// The traj fit's unit responses, integrated together, and its normal equations on the fly.
// The grid, the points, the step maps and the Hermite interpolation are Integrator::integrate's
// (integrator.cpp) for a unit DOF; the step's input Gamma [u0, h u0', u1, h u1'] is summed per
// grid value, with coefficients shared by every unit DOF, so the responses are the integrator's
// up to rounding.
#include "responses.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/dmp/integrator.hpp"

#include <algorithm>
#include <cmath>

namespace dmptk::detail {

namespace {

// The unit DOFs, in the order of the state arrays: the weights v_1..v_N, z0, y0, g (then zeros
// up to an even count, so that the loops over them are whole SSE2 packets).
struct Units {
  int n, z0, y0, g, count;
  explicit Units(int basis)
      : n(basis), z0(basis), y0(basis + 1), g(basis + 2), count((basis + 3 + 1) / 2 * 2) {}
};

// The forcing grid of the unit DOFs: the uniform grid of Integrator's forcing_on_grid over
// [0, s_last] in phase time. Weight k has f = phi_k x (eq. 4 with w = e_k) and df/ds; g has the
// constant input alpha_z beta_z (f = alpha_z beta_z, df = 0: its cubic is that constant); y0
// and z0 have none. Its rows are made a block at a time as the integration reaches them, each
// row contiguous (`units.count` values).
class UnitForcingGrid {
 public:
  UnitForcingGrid(const Units& units, const DmpConstants& constants, double s_last)
      : units_(units), basis_(units.n, constants) {
    cells_ = std::max<Eigen::Index>(
        1, static_cast<Eigen::Index>(std::ceil(s_last / max_phase_step(units.n) - 1e-9)));
    cell_ = s_last / static_cast<double>(cells_);
    grid_.resize(cells_ + 1);
    for (Eigen::Index i = 0; i <= cells_; ++i)
      grid_[i] = i == cells_ ? s_last : static_cast<double>(i) * cell_;
    x_ = (-constants.alpha_x * grid_.array()).exp();  // eq. (3) solved, as the integrator
    alpha_x_ = constants.alpha_x;
    constant_ = constants.alpha_z * constants.beta_z;
    // Blocks of about 16 kB per array: larger buffers are given back to the kernel when freed
    // and fault again at the next fit (measured: at 25 basis that was half of the fit's time).
    block_ = std::clamp<Eigen::Index>(2048 / units.count, 8, 512);
  }

  Eigen::Index cells() const { return cells_; }
  double cell() const { return cell_; }
  double node(Eigen::Index i) const { return grid_[i]; }

  // Makes the block that holds rows first to last.
  void reach(Eigen::Index first, Eigen::Index last) {
    if (start_ >= 0 && first >= start_ && last < start_ + length_) return;
    start_ = first;
    length_ = std::min(std::max(block_, last - first + 1), cells_ + 1 - first);
    block_x_ = x_.segment(start_, length_);
    basis_.normalised(block_x_, phi_, dphi_, sum_, dsum_);
    const int count = units_.count;
    f_.setZero(length_ * count);
    df_.setZero(length_ * count);
    for (Eigen::Index r = 0; r < length_; ++r) {
      const double x = block_x_[r];
      double* f = f_.data() + r * count;
      double* df = df_.data() + r * count;
      for (int k = 0; k < units_.n; ++k) {
        // df/ds = (phi + x dphi/dx) dx/ds with dx/ds = -alpha_x x; f = x phi (eq. 4).
        df[k] = (phi_(r, k) + x * dphi_(r, k)) * (-alpha_x_ * x);
        f[k] = phi_(r, k) * x;
        // Far from its centre a basis function is below 1e-150 (down to exp(-700)): as 0 its
        // part of the responses changes by less than that, and the unit's state does not sink
        // into subnormal numbers, which are many times slower (25 basis: 7 times the time).
        if (std::abs(f[k]) < 1e-150) f[k] = 0;
        if (std::abs(df[k]) < 1e-150) df[k] = 0;
      }
      f[units_.g] = constant_;
    }
  }
  // f and df/ds of every unit DOF at grid row i, in the block made by reach.
  const double* f(Eigen::Index i) const { return f_.data() + (i - start_) * units_.count; }
  const double* df(Eigen::Index i) const { return df_.data() + (i - start_) * units_.count; }

 private:
  Units units_;
  Basis basis_;
  Eigen::Index cells_ = 1, block_ = 512, start_ = -1, length_ = 0;
  double cell_ = 1, alpha_x_ = 2, constant_ = 0;
  Eigen::VectorXd grid_, x_, block_x_, sum_, dsum_;
  Eigen::MatrixXd phi_, dphi_;
  Eigen::VectorXd f_, df_;
};

// A point of the integration: its forcing-grid cell and the integrator's Hermite weights there,
// as coefficients of the cell's four grid values for u (f) and for u' (df/ds).
struct Point {
  Eigen::Index cell = 0;
  double value[4] = {1, 0, 0, 0}, slope[4] = {0, 0, 0, 0};  // on f_i, df_i, f_{i+1}, df_{i+1}
  Point() = default;
  Point(Eigen::Index i, double u, double cell_size, double inverse_cell) : cell(i) {
    const double u2 = u * u, u3 = u2 * u;
    value[0] = 2 * u3 - 3 * u2 + 1;
    value[1] = (u3 - 2 * u2 + u) * cell_size;
    value[2] = 3 * u2 - 2 * u3;
    value[3] = (u3 - u2) * cell_size;
    const double d = (6 * u2 - 6 * u) * inverse_cell;
    slope[0] = d;
    slope[1] = 3 * u2 - 4 * u + 1;
    slope[2] = -d;
    slope[3] = 3 * u2 - 2 * u;
  }
};

// [y; z] <- Phi [y; z] + Gamma [u0, h u0', u1, h u1'] for every unit DOF, the input summed over
// the grid values of the cells of the step's two ends: in = c0 . (rows of a) + c1 . (rows of b).
// With both ends in one cell (b = nullptr) the coefficients are added first.
// On x86-64 also compiled for AVX (chosen at run time when the processor has it): the same
// operations in the same order on 4 DOFs at a time instead of 2 (no FMA, so the same numbers).
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx", "default")))
#endif
void step_units(int count, const Integrator::StepMap& map, double h, const Point& start,
                const Point& end, const UnitForcingGrid& grid, double* __restrict y,
                double* __restrict z) {
  const auto& gm = map.gamma;
  const double y1 = gm(0, 1) * h, z1 = gm(1, 1) * h, y3 = gm(0, 3) * h, z3 = gm(1, 3) * h;
  double cy[8], cz[8];  // on the start's four grid values, then the end's
  for (int q = 0; q < 4; ++q) {
    cy[q] = gm(0, 0) * start.value[q] + y1 * start.slope[q];
    cz[q] = gm(1, 0) * start.value[q] + z1 * start.slope[q];
    cy[4 + q] = gm(0, 2) * end.value[q] + y3 * end.slope[q];
    cz[4 + q] = gm(1, 2) * end.value[q] + z3 * end.slope[q];
  }
  const double p00 = map.phi(0, 0), p01 = map.phi(0, 1), p10 = map.phi(1, 0), p11 = map.phi(1, 1);
  const double* __restrict f0 = grid.f(start.cell);
  const double* __restrict d0 = grid.df(start.cell);
  const double* __restrict f1 = grid.f(start.cell + 1);
  const double* __restrict d1 = grid.df(start.cell + 1);
  if (end.cell == start.cell) {
    const double a0 = cy[0] + cy[4], a1 = cy[1] + cy[5], a2 = cy[2] + cy[6], a3 = cy[3] + cy[7];
    const double b0 = cz[0] + cz[4], b1 = cz[1] + cz[5], b2 = cz[2] + cz[6], b3 = cz[3] + cz[7];
    for (int k = 0; k < count; ++k) {
      const double iy = a0 * f0[k] + a1 * d0[k] + a2 * f1[k] + a3 * d1[k];
      const double iz = b0 * f0[k] + b1 * d0[k] + b2 * f1[k] + b3 * d1[k];
      const double yk = y[k], zk = z[k];
      y[k] = p00 * yk + p01 * zk + iy;
      z[k] = p10 * yk + p11 * zk + iz;
    }
    return;
  }
  const double* __restrict e0 = grid.f(end.cell);
  const double* __restrict g0 = grid.df(end.cell);
  const double* __restrict e1 = grid.f(end.cell + 1);
  const double* __restrict g1 = grid.df(end.cell + 1);
  for (int k = 0; k < count; ++k) {
    const double iy = (cy[0] * f0[k] + cy[1] * d0[k] + cy[2] * f1[k] + cy[3] * d1[k]) +
                      (cy[4] * e0[k] + cy[5] * g0[k] + cy[6] * e1[k] + cy[7] * g1[k]);
    const double iz = (cz[0] * f0[k] + cz[1] * d0[k] + cz[2] * f1[k] + cz[3] * d1[k]) +
                      (cz[4] * e0[k] + cz[5] * g0[k] + cz[6] * e1[k] + cz[7] * g1[k]);
    const double yk = y[k], zk = z[k];
    y[k] = p00 * yk + p01 * zk + iy;
    z[k] = p10 * yk + p11 * zk + iz;
  }
}

// sums[q][r] += weight * sum_j x_j[q] x_j[r] for r >= q, over `rows` rows x_j of `width` values
// (row-major): the upper part of row q of [S^T W S, S^T W R] from rows [s_j, r_j]. Four rows at
// a time, so that each sum is loaded and stored once per four rows.
#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
__attribute__((target_clones("avx", "default")))
#endif
void accumulate_rows(const double* __restrict x, Eigen::Index rows, int unknowns, int width,
                     double weight, double* __restrict sums) {
  Eigen::Index j = 0;
  for (; j + 4 <= rows; j += 4) {
    const double* __restrict x0 = x + j * width;
    const double* __restrict x1 = x0 + width;
    const double* __restrict x2 = x1 + width;
    const double* __restrict x3 = x2 + width;
    for (int q = 0; q < unknowns; ++q) {
      const double a0 = weight * x0[q], a1 = weight * x1[q], a2 = weight * x2[q],
                   a3 = weight * x3[q];
      double* __restrict out = sums + q * width;
      for (int r = q; r < width; ++r) out[r] += a0 * x0[r] + a1 * x1[r] + a2 * x2[r] + a3 * x3[r];
    }
  }
  for (; j < rows; ++j) {
    const double* __restrict x0 = x + j * width;
    for (int q = 0; q < unknowns; ++q) {
      const double a0 = weight * x0[q];
      double* __restrict out = sums + q * width;
      for (int r = q; r < width; ++r) out[r] += a0 * x0[r];
    }
  }
}

}  // namespace

TrajEquations traj_normal_equations(const Trajectory& demo, Eigen::Index tail, double tail_dt,
                                    const DmpConstants& constants, int basis, double tau,
                                    const Eigen::VectorXd& y0, const Eigen::VectorXd& g,
                                    bool moving, double rest_weight) {
  const Eigen::Index samples = demo.samples(), rows = samples + tail;
  const Eigen::Index dofs = demo.y.cols();
  const Units units(basis);
  const int n = basis, unknowns = n + (moving ? 1 : 0);
  const double t0 = demo.t[0], inverse_tau = 1 / tau;
  const auto phase_time = [&](Eigen::Index j) {  // of row j: the integrator's sample_s (rounding)
    const double t = j < samples
                         ? demo.t[j]
                         : demo.t[samples - 1] + static_cast<double>(j - samples + 1) * tail_dt;
    return (t - t0) * inverse_tau;
  };
  const double max_step = max_phase_step(n);
  UnitForcingGrid grid(units, constants, phase_time(rows - 1));
  const double cell = grid.cell(), inverse_cell = 1 / cell;
  const Eigen::Index cells = grid.cells();

  // The unit DOFs' state: y0 = 1 for y0's, z(0) = tau yd0 = 1 for z0's (yd0 = 1 / tau).
  Eigen::VectorXd y = Eigen::VectorXd::Zero(units.count), z = Eigen::VectorXd::Zero(units.count);
  y[units.y0] = 1;
  z[units.z0] = tau * (1 / tau);

  // Rows [s_j, r_j] are gathered in blocks X = [S_b R_b] (row-major: a row is contiguous) and
  // folded into S^T W S (its lower triangle) and S^T W R a block at a time, never across the
  // end of the demonstration (its weight).
  const Eigen::Index width = unknowns + dofs;
  // (About 32 kB: larger buffers are given back to the kernel when freed and fault again.)
  const Eigen::Index block = std::clamp<Eigen::Index>(4096 / width, 32, 256);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> x_block(block, width);
  Eigen::VectorXd sums = Eigen::VectorXd::Zero(unknowns * width);
  Eigen::Index filled = 0;
  const auto flush = [&](double weight) {
    accumulate_rows(x_block.data(), filled, unknowns, static_cast<int>(width), weight, sums.data());
    filled = 0;
  };
  const auto record = [&](Eigen::Index j) {
    double* row = x_block.row(filled).data();
    for (int k = 0; k < unknowns; ++k) row[k] = y[k];
    // Targets less the free response: r_j = y_j - (a_j y0 + c_j g); in the tail y_j = g.
    const double a = y[units.y0], c = y[units.g];
    for (Eigen::Index d = 0; d < dofs; ++d)
      row[unknowns + d] = (j < samples ? demo.y(j, d) : g[d]) - (a * y0[d] + c * g[d]);
    if (++filled == block || j + 1 == samples) flush(j < samples ? 1.0 : rest_weight);
  };
  record(0);

  Integrator::StepMap map;  // made at the first step (h = -1)
  map.phi.setZero();
  map.gamma.setZero();
  double s0 = 0;
  Eigen::Index i = 0;  // the current forcing-grid cell
  const auto point = [&](double s) {
    while (i + 1 < cells && s > grid.node(i + 1)) ++i;
    return Point(i, std::clamp((s - grid.node(i)) * inverse_cell, 0.0, 1.0), cell, inverse_cell);
  };
  Point start = point(0);
  for (Eigen::Index j = 1; j < rows; ++j) {
    const double s1 = phase_time(j), hs = s1 - s0;
    if (!(hs > 0)) throw_data("", "internal: sample times must increase");
    const int m = hs <= max_step ? 1 : static_cast<int>(std::ceil(hs / max_step - 1e-9));
    const double h = m == 1 ? hs : hs / m;
    if (!(std::abs(h - map.h) <= 1e-9 * h))
      map = Integrator::step_map(constants.alpha_z, constants.beta_z, h);
    for (int q = 1; q <= m; ++q) {
      const Point end = point(q < m ? s0 + q * ((s1 - s0) / m) : s1);
      grid.reach(start.cell, end.cell + 1);
      step_units(units.count, map, h, start, end, grid, y.data(), z.data());
      start = end;
    }
    record(j);
    s0 = s1;
  }
  flush(rest_weight);
  TrajEquations eq;
  eq.normal = Eigen::MatrixXd::Zero(unknowns, unknowns);
  eq.rhs.resize(unknowns, dofs);
  for (int q = 0; q < unknowns; ++q) {
    for (int r = q; r < unknowns; ++r) eq.normal(r, q) = sums[q * width + r];
    for (Eigen::Index d = 0; d < dofs; ++d) eq.rhs(q, d) = sums[q * width + unknowns + d];
  }
  return eq;
}

}  // namespace dmptk::detail
