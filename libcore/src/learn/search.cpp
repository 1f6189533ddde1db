#include "dmptk/learn/search.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>

namespace dmptk {

Table movement_table(Integrator& integrator, const Dmp& dmp, double dt) {
  RollOutOptions roll;
  roll.dt = 0.002;
  if (dt > 0) {
    roll.dt = dt;
  } else {
    for (const auto& [k, v] : dmp.extra_metadata)
      if (k == "sample_dt")
        if (auto n = parse_number(v); n && *n > 0) roll.dt = *n;
  }
  Trajectory trajectory;
  integrator.roll_out(dmp, roll, trajectory);
  return trajectory_to_table(trajectory);
}

Search::Search(Evaluation& evaluation, Target target, Goal goal,
               std::vector<std::string> parameter_names, RolloutLog log, Options options)
    : evaluation_(evaluation),
      target_(std::move(target)),
      goal_(std::move(goal)),
      parameter_names_(std::move(parameter_names)),
      log_(std::move(log)),
      options_(std::move(options)) {
  best_.error = std::numeric_limits<double>::infinity();
  if (!log_.outcome_columns().empty()) bind(log_.outcome_columns(), log_.path());
}

void Search::bind(std::vector<std::string> columns, const std::string& where) {
  for (const std::string& name : options_.required)
    if (std::find(columns.begin(), columns.end(), name) == columns.end())
      throw_usage(parameter("success", "the success column") +
                  ": the environment's outcome has no column '" + name + "'");
  log_.check_columns(columns, where, options_.repeats > 1);
  bound_ = target_.bind(columns);
  goal_.bind(columns);
  outcome_columns_ = std::move(columns);
}

Eigen::VectorXd Search::targeted(const Eigen::VectorXd& outcome) const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(bound_.size()));
  for (std::size_t i = 0; i < bound_.size(); ++i)
    v[static_cast<Eigen::Index>(i)] = outcome[bound_[i]];
  return v;
}

Table Search::trajectory(const Dmp& dmp, long number) {
  try {
    return movement_table(integrator_, dmp, options_.dt);
  } catch (const Error& e) {  // the movement cannot be made (it overflows, ...): name the roll-out
    std::string where = "roll-out " + std::to_string(number);
    if (!e.where().empty()) where.append(" (").append(e.where()).append(")");
    throw Error(where, e.message(), e.kind());
  }
}

Search::Trial Search::roll_out(const Eigen::VectorXd& parameters, const Dmp& dmp,
                               std::string_view what, Role role) {
  // The first execution is made even past the budget (as a single roll-out always was).
  const long limit =
      std::max<long>(1, std::min(options_.repeats, options_.max_rollouts - rollouts_));
  return execute({Candidate{parameters, dmp, std::string(what), role}}, limit, true).front();
}

std::vector<Search::Trial> Search::roll_out_batch(const std::vector<Candidate>& candidates) {
  const long all = static_cast<long>(candidates.size()) * options_.repeats;
  return execute(candidates, std::max<long>(0, std::min(all, options_.max_rollouts - rollouts_)),
                 false);
}

std::vector<Search::Trial> Search::execute(const std::vector<Candidate>& candidates, long limit,
                                           bool one) {
  std::vector<Trial> trials;
  const long repeats = options_.repeats;
  std::vector<Eigen::VectorXd> outcomes;
  bool all_replayed = true;
  long next = 0;  // the next execution: candidate next / repeats, repeat next % repeats + 1
  auto take = [&](Eigen::VectorXd outcome, bool replayed) {
    const Candidate& c = candidates[static_cast<std::size_t>(next / repeats)];
    const long repeat = next % repeats + 1;
    ++next;
    record_execution(c.parameters, std::move(outcome), replayed, repeat, outcomes);
    all_replayed = all_replayed && replayed;
    if (repeat == repeats || next == limit) {
      trials.push_back(conclude(c, outcomes, all_replayed));
      outcomes.clear();
      all_replayed = true;
    }
    return !done_;
  };
  // The logged ones first (a resumed run), then the rest from the evaluation, all in order.
  while (next < limit && !done_) {
    const Candidate& c = candidates[static_cast<std::size_t>(next / repeats)];
    std::optional<Eigen::VectorXd> logged =
        log_.replay(c.parameters, repeats > 1 ? next % repeats + 1 : 0);
    if (!logged) break;
    take(std::move(*logged), true);
  }
  if (done_ || next == limit) return trials;
  // A movement executed again (--repeats) is integrated once; one executed once is not copied.
  std::vector<std::optional<Table>> integrated(candidates.size());
  std::vector<std::function<Table()>> tables;
  tables.reserve(static_cast<std::size_t>(limit - next));
  std::vector<Movement> movements;
  movements.reserve(static_cast<std::size_t>(limit - next));
  for (long i = next; i < limit; ++i) {
    const long number = rollouts_ + 1 + (i - next);
    const auto k = static_cast<std::size_t>(i / repeats);
    tables.emplace_back(
        [this, &dmp = candidates[k].dmp, &table = integrated[k], number, repeats]() -> Table {
          if (repeats == 1) return trajectory(dmp, number);
          if (!table) table = trajectory(dmp, number);
          return *table;
        });
    movements.push_back(
        Movement{number, candidates[k].parameters, parameter_names_, tables.back()});
  }
  if (one && movements.size() == 1) {
    take(evaluation_.evaluate(movements.front()), false);
  } else {
    evaluation_.evaluate_batch(
        movements, [&](Eigen::VectorXd outcome) { return take(std::move(outcome), false); });
  }
  return trials;
}

