#include "dmptk/dmp/integrator.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"

#include <unsupported/Eigen/MatrixFunctions>

#include <algorithm>
#include <cmath>
#include <cstring>

namespace dmptk {

namespace {

// x - x is +0 for every finite x and NaN otherwise, so the sum is 0 exactly when all are finite
// (a vectorised sum; Eigen's allFinite is a scalar loop).
bool all_finite(const Eigen::MatrixXd& m) { return (m.array() - m.array()).sum() == 0; }

// [y; z] <- Phi [y; z] + (the input's part, in_y and in_z) for K DOFs at once, the state in
// registers; the positions (and z / tau when out_yd is not null) recorded after each step.
// Columns are `stride` apart in the inputs and outputs (column-major, one row per sample).
template <int K>
void step_dofs(const double (&phi)[4], const double* in_y, const double* in_z, Eigen::Index steps,
               Eigen::Index stride, double* y, double* z, double* out_y, double* out_yd,
               double tau) {
  double yk[K], zk[K];
  for (int k = 0; k < K; ++k) yk[k] = y[k], zk[k] = z[k];
  for (Eigen::Index j = 0; j < steps; ++j) {
    for (int k = 0; k < K; ++k) {
      const Eigen::Index at = k * stride + j;
      const double a = yk[k], b = zk[k];
      yk[k] = phi[0] * a + phi[1] * b + in_y[at];
      zk[k] = phi[2] * a + phi[3] * b + in_z[at];
      out_y[at + 1] = yk[k];
      if (out_yd) out_yd[at + 1] = zk[k] / tau;
    }
  }
  for (int k = 0; k < K; ++k) y[k] = yk[k], z[k] = zk[k];
}

// The cubic Hermite weights at the cell positions u (the pointers' restrict lets it vectorise;
// one loop without temporaries: the same operations as the vectorised expressions).
void weights_from_u(Eigen::Index points, double cell, const double* __restrict u_of,
                    double* __restrict w1, double* __restrict w2, double* __restrict w3,
                    double* __restrict w4, double* __restrict w5, double* __restrict w6,
                    double* __restrict w7) {
  for (Eigen::Index p = 0; p < points; ++p) {
    const double u = u_of[p], u2 = u * u, u3 = u2 * u;
    w1[p] = 2 * u3 - 3 * u2 + 1;       // value weights: f_i
    w2[p] = (u3 - 2 * u2 + u) * cell;  //   df_i
    w3[p] = 3 * u2 - 2 * u3;           //   f_{i+1}
    w4[p] = (u3 - u2) * cell;          //   df_{i+1}
    w5[p] = (6 * u2 - 6 * u) / cell;   // slope weights: f_i (and minus this for f_{i+1})
    w6[p] = 3 * u2 - 4 * u + 1;        //   df_i
    w7[p] = 3 * u2 - 2 * u;            //   df_{i+1}
  }
}

// f and df/ds at `count` points of one cell, from its grid values f0, f1 and slopes d0, d1.
void interpolate_cell(Eigen::Index count, const double* const* hw, double f0, double f1, double d0,
                      double d1, double* __restrict out_f, double* __restrict out_d) {
  const double* __restrict w1 = hw[1];
  const double* __restrict w2 = hw[2];
  const double* __restrict w3 = hw[3];
  const double* __restrict w4 = hw[4];
  const double* __restrict w5 = hw[5];
  const double* __restrict w6 = hw[6];
  const double* __restrict w7 = hw[7];
  for (Eigen::Index p = 0; p < count; ++p) {
    out_f[p] = w1[p] * f0 + w2[p] * d0 + w3[p] * f1 + w4[p] * d1;
    out_d[p] = w5[p] * (f0 - f1) + w6[p] * d0 + w7[p] * d1;
  }
}

}  // namespace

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
  const auto e0 = e.block<2, 1>(0, 2), e1 = e.block<2, 1>(0, 3), e2 = e.block<2, 1>(0, 4),
             e3 = e.block<2, 1>(0, 5);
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
  if (n != basis_size_ || c.alpha_x != constants_.alpha_x ||
      c.width_scale != constants_.width_scale) {
    basis_ = Basis(n, c);
    basis_size_ = n;
    grid_basis_valid_ = false;
  }
  if (c.alpha_z != constants_.alpha_z || c.beta_z != constants_.beta_z) {
    map_.h = -1;
    scan_valid_ = false;
  }
  constants_ = c;
  const auto d = static_cast<Eigen::Index>(dmp.dofs.size());
  amplitude_.resize(d);
  if (c.forcing_scale == ForcingScale::amplitude)
    amplitude_ = dmp.g - dmp.y0;
  else
    amplitude_.setOnes();
}

