#include "dmptk/learn/goal.hpp"

#include "dmptk/core/error.hpp"

#include <cmath>

namespace dmptk {

Goal::Tolerance Goal::tolerance_group(const std::vector<std::string>& names, double tolerance,
                                      const Target& target) {
  const std::string what = parameter("tolerance", "the tolerance");
  Tolerance group;
  std::string joined;
  for (const std::string& name : names) {
    int at = -1;
    for (std::size_t c = 0; c < target.columns.size(); ++c)
      if (target.columns[c] == name) at = static_cast<int>(c);
    if (at < 0)
      throw_usage(what + ": '" + name + "' is not a column of " +
                  parameter("target", "the target"));
    group.columns.push_back(at);
    joined += (joined.empty() ? "" : "+") + name;
  }
  if (!(tolerance > 0))
    throw_usage(what + ": the tolerance of '" + joined + "' must be a positive number");
  group.tolerance = tolerance;
  return group;
}

void Goal::bind(const std::vector<std::string>& columns) {
  if (success_.empty()) return;
  column_ = -1;
  for (std::size_t i = 0; i < columns.size(); ++i)
    if (columns[i] == success_) column_ = static_cast<int>(i);
  if (column_ < 0)
    throw_usage(parameter("success", "the success column") +
                ": the environment's outcome has no column '" + success_ + "'");
}

bool Goal::reached(const Target& target, double error, const Eigen::VectorXd& outcome,
                   const Eigen::VectorXd& targeted) const {
  if (!success_.empty()) return outcome[column_] != 0;
  if (tolerances_.empty()) return error <= precision_;
  for (const Tolerance& group : tolerances_) {
    double sum = 0;
    for (int c : group.columns)
      sum += (targeted[c] - target.values[c]) * (targeted[c] - target.values[c]);
    if (!(std::sqrt(sum) <= group.tolerance)) return false;
  }
  return true;
}

}  // namespace dmptk
