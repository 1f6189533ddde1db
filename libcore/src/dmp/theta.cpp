#include "dmptk/dmp/theta.hpp"

#include "dmptk/core/error.hpp"

#include <algorithm>
#include <cmath>

namespace dmptk {

namespace {
std::string learned_groups() { return parameter("learn", "the learned groups"); }
}  // namespace

ThetaLayout::ThetaLayout(const Dmp& start, const std::vector<std::string>& groups)
    : groups_(groups) {
  start.check("the start");
  std::vector<double> scales;
  for (std::size_t k = 0; k < groups.size(); ++k) {
    const std::string& group = groups[k];
    const int gi = static_cast<int>(k);
    if (std::count(groups.begin(), groups.end(), group) > 1)
      throw_usage(learned_groups() + " names '" + group + "' twice");
    if (group == "w") {
      for (int d = 0; d < start.dof_count(); ++d) {
        const double rms =
            start.basis_size() > 0 ? start.w.col(d).norm() / std::sqrt(start.basis_size()) : 0;
        for (int b = 0; b < start.basis_size(); ++b) {
          entries_.push_back({Kind::weight, d, b, gi});
          std::string name = "w";
          name.append(std::to_string(b + 1))
              .append(".")
              .append(start.dofs[static_cast<std::size_t>(d)]);
          names_.push_back(std::move(name));
          scales.push_back(rms > 0 ? rms : 1);
        }
      }
    } else if (group == "g") {
      const double amplitude = (start.g - start.y0).cwiseAbs().maxCoeff();
      for (int d = 0; d < start.dof_count(); ++d) {
        entries_.push_back({Kind::goal, d, 0, gi});
        names_.push_back(std::string("g.").append(start.dofs[static_cast<std::size_t>(d)]));
        scales.push_back(amplitude > 0 ? amplitude : 1);
      }
    } else if (group == "tau") {
      entries_.push_back({Kind::tau, 0, 0, gi});
      names_.emplace_back("tau");
      scales.push_back(start.tau);
    } else {
      int at = -1;
      for (std::size_t p = 0; p < start.parameters.size(); ++p)
        if (start.parameters[p].first == group) at = static_cast<int>(p);
      if (at < 0) {
        std::string have = "w,g,tau";
        for (const auto& [name, value] : start.parameters) have.append(",").append(name);
        throw_usage(learned_groups() + ": the start has no parameter group '" + group +
                    "' (it has " + have + ")");
      }
      const double v = std::abs(start.parameters[static_cast<std::size_t>(at)].second);
      entries_.push_back({Kind::parameter, 0, at, gi});
      names_.push_back(group);
      scales.push_back(v > 0 ? v : 1);
    }
  }
  if (entries_.empty()) throw_usage(learned_groups() + " names no parameters");
  scale_ =
      Eigen::Map<const Eigen::VectorXd>(scales.data(), static_cast<Eigen::Index>(scales.size()));
  min_tau_ = 1e-3 * start.tau;
}

Eigen::VectorXd ThetaLayout::get(const Dmp& dmp) const {
  Eigen::VectorXd theta(size());
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    double& v = theta[static_cast<Eigen::Index>(i)];
    switch (e.kind) {
      case Kind::weight: v = dmp.w(e.index, e.dof); break;
      case Kind::goal: v = dmp.g[e.dof]; break;
      case Kind::tau: v = dmp.tau; break;
      case Kind::parameter: v = dmp.parameters[static_cast<std::size_t>(e.index)].second; break;
    }
  }
  return theta;
}

void ThetaLayout::set(const Eigen::VectorXd& theta, Dmp& dmp) const {
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    const double v = theta[static_cast<Eigen::Index>(i)];
    switch (e.kind) {
      case Kind::weight: dmp.w(e.index, e.dof) = v; break;
      case Kind::goal: dmp.g[e.dof] = v; break;
      case Kind::tau: dmp.tau = std::max(v, min_tau_); break;
      case Kind::parameter: {
        auto& [name, value] = dmp.parameters[static_cast<std::size_t>(e.index)];
        value = name == "release" ? std::clamp(v, 0.0, 1.0) : v;  // release: a fraction of tau
        break;
      }
    }
  }
}

}  // namespace dmptk
