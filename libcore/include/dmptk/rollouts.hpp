// What every learner shares (DESIGN §5): the target and its reward, and the
// roll-outs themselves: sent to the environment, appended and flushed to a
// log as each completes, and replayed from that log on --resume.
#pragma once

#include "dmptk/dmp.hpp"
#include "dmptk/environment.hpp"
#include "dmptk/rollout.hpp"
#include "dmptk/table.hpp"

#include <Eigen/Core>

#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace dmptk {

// --target c=v[,c=v...] over outcome columns, --weights c=w[,...] (default 1):
// error = sqrt(sum_c w_c (outcome_c - target_c)^2); reward r = exp(-error / s)
// as in the paper (section V, s = 1), or 1 / (1 + error / s); s: reward_scale.
// Both are positive, as PoWER needs.
struct Target {
  enum class Reward { exp, inverse };
  std::vector<std::string> columns;
  Eigen::VectorXd values, weights;
  Reward reward_shape = Reward::exp;
  double reward_scale = 1;

  static Target parse(std::string_view target, std::string_view weights);
  // Positions of the target's columns among the outcome's; a usage error names a missing one.
  std::vector<int> bind(const std::vector<std::string>& outcome_columns) const;
  double error(const Eigen::VectorXd& outcome, const std::vector<int>& bound) const;
  double reward(double error) const;
};

// The roll-outs of a learning run. Each is identified by its parameters (the
// learner's query or theta): on --resume, the learner repeats its run and
// every roll-out whose parameters match the next logged row is answered from
// the log instead of the environment; a mismatch is an error (another run's
// log). The log is a table (kind=rollout-log): rollout, the parameters
// (p.<name>), the outcome's columns, error, reward; one row appended and
// fsynced per roll-out. A last line cut short by a kill is dropped.
class Rollouts {
 public:
  struct Options {
    std::string environment;  // command
    double timeout = 60;      // s
    std::string log;          // path, or empty
    std::string resume;       // path of the log to continue, or empty
    std::vector<std::pair<std::string, std::string>> metadata;  // written to the log's header
    // When the environment fails during a roll-out (exits, is killed, hangs
    // past the timeout, answers garbage): start it again and repeat that
    // roll-out, up to this many times in a row; then the failure is the error.
    int restarts = 0;
    std::vector<std::string> required;  // outcome columns that must exist (e.g. --success), besides the target's
    std::function<void(const std::string&)> warn;  // told of each restart
  };
  Rollouts(Options options, Target target, std::vector<std::string> parameter_names);
  ~Rollouts();

  struct Result {
    Eigen::VectorXd outcome;
    double error = 0, reward = 0;
    bool replayed = false;
  };
  // `trajectory` is called only when the environment is needed.
  Result roll_out(const Eigen::VectorXd& parameters, const std::function<Table()>& trajectory);
  long count() const { return count_; }
  const std::vector<std::string>& outcome_columns() const { return outcome_columns_; }
  const Target& target() const { return target_; }
  // The outcome's values in the target's columns (after the first roll-out).
  Eigen::VectorXd targeted(const Eigen::VectorXd& outcome) const;

 private:
  void write_header();
  void bind_outcome(std::vector<std::string> columns, const std::string& where);
  Options options_;
  Target target_;
  std::vector<std::string> parameter_names_, outcome_columns_;
  std::vector<int> bound_;
  std::unique_ptr<Environment> environment_;
  std::vector<Eigen::VectorXd> logged_;  // rows to replay
  std::size_t replay_ = 0;
  int log_fd_ = -1;
  bool header_written_ = false;
  long count_ = 0;
};

// When a learner stops: the error is at most `precision`; or, with
// tolerances, every tolerance group is within its tolerance: a group is
// target columns joined by '+' (x+y=0.01,angle=0.0175), its deviation the
// Euclidean norm of theirs; or, when `success` names an outcome column, that
// column is nonzero (e.g. caught).
class Goal {
 public:
  struct Tolerance {
    std::vector<int> columns;  // positions among the target's columns
    double tolerance;
  };
  Goal(double precision, std::string success, std::vector<Tolerance> tolerances = {})
      : precision_(precision), success_(std::move(success)), tolerances_(std::move(tolerances)) {}
  // "C[+C...]=T[,...]" over the target's columns; a usage error otherwise.
  static std::vector<Tolerance> parse_tolerances(std::string_view text, const Target& target);
  // A usage error when the outcome has no column `success`.
  bool reached(const Rollouts& rollouts, const Rollouts::Result& result);

 private:
  double precision_;
  std::string success_;
  std::vector<Tolerance> tolerances_;
  int column_ = -1;
};

// Whether a roll-out becomes a search's result: the first that reaches the
// goal, else one of smaller error than the result so far (the first of equal ones).
inline bool becomes_result(bool reached, double error, bool result_reached, double result_error) {
  return reached || (!result_reached && error < result_error);
}

// The trajectory a roll-out of `dmp` sends: integrated at `dt`, or, when dt <=
// 0, at the DMP's sample_dt metadata (0.002 s without it).
Table movement_table(Integrator& integrator, const Dmp& dmp, double dt);

}  // namespace dmptk
