// When a learner stops (section V: "within the desired precision").
#pragma once

#include "dmptk/learn/target.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace dmptk {

// The goal is reached when the error is at most `precision`; or, with
// tolerances, when every tolerance group is within its tolerance: a group is
// some target columns (x+y=0.01,angle=0.0175), its deviation the Euclidean
// norm of theirs; or, when `success` names an outcome column, when that
// column is nonzero (e.g. caught).
class Goal {
 public:
  struct Tolerance {
    std::vector<int> columns;  // positions among the target's columns
    double tolerance;
  };
  // The group of the target's columns `names` within `tolerance`; a usage
  // error names a column the target lacks or a tolerance that is not positive.
  static Tolerance tolerance_group(const std::vector<std::string>& names, double tolerance,
                                   const Target& target);

  Goal(double precision, std::string success = {}, std::vector<Tolerance> tolerances = {})
      : precision_(precision), success_(std::move(success)), tolerances_(std::move(tolerances)) {}
  const std::string& success() const { return success_; }
  // Binds the success column among the outcome's; a usage error when it is not one.
  void bind(const std::vector<std::string>& outcome_columns);
  // `targeted`: the outcome's values in the target's columns.
  bool reached(const Target& target, double error, const Eigen::VectorXd& outcome,
               const Eigen::VectorXd& targeted) const;

 private:
  double precision_;
  std::string success_;
  std::vector<Tolerance> tolerances_;
  int column_ = -1;
};

}  // namespace dmptk