std::pair<Eigen::VectorXd, double> Search::mean_and_spread(
    const std::vector<Eigen::VectorXd>& outcomes) const {
  const auto k = static_cast<double>(outcomes.size());
  Eigen::VectorXd mean = outcomes.front();
  for (std::size_t i = 1; i < outcomes.size(); ++i) mean += outcomes[i];
  if (outcomes.size() == 1) return {mean, 0.0};
  mean /= k;
  double sum = 0;  // sum_c w_c s_c^2 over the target's columns
  for (std::size_t c = 0; c < bound_.size(); ++c) {
    double squares = 0;
    for (const Eigen::VectorXd& o : outcomes) {
      const double d = o[bound_[c]] - mean[bound_[c]];
      squares += d * d;
    }
    sum += target_.weights[static_cast<Eigen::Index>(c)] * squares / (k - 1);
  }
  return {mean, std::sqrt(sum / k)};
}

void Search::record_execution(const Eigen::VectorXd& parameters, Eigen::VectorXd outcome,
                              bool replayed, long repeat, std::vector<Eigen::VectorXd>& outcomes) {
  if (!replayed) {
    if (outcome_columns_.empty()) {
      bind(evaluation_.outcome_columns(), evaluation_.name());
    } else if (evaluation_.outcome_columns() != outcome_columns_) {
      throw_data(evaluation_.name(), "its outcome columns differ from the log's");
    }
  }
  const double error = target_.error(outcome, bound_);
  rollouts_ += 1;
  outcomes.push_back(std::move(outcome));
  if (replayed) return;
  if (options_.repeats == 1) {
    log_.append(rollouts_, parameters, outcome_columns_, outcomes.back(), error,
                target_.reward(error));
  } else {
    const auto [mean, spread] = mean_and_spread(outcomes);
    log_.append(rollouts_, parameters, outcome_columns_, outcomes.back(), error,
                target_.reward(error),
                RolloutLog::Repeat{repeat, target_.error(mean, bound_), spread});
  }
}

Search::Trial Search::conclude(const Candidate& c, const std::vector<Eigen::VectorXd>& outcomes,
                               bool replayed) {
  Trial t;
  const long number = rollouts_;
  auto [mean, spread] = mean_and_spread(outcomes);
  t.outcome = std::move(mean);
  t.spread = spread;
  t.executions = static_cast<long>(outcomes.size());
  t.replayed = replayed;
  t.error = target_.error(t.outcome, bound_);
  t.reward = target_.reward(t.error);
  t.reached = goal_.reached(target_, t.error, t.outcome, targeted(t.outcome));
  const bool candidate = c.role == Role::candidate;
  if (candidate && becomes_result(t.reached, t.error, best_.reached, best_.error)) {
    best_.parameters = c.parameters;
    best_.dmp = c.dmp;
    best_.error = t.error;
    best_.reached = t.reached;
    best_.spread = t.spread;
    best_.executions = t.executions;
    best_.outcome = t.outcome;
  }
  if ((candidate && t.reached) || rollouts_ >= options_.max_rollouts) done_ = true;
  if (options_.stall > 0) {
    for (long e = 0; e < t.executions; ++e) {  // the rule counts roll-outs (executions)
      best_errors_.push_back(best_.error);
      const auto k = static_cast<long>(best_errors_.size());
      if (!best_.reached && k > options_.stall &&
          !(best_.error <= (1 - options_.stall_fraction) *
                               best_errors_[static_cast<std::size_t>(k - 1 - options_.stall)]))
        done_ = stalled_ = true;
    }
  }
  if (options_.progress) {
    std::string text = "roll-out ";
    if (t.executions > 1) text.append(std::to_string(number - t.executions + 1)).append("-");
    text.append(std::to_string(number))
        .append(t.replayed ? " (from the log)" : "")
        .append(" (")
        .append(c.what);
    if (t.executions > 1)
      text.append(", mean of ")
          .append(std::to_string(t.executions))
          .append(", spread ")
          .append(format_number(t.spread));
    text.append("): error ")
        .append(format_number(t.error))
        .append(", best ")
        .append(format_number(best_.error));
    options_.progress(
        text.append(t.reached ? (candidate ? ", reached" : ", a probe within the goal") : "")
            .append(stalled_ ? ", stalled" : ""));
  }
  return t;
}

}  // namespace dmptk
