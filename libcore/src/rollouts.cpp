#include "dmptk/rollouts.hpp"

#include "dmptk/cli.hpp"
#include "dmptk/error.hpp"
#include "dmptk/io.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstring>
#include <fstream>
#include <limits>
#include <sstream>

namespace dmptk {

namespace {

void write_all(int fd, const std::string& text, const std::string& path) {
  for (std::size_t done = 0; done < text.size();) {
    const ssize_t n = ::write(fd, text.data() + done, text.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw_data(path, std::string("cannot write the log: ") + std::strerror(errno));
    done += static_cast<std::size_t>(n);
  }
  if (::fdatasync(fd) != 0) throw_data(path, std::string("cannot sync the log: ") + std::strerror(errno));
}

}  // namespace

Target Target::parse(std::string_view target, std::string_view weights) {
  Target t;
  const auto pairs = cli::parse_assignments("--target", target);
  t.values.resize(static_cast<Eigen::Index>(pairs.size()));
  t.weights = Eigen::VectorXd::Ones(t.values.size());
  for (std::size_t i = 0; i < pairs.size(); ++i) {
    for (const auto& c : t.columns)
      if (c == pairs[i].first) throw_usage("--target names column '" + c + "' twice");
    t.columns.push_back(pairs[i].first);
    t.values[static_cast<Eigen::Index>(i)] = pairs[i].second;
  }
  if (!weights.empty())
    for (const auto& [name, w] : cli::parse_assignments("--weights", weights)) {
      if (!(w >= 0)) throw_usage("--weights: the weight of '" + name + "' must not be negative");
      bool found = false;
      for (std::size_t i = 0; i < t.columns.size(); ++i)
        if (t.columns[i] == name) {
          t.weights[static_cast<Eigen::Index>(i)] = w;
          found = true;
        }
      if (!found) throw_usage("--weights: '" + name + "' is not a column of --target");
    }
  return t;
}

std::vector<int> Target::bind(const std::vector<std::string>& outcome) const {
  std::vector<int> bound;
  for (const auto& c : columns) {
    int at = -1;
    for (std::size_t i = 0; i < outcome.size(); ++i)
      if (outcome[i] == c) at = static_cast<int>(i);
    if (at < 0) {
      std::string have;
      for (const auto& o : outcome) have += (have.empty() ? "" : ",") + o;
      throw_usage("--target: the environment's outcome has no column '" + c + "' (it has " + have + ")");
    }
    bound.push_back(at);
  }
  return bound;
}

double Target::error(const Eigen::VectorXd& outcome, const std::vector<int>& bound) const {
  double sum = 0, largest = 0;
  for (std::size_t i = 0; i < bound.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double d = outcome[bound[i]] - values[k];
    sum += weights[k] * d * d;
    largest = std::max(largest, std::sqrt(weights[k]) * std::abs(d));
  }
  if (std::isfinite(sum) && (sum >= std::numeric_limits<double>::min() || sum == 0)) return std::sqrt(sum);
  // The squares overflow (or underflow): the same norm scaled by its largest term.
  if (!std::isfinite(largest)) return largest;
  sum = 0;
  for (std::size_t i = 0; i < bound.size(); ++i) {
    const auto k = static_cast<Eigen::Index>(i);
    const double d = std::sqrt(weights[k]) * (outcome[bound[i]] - values[k]) / largest;
    sum += d * d;
  }
  return largest * std::sqrt(sum);
}

double Target::reward(double e) const {
  const double x = e / reward_scale;
  return reward_shape == Reward::exp ? std::exp(-x) : 1 / (1 + x);
}

Rollouts::Rollouts(Options options, Target target, std::vector<std::string> parameter_names)
    : options_(std::move(options)), target_(std::move(target)), parameter_names_(std::move(parameter_names)) {
  if (!options_.resume.empty()) {
    if (!options_.log.empty() && !cli::same_file(options_.log, options_.resume))
      throw_usage("--resume FILE continues the log FILE; give no other --log");
    options_.log = options_.resume;
    std::ifstream in(options_.resume, std::ios::binary);
    if (!in) throw_data(options_.resume, std::string("cannot open the log to resume: ") + std::strerror(errno));
    std::stringstream text;
    text << in.rdbuf();
    std::string all = text.str();
    // Only complete lines count; a last line cut short by a kill is dropped (and cut off the file).
    const std::size_t end = all.rfind('\n');
    const std::size_t keep = end == std::string::npos ? 0 : end + 1;
    all.resize(keep);
    std::vector<std::string> lines;
    std::istringstream ls(all);
    for (std::string line; std::getline(ls, line);) lines.push_back(line);
    std::size_t at = 0;
    long number = 0;
    while (at < lines.size() && !lines[at].empty() && lines[at][0] == '#') ++at;
    if (at < lines.size()) {
      const std::vector<std::string> header = split_commas(lines[at]);
      const std::size_t p = parameter_names_.size();
      bool ok = header.size() >= p + 3 && header[0] == "rollout" && header[header.size() - 2] == "error" &&
                header.back() == "reward";
      for (std::size_t i = 0; ok && i < p; ++i) ok = header[1 + i] == "p." + parameter_names_[i];
      if (!ok) throw_data(options_.resume + ":" + std::to_string(at + 1), "not the log of this kind of run (its columns differ)");
      bind_outcome({header.begin() + static_cast<long>(1 + p), header.end() - 2}, options_.resume);
      header_written_ = true;
      for (std::size_t r = at + 1; r < lines.size(); ++r) {
        if (lines[r].empty()) break;
        const std::vector<std::string> fields = split_commas(lines[r]);
        if (fields.size() != header.size())
          throw_data(options_.resume + ":" + std::to_string(r + 1), "the row does not have the header's columns");
        Eigen::VectorXd row(static_cast<Eigen::Index>(fields.size()));
        for (std::size_t i = 0; i < fields.size(); ++i)
          if (!read_number(fields[i].data(), fields[i].data() + fields[i].size(), row[static_cast<Eigen::Index>(i)]))
            throw_data(options_.resume + ":" + std::to_string(r + 1), "'" + fields[i] + "' is not a number");
        if (row[0] != static_cast<double>(++number))
          throw_data(options_.resume + ":" + std::to_string(r + 1), "the roll-outs are not numbered 1, 2, ...");
        logged_.push_back(row);
      }
    }
    log_fd_ = ::open(options_.resume.c_str(), O_WRONLY | O_CLOEXEC);
    if (log_fd_ < 0 || ::ftruncate(log_fd_, static_cast<off_t>(keep)) != 0 || ::lseek(log_fd_, 0, SEEK_END) < 0)
      throw_data(options_.resume, std::string("cannot continue the log: ") + std::strerror(errno));
    if (!header_written_ && keep > 0 && ::ftruncate(log_fd_, 0) == 0) ::lseek(log_fd_, 0, SEEK_SET);
  } else if (!options_.log.empty()) {
    // Refused now if it exists; created with the first roll-out (a run that
    // fails before any leaves no empty log behind).
    if (::access(options_.log.c_str(), F_OK) == 0)
      throw_usage("the log " + options_.log + " exists: continue it with --resume " + options_.log +
                  ", or remove it first (a log is never overwritten)");
  }
}

void Rollouts::bind_outcome(std::vector<std::string> columns, const std::string& where) {
  for (const std::string& name : options_.required)
    if (std::find(columns.begin(), columns.end(), name) == columns.end())
      throw_usage("--success: the environment's outcome has no column '" + name + "'");
  if (!options_.log.empty())  // the log's own columns must stay distinct
    for (const std::string& c : columns)
      if (c == "rollout" || c == "error" || c == "reward" || c.starts_with("p."))
        throw_data(where, "its outcome column '" + c + "' has a name the log uses for its own columns");
  bound_ = target_.bind(columns);
  outcome_columns_ = std::move(columns);
}

Eigen::VectorXd Rollouts::targeted(const Eigen::VectorXd& outcome) const {
  Eigen::VectorXd v(static_cast<Eigen::Index>(bound_.size()));
  for (std::size_t i = 0; i < bound_.size(); ++i) v[static_cast<Eigen::Index>(i)] = outcome[bound_[i]];
  return v;
}

Rollouts::~Rollouts() {
  if (log_fd_ >= 0) ::close(log_fd_);
}

void Rollouts::write_header() {
  if (header_written_ || options_.log.empty()) return;
  if (log_fd_ < 0) {
    log_fd_ = ::open(options_.log.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (log_fd_ < 0 && errno == EEXIST)
      throw_usage("the log " + options_.log + " exists: continue it with --resume " + options_.log +
                  ", or remove it first (a log is never overwritten)");
    if (log_fd_ < 0) throw_data(options_.log, std::string("cannot create the log: ") + std::strerror(errno));
  }
  std::string text = "# kind=rollout-log\n";
  for (const auto& [k, v] : options_.metadata) text += "# " + k + "=" + v + "\n";
  text += "rollout";
  for (const auto& p : parameter_names_) text += ",p." + p;
  for (const auto& c : outcome_columns_) text += "," + c;
  text += ",error,reward\n";
  write_all(log_fd_, text, options_.log);
  sync_directory(options_.log);
  header_written_ = true;
}

Rollouts::Result Rollouts::roll_out(const Eigen::VectorXd& parameters, const std::function<Table()>& trajectory) {
  Result r;
  const auto p = parameters.size();
  if (replay_ < logged_.size()) {
    const Eigen::VectorXd& row = logged_[replay_];
    for (Eigen::Index i = 0; i < p; ++i)
      if (row[1 + i] != parameters[i])
        throw_data(options_.resume, "roll-out " + std::to_string(replay_ + 1) + " of the log was made with other parameters (p." +
                                        parameter_names_[static_cast<std::size_t>(i)] + " = " + format_number(row[1 + i]) +
                                        ", this run asks for " + format_number(parameters[i]) +
                                        "): the log is of another run or other options");
    r.outcome = row.segment(1 + p, static_cast<Eigen::Index>(outcome_columns_.size()));
    r.replayed = true;
    ++replay_;
  } else {
    Table table;
    try {
      table = trajectory();
    } catch (const Error& e) {  // the movement cannot be made (it overflows, ...): name the roll-out
      std::string where = "roll-out " + std::to_string(count_ + 1);
      if (!e.where().empty()) where.append(" (").append(e.where()).append(")");
      throw Error(where, e.message(), e.kind());
    }
    for (int attempt = 0;; ++attempt) {
      try {
        if (!environment_) environment_ = std::make_unique<Environment>(options_.environment, options_.timeout);
        r.outcome = environment_->roll_out(table, count_ + 1);
        break;
      } catch (const Error& e) {
        environment_.reset();  // stopped already; a new one for the next attempt
        if (attempt >= options_.restarts || e.kind() != ErrorKind::data) throw;
        if (options_.warn)
          options_.warn(std::string(e.what()) + "; roll-out " + std::to_string(count_ + 1) + " of the run: starting it again (restart " +
                        std::to_string(attempt + 1) + " of " + std::to_string(options_.restarts) + ")");
      }
    }
    if (outcome_columns_.empty()) {
      bind_outcome(environment_->columns(), "environment '" + options_.environment + "'");
    } else if (environment_->columns() != outcome_columns_) {
      throw_data("environment '" + options_.environment + "'", "its outcome columns differ from the log's");
    }
  }
  r.error = target_.error(r.outcome, bound_);
  r.reward = target_.reward(r.error);
  ++count_;
  if (!r.replayed && !options_.log.empty()) {
    write_header();
    std::string line = std::to_string(count_);
    for (Eigen::Index i = 0; i < p; ++i) line.append(",").append(format_number(parameters[i]));
    for (Eigen::Index i = 0; i < r.outcome.size(); ++i) line.append(",").append(format_number(r.outcome[i]));
    line.append(",").append(format_number(r.error)).append(",").append(format_number(r.reward)).append("\n");
    write_all(log_fd_, line, options_.log);
  }
  return r;
}

std::vector<Goal::Tolerance> Goal::parse_tolerances(std::string_view text, const Target& target) {
  std::vector<Tolerance> groups;
  for (const std::string& item : split_commas(text)) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos) throw_usage("--tolerance: '" + item + "' is not C[+C...]=T");
    Tolerance group;
    std::string_view names = std::string_view(item).substr(0, eq);
    for (std::size_t from = 0;;) {
      const std::size_t plus = names.find('+', from);
      const std::string name(names.substr(from, plus == std::string_view::npos ? std::string_view::npos : plus - from));
      int at = -1;
      for (std::size_t c = 0; c < target.columns.size(); ++c)
        if (target.columns[c] == name) at = static_cast<int>(c);
      if (at < 0) throw_usage("--tolerance: '" + name + "' is not a column of --target");
      group.columns.push_back(at);
      if (plus == std::string_view::npos) break;
      from = plus + 1;
    }
    const auto value = parse_number(std::string_view(item).substr(eq + 1));
    if (!value || !(*value > 0)) throw_usage("--tolerance: the tolerance of '" + std::string(names) + "' must be a positive number");
    group.tolerance = *value;
    groups.push_back(std::move(group));
  }
  if (groups.empty()) throw_usage("--tolerance names no columns");
  return groups;
}

bool Goal::reached(const Rollouts& rollouts, const Rollouts::Result& r) {
  if (success_.empty() && tolerances_.empty()) return r.error <= precision_;
  if (success_.empty()) {
    const Eigen::VectorXd measured = rollouts.targeted(r.outcome);
    const Target& target = rollouts.target();
    for (const Tolerance& group : tolerances_) {
      double sum = 0;
      for (int c : group.columns) sum += (measured[c] - target.values[c]) * (measured[c] - target.values[c]);
      if (!(std::sqrt(sum) <= group.tolerance)) return false;
    }
    return true;
  }
  if (column_ < 0) {
    const auto& cols = rollouts.outcome_columns();
    for (std::size_t i = 0; i < cols.size(); ++i)
      if (cols[i] == success_) column_ = static_cast<int>(i);
    if (column_ < 0) throw_usage("--success: the environment's outcome has no column '" + success_ + "'");
  }
  return r.outcome[column_] != 0;
}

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

}  // namespace dmptk
