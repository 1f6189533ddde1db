// The loop every learner shares (stage 2 and stage 3): a roll-out of a
// movement is answered from the log when resuming, else by the evaluation;
// it is logged, scored against the target, checked against the goal, and the
// best kept; the run is done when the goal is reached or the budget spent.
// The learners (manifold.hpp, policy_search.hpp) only choose what to roll out.
// A probe (a roll-out made only to estimate a gradient) may be kept from
// stopping the run and from becoming its result. With `stall` N > 0 the run
// is also done when it stops improving: after roll-out k > N, when the
// result's error is above (1 - stall_fraction) times what it was after
// roll-out k - N (the rule of dmp-learn's switch from stage 2 to stage 3).
// With `repeats` N > 1 (noise-aware evaluation) a learner's roll-out of a
// movement executes it N times, each a roll-out of its own (its own number,
// so its own noise, and its own row of the log); the learner, the goal and
// the result see the mean of the N outcomes, and its spread: the standard
// error of that mean in the error's metric, sqrt(sum_c w_c s_c^2 / N) over
// the target's columns c (s_c the sample standard deviation). The budget
// counts the executions; the last movement's may be cut short by it.
#pragma once

#include "dmptk/dmp/dmp.hpp"
#include "dmptk/dmp/integrator.hpp"
#include "dmptk/learn/evaluation.hpp"
#include "dmptk/learn/goal.hpp"
#include "dmptk/learn/rollout_log.hpp"
#include "dmptk/learn/target.hpp"

#include <Eigen/Core>

#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace dmptk {

// Whether a roll-out becomes a search's result: the first that reaches the
// goal, else one of smaller error than the result so far (the first of equal ones).
inline bool becomes_result(bool reached, double error, bool result_reached, double result_error) {
  return reached || (!result_reached && error < result_error);
}

// The trajectory a roll-out of `dmp` sends: integrated at `dt`, or, when dt <=
// 0, at the DMP's sample_dt metadata (0.002 s without it).
Table movement_table(Integrator& integrator, const Dmp& dmp, double dt);

class Search {
 public:
  struct Options {
    long max_rollouts = 100;            // the budget
    double dt = -1;                     // roll-out sample interval; <= 0: the DMP's sample_dt
    std::vector<std::string> required;  // outcome columns that must exist, besides the target's
    long stall = 0;                     // > 0: done when N roll-outs improved too little
    double stall_fraction = 0.01;       // the least relative improvement over `stall` roll-outs
    long repeats = 1;                   // executions of each movement, their outcomes averaged
    // Told of each roll-out: "roll-out N[ (from the log)] (what): error E, best B[, reached]".
    std::function<void(const std::string&)> progress;
  };
  struct Trial {
    Eigen::VectorXd outcome;
    double error = 0, reward = 0;
    bool replayed = false, reached = false;
    double spread = 0;    // the mean's standard error (0 for one execution)
    long executions = 1;  // how many made the mean (repeats, or fewer at the budget's end)
  };
  enum class Role { candidate, probe };  // a probe can neither stop the run nor be its result
  struct Best {
    Eigen::VectorXd parameters;
    Dmp dmp;
    double error;
    bool reached = false;
    double spread = 0;
    long executions = 1;
    Eigen::VectorXd outcome;  // what it was measured to reach (the mean, with repeats)
  };
  // `parameter_names` name the learner's parameters (query or theta), as the log does.
  Search(Evaluation& evaluation, Target target, Goal goal, std::vector<std::string> parameter_names,
         RolloutLog log, Options options);

  // One roll-out of `dmp`, whose parameters are `parameters`; `what` labels it in progress.
  Trial roll_out(const Eigen::VectorXd& parameters, const Dmp& dmp, std::string_view what,
                 Role role = Role::candidate);
  struct Candidate {
    Eigen::VectorXd parameters;
    Dmp dmp;
    std::string what;
    Role role = Role::candidate;
  };
  // Independent roll-outs (a population, the probes of a gradient): the same as roll_out() of
  // each in turn until the search is done (the goal reached, the budget spent, a stall), which
  // it returns the trials of, and no more; the evaluation may make them at once
  // (Evaluation::evaluate_batch). They are logged and told to progress in their order.
  std::vector<Trial> roll_out_batch(const std::vector<Candidate>& candidates);
  // The goal is reached, the budget spent or (with `stall`) the run stalled.
  bool done() const { return done_; }
  bool stalled() const { return stalled_; }
  long rollouts() const { return rollouts_; }
  long max_rollouts() const { return options_.max_rollouts; }
  long repeats() const { return options_.repeats; }
  // The movements the budget has room for (the last one's executions possibly cut short).
  long movements_left() const {
    return (options_.max_rollouts - rollouts_ + options_.repeats - 1) / options_.repeats;
  }
  const Best& best() const { return best_; }
  const Target& target() const { return target_; }
  const std::vector<std::string>& outcome_columns() const { return outcome_columns_; }
  // The outcome's values in the target's columns (after the first roll-out).
  Eigen::VectorXd targeted(const Eigen::VectorXd& outcome) const;

 private:
  void bind(std::vector<std::string> columns, const std::string& where);
  // The trajectory of roll-out `number` (a data error names the roll-out).
  Table trajectory(const Dmp& dmp, long number);
  // The executions of candidates (each `repeats` times), at most `limit`, the logged ones first;
  // `one`: made by evaluate() when a single one is left (roll_out()).
  std::vector<Trial> execute(const std::vector<Candidate>& candidates, long limit, bool one);
  // Roll-out rollouts_ + 1, execution `repeat` (1, 2, ...) of its movement: bound, logged and
  // added to `outcomes`, the movement's so far.
  void record_execution(const Eigen::VectorXd& parameters, Eigen::VectorXd outcome, bool replayed,
                        long repeat, std::vector<Eigen::VectorXd>& outcomes);
  // The movement's trial from its executions' outcomes: scored, kept, told.
  Trial conclude(const Candidate& candidate, const std::vector<Eigen::VectorXd>& outcomes,
                 bool replayed);
  // The mean of `outcomes` and its spread (see above).
  std::pair<Eigen::VectorXd, double> mean_and_spread(
      const std::vector<Eigen::VectorXd>& outcomes) const;
  Evaluation& evaluation_;
  Target target_;
  Goal goal_;
  std::vector<std::string> parameter_names_, outcome_columns_;
  std::vector<int> bound_;
  RolloutLog log_;
  Options options_;
  Integrator integrator_;
  Best best_;
  std::vector<double> best_errors_;  // the result's error after each roll-out (with `stall`)
  long rollouts_ = 0;
  bool done_ = false, stalled_ = false;
};

}  // namespace dmptk