void Integrator::hermite_weights(Eigen::Index cells, double cell) {
  // Each integration point's cell of the forcing grid and its cubic Hermite weights there:
  // vectorised, and kept while the sample times, tau and the basis size stay the same.
  const Eigen::Index points = s_.size();
  cell_of_.resize(static_cast<std::size_t>(points));
  double* __restrict hw[8];
  for (int k = 0; k < 8; ++k) hw[k] = hermite_.col(k).data();
  Eigen::Index i = 0;
  for (Eigen::Index p = 0; p < points; ++p) {  // (the search alone; hw[1] holds the cell's start)
    while (i + 1 < cells && s_[p] > grid_[i + 1]) ++i;
    cell_of_[static_cast<std::size_t>(p)] = i;
    hw[1][p] = grid_[i];
  }
  const double* __restrict s = s_.data();
  for (Eigen::Index p = 0; p < points; ++p)
    hw[0][p] = std::clamp((s[p] - hw[1][p]) / cell, 0.0, 1.0);
  weights_from_u(points, cell, hw[0], hw[1], hw[2], hw[3], hw[4], hw[5], hw[6], hw[7]);
}

void Integrator::forcing_on_grid(const Dmp& dmp) {
  // f and df/ds on the uniform forcing grid g_i = i H, H <= max_phase_step, ...
  const double ax = dmp.constants.alpha_x;
  const Eigen::Index points = s_.size();
  const double s_last = s_[points - 1];
  const Eigen::Index cells = std::max<Eigen::Index>(
      1, static_cast<Eigen::Index>(std::ceil(s_last / max_phase_step(dmp.basis_size()) - 1e-9)));
  const double cell = s_last / static_cast<double>(cells);
  const Eigen::Index rows = cells + 1, n = dmp.basis_size();
  if (!times_valid_) {
    grid_.resize(rows);
    for (Eigen::Index i = 0; i <= cells; ++i)
      grid_[i] = i == cells ? s_last : static_cast<double>(i) * cell;
    hermite_weights(cells, cell);
  }
  // The basis on the grid is (cells + 1) x N twice: for many basis functions (5000: 3 GB) it
  // is made and used a block of rows at a time, 64 MiB at most (each row is independent).
  // Otherwise it is kept for the next call with the same grid and basis (only w changes f).
  constexpr Eigen::Index most = Eigen::Index(64) << 20;
  if (rows * n * 16 <= most) {
    if (!grid_basis_valid_) {
      x_ = (-ax * grid_.array()).exp();  // eq. (3) solved
      basis_.normalised(x_, phi_, dphi_, sum_, dsum_);
      grid_basis_valid_ = true;
    }
    grid_f_.noalias() = phi_ * dmp.w;    // sum_k w_k phi_k
    grid_df_.noalias() = dphi_ * dmp.w;  // sum_k w_k dphi_k/dx
  } else {
    grid_basis_valid_ = false;
    x_ = (-ax * grid_.array()).exp();  // eq. (3) solved
    grid_f_.resize(rows, dmp.w.cols());
    grid_df_.resize(rows, dmp.w.cols());
    const Eigen::Index block = std::max<Eigen::Index>(1, most / (16 * n));
    for (Eigen::Index start = 0; start < rows; start += block) {
      const Eigen::Index len = std::min(block, rows - start);
      block_x_ = x_.segment(start, len);
      basis_.normalised(block_x_, phi_, dphi_, sum_, dsum_);
      grid_f_.middleRows(start, len).noalias() = phi_ * dmp.w;
      grid_df_.middleRows(start, len).noalias() = dphi_ * dmp.w;
    }
  }
  for (Eigen::Index d = 0; d < grid_f_.cols(); ++d) {
    // df/ds = (sum w phi + x sum w dphi/dx) dx/ds with dx/ds = -alpha_x x; f = x sum w phi (eq. 4).
    grid_df_.col(d).array() = amplitude_[d] *
                              (grid_f_.col(d).array() + x_.array() * grid_df_.col(d).array()) *
                              (-ax * x_.array());
    grid_f_.col(d).array() *= amplitude_[d] * x_.array();
  }
  // ... then carried to the integration points by the cubic Hermite interpolant of each cell
  // (the weights made by hermite_weights), one pass per DOF.
  const double* __restrict hw[8];
  for (int k = 0; k < 8; ++k) hw[k] = hermite_.col(k).data();
  const auto d = grid_f_.cols();
  f_.resize(points, d);
  df_.resize(points, d);
  for (Eigen::Index k = 0; k < d; ++k) {
    const double* __restrict gf = grid_f_.col(k).data();
    const double* __restrict gd = grid_df_.col(k).data();
    double* __restrict out_f = f_.col(k).data();
    double* __restrict out_d = df_.col(k).data();
    // A run of points in one cell at a time: its four grid values are constants there, so the
    // inner loop is a vectorisable pass over contiguous weights.
    for (Eigen::Index start = 0, end = 0; start < points; start = end) {
      const Eigen::Index c = cell_of_[static_cast<std::size_t>(start)];
      while (end < points && cell_of_[static_cast<std::size_t>(end)] == c) ++end;
      const double* at[8] = {};
      for (int w = 1; w < 8; ++w) at[w] = hw[w] + start;
      interpolate_cell(end - start, at, gf[c], gf[c + 1], gd[c], gd[c + 1], out_f + start,
                       out_d + start);
    }
  }
}

