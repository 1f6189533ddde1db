// The log of a learning run (doc/design.md §5): a table (kind=rollout-log) of
// one row per roll-out, `rollout`, the parameters (p.<name>), the outcome's
// columns, `error`, `reward` and `check` (the cksum(1) CRC of the row's text before
// it), appended and fsynced as each roll-out completes, so that a run that is
// killed loses nothing; resumed, it answers the run's first roll-outs again
// instead of the environment.
// A log may hold the sections of several runs (dmp-learn's stages), each
// started by the line "# section=NAME" and holding a log as above: a run
// given a section replays and appends only its own, which must be the last
// when it grows; a section not yet in the file is started at its end.
// A run that executes each movement several times (Search's repeats) logs
// three more columns before `check`: `repeat` (1, 2, ... within the
// movement), `mean_error` and `spread` (the error of the mean of the
// movement's executions so far, and that mean's standard error).
#pragma once

#include <Eigen/Core>

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dmptk {

class RolloutLog {
 public:
  using Metadata = std::vector<std::pair<std::string, std::string>>;
  // No log: nothing is written or replayed.
  RolloutLog() = default;
  // A new log at `path`: refused now if the file exists; created with the
  // first roll-out (a run that fails before any leaves no empty log).
  static RolloutLog create(std::string path, std::vector<std::string> parameter_names,
                           Metadata metadata, std::string section = {});
  // Continues the log at `path`: its rows are replayed, then new ones
  // appended. A last line cut short by a kill is dropped (and cut off the
  // file); a header of other parameters, a blank line or a row that does not
  // give its check (a damaged log) is an error at its line.
  // With `section`, only that section of the file (started at its end when missing).
  static RolloutLog resume(std::string path, std::vector<std::string> parameter_names,
                           Metadata metadata, std::string section = {});
  RolloutLog(RolloutLog&& other) noexcept;
  RolloutLog& operator=(RolloutLog&& other) noexcept;
  RolloutLog(const RolloutLog&) = delete;
  RolloutLog& operator=(const RolloutLog&) = delete;
  ~RolloutLog();

  bool enabled() const { return !path_.empty(); }
  const std::string& path() const { return path_; }
  // A resumed log's outcome columns (empty when it had no header).
  const std::vector<std::string>& outcome_columns() const { return outcome_columns_; }
  // A data error at `where` when an outcome column has a name of the log's own columns
  // (with `repeats`, also those of the repeat columns).
  void check_columns(const std::vector<std::string>& outcome_columns, const std::string& where,
                     bool repeats = false) const;
  // The next logged roll-out's outcome, if any is left to replay; a data error
  // when it was made with other parameters (the log of another run), or when it is not
  // execution `repeat` of its movement (0: a log without repeat columns).
  std::optional<Eigen::VectorXd> replay(const Eigen::VectorXd& parameters, long repeat = 0);
  struct Repeat {
    long index;         // 1, 2, ... within the movement
    double mean_error;  // of the mean of its executions so far
    double spread;      // that mean's standard error
  };
  // Appends roll-out `number` (the header first) and syncs it.
  void append(long number, const Eigen::VectorXd& parameters,
              const std::vector<std::string>& outcome_columns, const Eigen::VectorXd& outcome,
              double error, double reward, std::optional<Repeat> repeat = std::nullopt);

 private:
  void write_header(const std::vector<std::string>& outcome_columns);
  void check_repeats(bool repeats, std::size_t row) const;
  std::string path_, section_;
  std::vector<std::string> parameter_names_, outcome_columns_;
  Metadata metadata_;
  std::vector<Eigen::VectorXd> logged_;  // rows to replay
  std::size_t replayed_ = 0;
  int fd_ = -1;
  bool header_written_ = false;
  bool sealed_ = false;          // another section follows this one: it cannot grow
  bool repeat_columns_ = false;  // the header has repeat,mean_error,spread
};

}  // namespace dmptk
