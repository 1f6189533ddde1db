// The roll-out protocol of doc/design.md §5, from the learner's side: the environment
// command runs once as a coprocess (/bin/sh -c CMD); each roll-out sends one
// trajectory table on its standard input and reads one outcome row from its
// standard output (the header of metadata and column names comes before the
// first row). Its standard error passes through to ours.
#pragma once

#include "dmptk/core/table.hpp"
#include "dmptk/learn/evaluation.hpp"

#include <Eigen/Core>

#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace dmptk {

// The environment's answer read line by line: comment and blank lines, a
// header of column names once, then rows of as many finite numbers. Apart
// from the pipe, so that tests and the fuzzer can drive it.
class OutcomeParser {
 public:
  // One line without its newline; true when it completed a row (see row()).
  // Throws Error (no location) when the line cannot be part of an outcome table.
  bool line(std::string_view text);
  const std::vector<std::string>& columns() const { return columns_; }
  const Eigen::VectorXd& row() const { return row_; }

 private:
  std::vector<std::string> columns_;
  Eigen::VectorXd row_;
};

class Environment {
 public:
  // timeout: seconds a roll-out may take, from the first byte of its table sent to the
  // last of its row read (its comment lines and the header included).
  Environment(std::string command, double timeout);
  ~Environment();
  Environment(const Environment&) = delete;
  Environment& operator=(const Environment&) = delete;

  // One roll-out. Throws Error naming the environment when it exits, does not
  // answer within the timeout, or answers with something that is not an
  // outcome row (then the environment is stopped).
  // `number`: the roll-out's number in the run (default: this process's count + 1), sent
  // as the table's `rollout` metadata and named in messages. The answers are told apart
  // (dmptk(7), THE ROLL-OUT PROTOCOL): output already waiting before the table is sent is
  // an error ("it answered before reading its input", "it answered more than once for
  // roll-out N-1"), and so is an outcome column echo.rollout that is not `number`.
  Eigen::VectorXd roll_out(const Table& trajectory, long number = 0);
  // The outcome's column names (after the first roll-out).
  const std::vector<std::string>& columns() const { return parser_.columns(); }
  long rollouts() const { return count_; }

 private:
  std::string next_line();  // one line of the environment's output by deadline_, or throws
  void send(const std::string& data);  // the table, by deadline_, or throws
  [[noreturn]] void too_late();
  bool output_waiting();  // whether it has written anything we have not read yet
  // `what` is shown with its control bytes replaced; `note` (ours) as it is.
  [[noreturn]] void fail(const std::string& what, const std::string& note = "");
  std::string ended(const std::string& otherwise);  // why its output or input closed
  void stop();
  std::string command_;
  double timeout_;
  std::chrono::steady_clock::time_point deadline_;  // of the roll-out under way
  int pid_ = -1, to_ = -1, from_ = -1;
  std::string buffer_;
  OutcomeParser parser_;
  long count_ = 0, number_ = 1, previous_ = 0;
  Eigen::Index echo_ = -2;  // the column echo.rollout (-1: none; -2: no header yet)
};

// Makes SIGTERM, SIGINT, SIGHUP, SIGQUIT and SIGPIPE stop the process group of every
// environment running now (SIGKILL) before the process dies of the signal as it would have:
// for a program that runs environments (the learners call it), so that no environment is
// left behind. A signal that is ignored stays ignored (nohup, a background job's SIGINT).
void stop_environments_on_signals();

// The environment as a learner's evaluation: the command started at the first
// roll-out and kept running. When it fails during a roll-out (exits, is
// killed, hangs past the timeout, answers garbage), it is started again and
// the roll-out repeated, up to `restarts` times in a row; then the failure is
// the error. `warn` is told of each restart.
class EnvironmentEvaluation final : public Evaluation {
 public:
  struct Options {
    std::string command;
    double timeout = 60;  // s, for each roll-out's answer
    int restarts = 0;
    std::function<void(const std::string&)> warn;
  };
  explicit EnvironmentEvaluation(Options options);
  Eigen::VectorXd evaluate(const Movement& movement) override;
  // Roll-out `number` of the run with the movement's trajectory table, as evaluate().
  Eigen::VectorXd roll_out(const Table& trajectory, long number);
  // Those of the environment running now (after the first roll-out).
  const std::vector<std::string>& outcome_columns() const override;
  std::string name() const override { return "environment '" + options_.command + "'"; }

 private:
  Options options_;
  std::unique_ptr<Environment> environment_;
  std::vector<std::string> none_;
};

// `jobs` copies of the environment (parallel roll-outs, --jobs): each an EnvironmentEvaluation of
// its own, with its own coprocess, started when first needed and restarted as that one is. A
// batch's roll-outs go to whichever copy is free, concurrently, and its outcomes come back in
// the batch's order; when the environment's answer depends only on the table it reads (its
// rollout metadata included), as throw-sim's, cup-sim's and track-ball's do, they are those
// of one copy making them one by one. The copies must answer with the same columns. When take()
// ends the batch, the roll-outs already begun on other copies are finished but not given to it
// (warn says so): the result never depends on the number of copies.
class EnvironmentPool final : public Evaluation {
 public:
  static constexpr int max_jobs = 64;
  EnvironmentPool(const EnvironmentEvaluation::Options& options, int jobs);
  // By the first copy.
  Eigen::VectorXd evaluate(const Movement& movement) override;
  // With one copy, or one movement, as Evaluation's; else on up to jobs() threads.
  void evaluate_batch(const std::vector<Movement>& movements, const Take& take) override;
  // The first answer's (empty before it).
  const std::vector<std::string>& outcome_columns() const override { return columns_; }
  std::string name() const override { return copies_.front()->name(); }
  int jobs() const { return static_cast<int>(copies_.size()); }

 private:
  // A data error unless copy `copy`'s columns are the pool's (then the first answer's).
  void check_columns(const std::vector<std::string>& columns, std::size_t copy, long number);
  std::vector<std::unique_ptr<EnvironmentEvaluation>> copies_;
  std::vector<std::string> columns_;
  std::function<void(const std::string&)> warn_;  // the copies' (roll-outs run but not taken)
};

}  // namespace dmptk
