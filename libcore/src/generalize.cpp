#include "dmptk/generalize.hpp"

#include "dmptk/error.hpp"
#include "dmptk/hull.hpp"
#include "dmptk/io.hpp"
#include "dmptk/table.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

namespace dmptk {

const char* to_string(Kernel kernel) { return kernel == Kernel::gaussian ? "gaussian" : "tricube"; }

Eigen::VectorXd query_scale(const Eigen::MatrixXd& queries) {
  Eigen::VectorXd scale(queries.cols());
  for (Eigen::Index i = 0; i < queries.cols(); ++i) {
    const double range = queries.rows() ? queries.col(i).maxCoeff() - queries.col(i).minCoeff() : 0;
    scale[i] = range > 0 ? range : 1;
  }
  return scale;
}

std::vector<int> nearest_queries(const Eigen::MatrixXd& queries, const Eigen::VectorXd& scale, const Eigen::VectorXd& q,
                                 int k) {
  const auto m = static_cast<int>(queries.rows());
  std::vector<double> d2(static_cast<std::size_t>(m));
  for (int i = 0; i < m; ++i)
    d2[static_cast<std::size_t>(i)] = ((queries.row(i).transpose() - q).array() / scale.array()).square().sum();
  std::vector<int> order(static_cast<std::size_t>(m));
  std::iota(order.begin(), order.end(), 0);
  const auto closer = [&](int a, int b) {
    const double da = d2[static_cast<std::size_t>(a)], db = d2[static_cast<std::size_t>(b)];
    return da < db || (da == db && a < b);
  };
  if (k > 0 && k < m) {
    std::nth_element(order.begin(), order.begin() + k, order.end(), closer);
    order.resize(static_cast<std::size_t>(k));
  }
  std::sort(order.begin(), order.end(), closer);
  return order;
}

struct Generalizer::State {
  std::vector<Example> examples;
  GeneralizeOptions options;
  Eigen::MatrixXd queries;  // examples x dimensions
  Eigen::VectorXd scale;
  std::vector<NormalEquations> equations;
  std::vector<std::string> dofs;
  // GPs: y0 and g per DOF, tau, then the shared parameters.
  std::vector<GaussianProcess> y0, g;
  std::unique_ptr<GaussianProcess> tau;
  std::vector<std::pair<std::string, GaussianProcess>> parameters;
  double sample_dt = 0;
  std::vector<std::string> fit_warnings;
};

Generalizer::Generalizer(std::vector<Example> examples, const GeneralizeOptions& options)
    : s_(std::make_unique<State>()) {
  State& s = *s_;
  s.options = options;
  s.examples = std::move(examples);
  if (s.examples.empty()) throw_data("", "no example to generalize from");
  if (!(options.bandwidth > 0)) throw_usage("the bandwidth must be positive");
  const Example& first = s.examples.front();
  const Eigen::Index dims = first.query.size();
  const auto m = static_cast<Eigen::Index>(s.examples.size());
  s.queries.resize(m, dims);
  s.dofs = first.trajectory.dofs;
  for (Eigen::Index k = 0; k < m; ++k) {
    const Example& e = s.examples[static_cast<std::size_t>(k)];
    if (e.query.size() != dims)
      throw_data("example " + e.id, "its query has " + std::to_string(e.query.size()) + " values, the others " +
                                        std::to_string(dims));
    if (e.trajectory.dofs != s.dofs)
      throw_data("example " + e.id, "its degrees of freedom differ from those of example " + first.id);
    s.queries.row(k) = e.query.transpose();
  }
  s.scale = query_scale(s.queries);
  s.equations.reserve(static_cast<std::size_t>(m));
  for (const Example& e : s.examples) {
    try {
      s.equations.push_back(ls_normal_equations(e.trajectory, options.fit));
    } catch (const Error& error) {
      throw Error("example " + e.id, error.message(), error.kind());
    }
    s.sample_dt += (e.trajectory.t[e.trajectory.samples() - 1] - e.trajectory.t[0]) /
                   static_cast<double>(e.trajectory.samples() - 1) / static_cast<double>(m);
  }
  // Gaussian processes for y0, g (per DOF), tau and the shared parameters.
  const auto d = static_cast<Eigen::Index>(s.dofs.size());
  auto fit_gp = [&](const std::string& what, const Eigen::VectorXd& y) {
    GaussianProcess gp(s.queries, y, options.gp);
    if (!gp.converged())
      s.fit_warnings.push_back("the GP hyperparameters of " + what + " did not converge (" + gp.message() +
                               "); using the best found");
    return gp;
  };
  for (Eigen::Index j = 0; j < d; ++j) {
    Eigen::VectorXd start(m), goal(m);
    for (Eigen::Index k = 0; k < m; ++k) {
      const Trajectory& tr = s.examples[static_cast<std::size_t>(k)].trajectory;
      start[k] = tr.y(0, j);
      goal[k] = tr.y(tr.samples() - 1, j);
    }
    const std::string& name = s.dofs[static_cast<std::size_t>(j)];
    s.y0.push_back(fit_gp("y0." + name, start));
    s.g.push_back(fit_gp("g." + name, goal));
  }
  Eigen::VectorXd durations(m);
  for (Eigen::Index k = 0; k < m; ++k) {
    const Trajectory& tr = s.examples[static_cast<std::size_t>(k)].trajectory;
    durations[k] = tr.t[tr.samples() - 1] - tr.t[0];
  }
  s.tau = std::make_unique<GaussianProcess>(fit_gp("tau", durations));
  // Numeric metadata every example has (e.g. release), generalized like tau.
  for (const auto& [key, text] : first.trajectory.metadata) {
    if (!parse_number(text)) continue;
    Eigen::VectorXd values(m);
    bool everywhere = true;
    for (Eigen::Index k = 0; k < m && everywhere; ++k) {
      everywhere = false;
      for (const auto& [other_key, other_text] : s.examples[static_cast<std::size_t>(k)].trajectory.metadata)
        if (other_key == key)
          if (auto v = parse_number(other_text)) {
            values[k] = *v;
            everywhere = true;
          }
    }
    if (everywhere) s.parameters.emplace_back(key, fit_gp(key, values));
  }
}

Generalizer::~Generalizer() = default;
Generalizer::Generalizer(Generalizer&&) noexcept = default;
Generalizer& Generalizer::operator=(Generalizer&&) noexcept = default;
int Generalizer::dimension() const { return static_cast<int>(s_->queries.cols()); }
std::size_t Generalizer::size() const { return s_->examples.size(); }

Generalized Generalizer::query(const Eigen::VectorXd& q) const {
  const State& s = *s_;
  if (q.size() != s.queries.cols())
    throw_usage("the query has " + std::to_string(q.size()) + " values; the examples' queries have " +
                std::to_string(s.queries.cols()));
  Generalized out;
  out.warnings = s.fit_warnings;
  const double h = s.options.bandwidth;
  const int n = s.options.fit.basis;
  const auto dofs = static_cast<Eigen::Index>(s.dofs.size());
  Eigen::MatrixXd normal = Eigen::MatrixXd::Zero(n, n), rhs = Eigen::MatrixXd::Zero(n, dofs);
  double total = 0;
  for (std::size_t k = 0; k < s.examples.size(); ++k) {
    const double dist = ((s.queries.row(static_cast<Eigen::Index>(k)).transpose() - q).array() / s.scale.array())
                            .matrix()
                            .norm();
    const double u = dist / h;
    const double weight = s.options.kernel == Kernel::gaussian ? std::exp(-0.5 * u * u)
                          : u < 1                              ? std::pow(1 - u * u * u, 3)
                                                               : 0.0;
    if (weight <= 0) continue;
    normal += weight * s.equations[k].normal;
    rhs += weight * s.equations[k].rhs;
    total += weight;
  }
  if (!(total > 1e-300))
    throw_data("", "no example is within the kernel's reach of the query (" + std::string(to_string(s.options.kernel)) +
                       ", bandwidth " + format_number(h) + "); use a larger --bandwidth or the gaussian kernel");
  // Scale by the total weight so that the ridge and the conditioning do not depend on the kernel's far tail.
  normal /= total;
  rhs /= total;

  Dmp& dmp = out.dmp;
  dmp.constants = s.options.fit.constants;
  dmp.dofs = s.dofs;
  dmp.tau = s.tau->mean(q);
  if (!(dmp.tau > 0)) throw_data("", "the generalized duration tau is not positive (" + format_number(dmp.tau) + ")");
  dmp.y0.resize(dofs);
  dmp.g.resize(dofs);
  for (Eigen::Index j = 0; j < dofs; ++j) {
    dmp.y0[j] = s.y0[static_cast<std::size_t>(j)].mean(q);
    dmp.g[j] = s.g[static_cast<std::size_t>(j)].mean(q);
  }
  dmp.w = solve_ridge(normal, rhs, s.options.fit.ridge);
  if (!dmp.w.allFinite()) throw_data("", "the generalized weights are not finite; try fewer basis functions or a larger ridge");
  for (const auto& [key, gp] : s.parameters) dmp.parameters.emplace_back(key, gp.mean(q));
  dmp.extra_metadata.emplace_back("fit", "generalized");
  dmp.extra_metadata.emplace_back("sample_dt", format_number(s.sample_dt));
  dmp.check("");

  const double tolerance = 1e-9 * std::max(1.0, s.queries.cwiseAbs().maxCoeff());
  out.extrapolating = !in_convex_hull(s.queries, q, tolerance);
  if (out.extrapolating) {
    std::string text;
    for (Eigen::Index i = 0; i < q.size(); ++i) text += (i ? "," : "") + format_number(q[i]);
    out.warnings.push_back("the query " + text + " is outside the convex hull of the " +
                           std::to_string(s.examples.size()) + " example queries: extrapolating");
  }
  return out;
}

}  // namespace dmptk