void Integrator::roll_out(const Dmp& dmp, const RollOutOptions& options, Trajectory& out) {
  if (!(options.dt > 0) || !std::isfinite(options.dt)) throw_usage("dt must be a positive number");
  const double duration = options.duration < 0 ? dmp.tau : options.duration;
  const double steps_real = std::floor(duration / options.dt + 1e-9);
  if (!(steps_real <= 1e8))
    throw_data("", "a duration of " + format_number(duration) + " s at dt = " +
                       format_number(options.dt) + " s would give more than 1e8 samples");
  // The whole trajectory is held in memory (and the integration's workspace): refused before
  // it is made when it would take more than trajectory_memory_limit.
  const double columns = static_cast<double>(dmp.dofs.size()) *
                         (1 + (options.velocities ? 1 : 0) + (options.accelerations ? 1 : 0));
  const double bytes = (steps_real + 1) * trajectory_bytes_per_sample(columns);
  if (bytes > trajectory_memory_limit)
    throw_data("", "a duration of " + format_number(duration) +
                       " s at dt = " + format_number(options.dt) + " s gives " +
                       format_number(steps_real + 1) + " samples (" + format_number(columns) +
                       (columns == 1 ? " value" : " values") + " each), about " +
                       format_number(std::round(bytes / 1e8) / 10) +
                       " GB in memory; at most 2 GiB is allowed: use a larger sample interval");
  const auto steps = static_cast<Eigen::Index>(steps_real);
  out.t.resize(steps + 1);
  const int last = static_cast<int>(steps);  // (<= 1e8: an int, so that the loop vectorises)
  for (int j = 0; j <= last; ++j) out.t[j] = static_cast<double>(j) * options.dt;
  if (!options.velocities) out.yd.resize(0, 0);
  if (!options.accelerations) out.ydd.resize(0, 0);
  integrate(dmp, out.t, out.y, options.velocities ? &out.yd : nullptr,
            options.accelerations ? &out.ydd : nullptr);
  if (!all_finite(out.y) || !all_finite(out.yd) || !all_finite(out.ydd))
    throw_data("", "the integration overflowed (parameters too large to give finite positions)");
  out.dofs = dmp.dofs;
  out.metadata.clear();
  for (const auto& [name, value] : dmp.parameters)
    out.metadata.emplace_back(name, format_number(value));
}

void Integrator::positions_at(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y) {
  integrate(dmp, t, y, nullptr, nullptr);
}

