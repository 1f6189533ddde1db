// The roll-out protocol of DESIGN §5, from the learner's side: the environment
// command runs once as a coprocess (/bin/sh -c CMD); each roll-out sends one
// trajectory table on its standard input and reads one outcome row from its
// standard output (the header of metadata and column names comes before the
// first row). Its standard error passes through to ours.
#pragma once

#include "dmptk/table.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace dmptk {

class Environment {
 public:
  // timeout: seconds to wait for each answer (the header included).
  Environment(std::string command, double timeout);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  // One roll-out. Throws Error naming the environment when it exits, does not
  // answer within the timeout, or answers with something that is not an
  // outcome row (then the environment is stopped).
  Eigen::VectorXd roll_out(const Table& trajectory);
  // The outcome's column names (after the first roll-out).
  const std::vector<std::string>& columns() const { return columns_; }
  long rollouts() const { return count_; }

 private:
  std::string next_line();  // one line of the environment's output, or throws
  [[noreturn]] void fail(const std::string& what);
  std::string ended(const std::string& otherwise);  // why its output or input closed
  void stop();
  std::string command_;
  double timeout_;
  int pid_ = -1, to_ = -1, from_ = -1;
  std::string buffer_;
  std::vector<std::string> columns_;
  long count_ = 0;
};

}  // namespace dmptk
