// The flat parameter vector theta of a DMP that stage 3 searches (section IV):
// the groups w (shape weights, basis x DOF), g (goals), tau (duration) and any
// further movement parameter by name (e.g. release). y0 is never part of it:
// the movement starts where the robot is.
#pragma once

#include "dmptk/dmp/dmp.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace dmptk {

class ThetaLayout {
 public:
  // `groups`: "w", "g", "tau" or the name of one of `start`'s parameters.
  // A usage error names a group the DMP does not have.
  ThetaLayout(const Dmp& start, const std::vector<std::string>& groups);

  Eigen::Index size() const { return static_cast<Eigen::Index>(entries_.size()); }
  // Per entry: its column name in the dmp table (w3.s1, g.e1, tau, release).
  const std::vector<std::string>& names() const { return names_; }
  // Per entry: the group it belongs to.
  const std::string& group(Eigen::Index i) const {
    return groups_[static_cast<std::size_t>(entries_[static_cast<std::size_t>(i)].group)];
  }
  // Per entry: the scale of its group in the start (see power-learn(1)):
  // w.<dof>: the RMS of that DOF's weights; g: the largest |g - y0| over the
  // DOFs; tau: tau; a parameter: its magnitude. A zero scale becomes 1.
  const Eigen::VectorXd& scale() const { return scale_; }

  Eigen::VectorXd get(const Dmp& dmp) const;
  // Writes theta into `dmp` (same shape as the start), allocation-free. tau is
  // kept at least 1e-3 of the start's and release within [0, 1].
  void set(const Eigen::VectorXd& theta, Dmp& dmp) const;

 private:
  enum class Kind { weight, goal, tau, parameter };
  struct Entry {
    Kind kind;
    int dof, index;  // weight: basis index and DOF; goal: DOF; parameter: its position
    int group;
  };
  std::vector<Entry> entries_;
  std::vector<std::string> names_, groups_;
  Eigen::VectorXd scale_;
  double min_tau_ = 0;
};

}  // namespace dmptk