void Integrator::integrate(const Dmp& dmp, const Eigen::VectorXd& t, Eigen::MatrixXd& y,
                           Eigen::MatrixXd* yd, Eigen::MatrixXd* ydd) {
  prepare(dmp);
  const double tau = dmp.tau;
  const double az = dmp.constants.alpha_z, bz = dmp.constants.beta_z;
  const auto d = static_cast<Eigen::Index>(dmp.dofs.size());
  const Eigen::Index n = t.size();
  y.resize(n, d);
  if (yd) yd->resize(n, d);
  if (ydd) ydd->resize(n, d);
  if (n == 0) return;

  // The grid in phase time: each sample interval split into equal internal steps (kept from the
  // last call when the sample times, tau and the basis size are the same).
  if (!(times_valid_ && tau == cached_tau_ && dmp.basis_size() == cached_basis_ &&
        t.size() == cached_t_.size() &&
        std::memcmp(t.data(), cached_t_.data(), sizeof(double) * static_cast<std::size_t>(n)) ==
            0)) {
    times_valid_ = false;
    scan_valid_ = false;
    grid_basis_valid_ = false;
    const double max_step = max_phase_step(dmp.basis_size());
    sample_s_ = (t.array() - t[0]) / tau;
    substeps_.resize(static_cast<std::size_t>(n - 1));
    // Mostly every interval is one step (0 < hs <= max_step): checked in one vectorised pass,
    // and then the integration points are the samples.
    const double* ss = sample_s_.data();
    bool single = true;
    for (Eigen::Index j = 1; j < n; ++j) {
      const double hs = ss[j] - ss[j - 1];
      single &= hs > 0 && hs <= max_step;
    }
    if (single) {
      std::fill(substeps_.begin(), substeps_.end(), 1);
      s_ = sample_s_;
      s_[0] = 0;
      hermite_.resize(n, 8);
    } else {
      Eigen::Index count = 1;
      for (Eigen::Index j = 1; j < n; ++j) {
        const double hs = sample_s_[j] - sample_s_[j - 1];
        if (!(hs > 0)) throw_data("", "internal: sample times must increase");
        const int m = hs <= max_step ? 1 : static_cast<int>(std::ceil(hs / max_step - 1e-9));
        substeps_[static_cast<std::size_t>(j - 1)] = m;
        count += m;
      }
      s_.resize(count);
      hermite_.resize(count, 8);
      s_[0] = 0;
      for (Eigen::Index j = 1, p = 1; j < n; ++j) {
        const double s0 = sample_s_[j - 1], s1 = sample_s_[j];
        const int m = substeps_[static_cast<std::size_t>(j - 1)];
        for (int i = 1; i < m; ++i) s_[p++] = s0 + i * ((s1 - s0) / m);
        s_[p++] = s1;
      }
    }
  }
  forcing_on_grid(dmp);  // (makes grid_, cell_of_ and hermite_ unless times_valid_)
  if (!times_valid_) {
    cached_t_ = t;
    cached_tau_ = tau;
    cached_basis_ = dmp.basis_size();
    times_valid_ = true;
  }
  const Eigen::Index points = s_.size();

  // Step the linear system exactly between grid points (see rollout.hpp).
  y_ = dmp.y0;
  z_.resize(d);
  for (Eigen::Index k = 0; k < d; ++k) z_[k] = tau * dmp.start_velocity(k);  // z(0) = tau yd(0)
  // y' = z / tau (eq. 2); y'' = z' / tau = (u - alpha_z beta_z y - alpha_z z) / tau^2 (eq. 1).
  auto record = [&](Eigen::Index j, Eigen::Index p) {
    for (Eigen::Index k = 0; k < d; ++k) {
      y(j, k) = y_[k];
      if (yd) (*yd)(j, k) = z_[k] / tau;
      if (ydd) (*ydd)(j, k) = (az * (bz * (dmp.g[k] - y_[k]) - z_[k]) + f_(p, k)) / (tau * tau);
    }
  };
  record(0, 0);
  double* __restrict yy = y_.data();
  double* __restrict zz = z_.data();
  // With one integration point per sample, one step map for every step (a uniform grid) and no
  // accelerations asked for, the input's part of each step, Gamma [u0, h u0', u1, h u1'], is
  // computed first, in a vectorisable pass per DOF that overwrites f and df (no longer needed),
  // and only [y; z] <- Phi [y; z] + that part stays sequential. The same operations as below.
  bool fast = !ydd && points == n && n > 1;
  if (fast) {
    // The scan's result is kept for the same integration points, constants and step map.
    if (!(scan_valid_ && (map_.h == scan_from_h_ || (scan_fast_ && map_.h == scan_map_.h)))) {
      // The general loop's choice: the map stays while each step is within 1e-9 of its h; at
      // the first step it is made anew if not, at a later one the grid is not uniform.
      scan_from_h_ = map_.h;
      scan_map_ = map_;
      const double h1 = s_[1] - s_[0];
      if (!(std::abs(h1 - scan_map_.h) <= 1e-9 * h1)) scan_map_ = step_map(az, bz, h1);
      const double mh = scan_map_.h;
      const double* s = s_.data();
      bool uniform = true;  // (one vectorised pass, no early exit)
      for (Eigen::Index j = 2; j < n; ++j) {
        const double h = s[j] - s[j - 1];
        uniform &= std::abs(h - mh) <= 1e-9 * h;
      }
      scan_fast_ = uniform;
      scan_valid_ = true;
    }
    fast = scan_fast_;
  }
  if (fast) {
    map_ = scan_map_;
    const double phi[4] = {map_.phi(0, 0), map_.phi(0, 1), map_.phi(1, 0), map_.phi(1, 1)};
    const Eigen::Matrix<double, 2, 4>& gm = map_.gamma;
    const double g00 = gm(0, 0), g01 = gm(0, 1), g02 = gm(0, 2), g03 = gm(0, 3), g10 = gm(1, 0),
                 g11 = gm(1, 1), g12 = gm(1, 2), g13 = gm(1, 3);
    const double* __restrict s = s_.data();
    for (Eigen::Index k = 0; k < d; ++k) {
      const double constant = az * bz * dmp.g[k];
      double* fk = f_.col(k).data();   // becomes the y part
      double* dk = df_.col(k).data();  // becomes the z part
      for (Eigen::Index p = 0; p + 1 < points; ++p) {
        const double h = s[p + 1] - s[p];
        const double a = constant + fk[p], b = h * dk[p], c = constant + fk[p + 1],
                     e = h * dk[p + 1];
        fk[p] = g00 * a + g01 * b + g02 * c + g03 * e;
        dk[p] = g10 * a + g11 * b + g12 * c + g13 * e;
      }
    }
    // The sequential part, up to four DOFs at a time with their state in registers.
    double* out_yd = yd ? yd->data() : nullptr;
    for (Eigen::Index k = 0; k < d; k += 4) {
      const Eigen::Index at = k * n;
      const double* in_y = f_.data() + at;
      const double* in_z = df_.data() + at;
      double* oy = y.data() + at;
      double* oyd = out_yd ? out_yd + at : nullptr;
      switch (std::min<Eigen::Index>(4, d - k)) {
        case 1: step_dofs<1>(phi, in_y, in_z, n - 1, n, yy + k, zz + k, oy, oyd, tau); break;
        case 2: step_dofs<2>(phi, in_y, in_z, n - 1, n, yy + k, zz + k, oy, oyd, tau); break;
        case 3: step_dofs<3>(phi, in_y, in_z, n - 1, n, yy + k, zz + k, oy, oyd, tau); break;
        default: step_dofs<4>(phi, in_y, in_z, n - 1, n, yy + k, zz + k, oy, oyd, tau);
      }
    }
    return;
  }
  const double* __restrict f = f_.data();
  const double* __restrict df = df_.data();
  Eigen::Index p = 0;
  for (Eigen::Index j = 1; j < n; ++j) {
    const int m = substeps_[static_cast<std::size_t>(j - 1)];
    const double h = m == 1 ? s_[p + 1] - s_[p] : (s_[p + m] - s_[p]) / m;
    if (!(std::abs(h - map_.h) <= 1e-9 * h)) map_ = step_map(az, bz, h);
    const double p00 = map_.phi(0, 0), p01 = map_.phi(0, 1), p10 = map_.phi(1, 0),
                 p11 = map_.phi(1, 1);
    const Eigen::Matrix<double, 2, 4>& gm = map_.gamma;
    for (int i = 0; i < m; ++i, ++p) {
      for (Eigen::Index k = 0; k < d; ++k) {
        const double constant = az * bz * dmp.g[k];
        const Eigen::Index at = k * points + p;
        const double a = constant + f[at], b = h * df[at], c = constant + f[at + 1],
                     e = h * df[at + 1];
        const double yk = yy[k], zk = zz[k];
        yy[k] = p00 * yk + p01 * zk + (gm(0, 0) * a + gm(0, 1) * b + gm(0, 2) * c + gm(0, 3) * e);
        zz[k] = p10 * yk + p11 * zk + (gm(1, 0) * a + gm(1, 1) * b + gm(1, 2) * c + gm(1, 3) * e);
      }
    }
    record(j, p);
  }
}

}  // namespace dmptk
