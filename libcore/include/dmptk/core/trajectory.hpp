// A trajectory: sample times and one position column per degree of freedom,
// optionally with velocity (yd.<dof>) and acceleration (ydd.<dof>) columns.
#pragma once

#include "dmptk/core/table.hpp"

#include <Eigen/Core>

#include <string>
#include <utility>
#include <vector>

namespace dmptk {

struct Trajectory {
  Eigen::VectorXd t;
  std::vector<std::string> dofs;
  Eigen::MatrixXd y;                                          // samples x DOF
  Eigen::MatrixXd yd;                                         // empty, or samples x DOF
  Eigen::MatrixXd ydd;                                        // empty, or samples x DOF
  std::vector<std::pair<std::string, std::string>> metadata;  // without kind

  Eigen::Index samples() const { return t.size(); }
  int dof_count() const { return static_cast<int>(dofs.size()); }
};

// Throws Error with the table's origin when the table is not a trajectory:
// no t column, fewer than `min_samples` rows, derivative columns without their DOF.
Trajectory trajectory_from_table(const Table& table, Eigen::Index min_samples = 2);
Table trajectory_to_table(const Trajectory& trajectory);

}  // namespace dmptk
