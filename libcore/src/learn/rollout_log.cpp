#include "dmptk/learn/rollout_log.hpp"

#include "dmptk/core/checksum.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/core/table.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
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
  if (::fdatasync(fd) != 0)
    throw_data(path, std::string("cannot sync the log: ") + std::strerror(errno));
}

[[noreturn]] void exists(const std::string& path) {
  throw_usage("the log " + path + " exists: continue it with " +
              parameter("resume", "RolloutLog::resume") + " " + path +
              ", or remove it first (a log is never overwritten)");
}

}  // namespace

RolloutLog RolloutLog::create(std::string path, std::vector<std::string> parameter_names,
                              Metadata metadata, std::string section) {
  RolloutLog log;
  log.section_ = std::move(section);
  if (::access(path.c_str(), F_OK) == 0) exists(path);
  log.path_ = std::move(path);
  log.parameter_names_ = std::move(parameter_names);
  log.metadata_ = std::move(metadata);
  return log;
}

RolloutLog RolloutLog::resume(std::string path, std::vector<std::string> parameter_names,
                              Metadata metadata, std::string section) {
  RolloutLog log;
  log.section_ = std::move(section);
  log.path_ = std::move(path);
  log.parameter_names_ = std::move(parameter_names);
  log.metadata_ = std::move(metadata);
  const std::string& name = log.path_;
  std::ifstream in(name, std::ios::binary);
  if (!in) throw_data(name, std::string("cannot open the log to resume: ") + std::strerror(errno));
  std::stringstream text;
  text << in.rdbuf();
  std::string all = text.str();
  // Only complete lines count; a last line cut short by a kill is dropped (and cut off the file).
  const std::size_t end = all.rfind('\n');
  std::size_t keep = end == std::string::npos ? 0 : end + 1;
  all.resize(keep);
  std::vector<std::string> lines;
  std::istringstream ls(all);
  for (std::string line; std::getline(ls, line);) lines.push_back(line);
  // What a text table may not hold, said as the table readers say it (not "its columns differ").
  if (!lines.empty() && lines[0].starts_with("\xEF\xBB\xBF"))
    throw_data(name + ":1", "UTF-8 byte-order mark at the start of the input; remove it");
  for (std::size_t i = 0; i < lines.size(); ++i)
    if (!lines[i].empty() && lines[i].back() == '\r')
      throw_data(name + ":" + std::to_string(i + 1),
                 "CRLF line end (carriage return before newline); convert the file with dos2unix");
  std::size_t at = 0, stop = lines.size(), section_offset = 0;
  if (!log.section_.empty()) {  // only the lines of this run's section, if it has one yet
    const std::string marker = "# section=" + log.section_;
    for (; at < lines.size() && lines[at] != marker; ++at) section_offset += lines[at].size() + 1;
    if (at < lines.size()) ++at;
    for (stop = at; stop < lines.size() && !lines[stop].starts_with("# section="); ++stop) {}
    log.sealed_ = stop < lines.size();
  }
  long number = 0;
  while (at < stop && !lines[at].empty() && lines[at][0] == '#') ++at;
  if (at < stop) {
    const std::vector<std::string> header = split_commas(lines[at]);
    const std::size_t p = log.parameter_names_.size();
    const std::size_t h = header.size();
    log.repeat_columns_ = h >= p + 7 && header[h - 4] == "repeat" &&
                          header[h - 3] == "mean_error" && header[h - 2] == "spread";
    const std::size_t own = log.repeat_columns_ ? 6 : 3;  // error, reward[, repeat...], check
    bool ok = h >= p + 1 + own && header[0] == "rollout" && header[h - own] == "error" &&
              header[h - own + 1] == "reward" && header.back() == "check";
    for (std::size_t i = 0; ok && i < p; ++i) ok = header[1 + i] == "p." + log.parameter_names_[i];
    if (!ok)
      throw_data(name + ":" + std::to_string(at + 1),
                 "not the log of this kind of run (its columns differ)");
    log.outcome_columns_.assign(header.begin() + static_cast<long>(1 + p),
                                header.end() - static_cast<long>(own));
    log.header_written_ = true;
    for (std::size_t r = at + 1; r < stop; ++r) {
      // Every complete line after the header is a row as append() wrote it: its last field
      // is the CRC of the text before it, so that no damage to it goes unnoticed.
      const std::string where = name + ":" + std::to_string(r + 1);
      const std::string& line = lines[r];
      if (line.find_first_not_of(" \t") == std::string::npos)
        throw_data(where, "a blank line inside the log (the log is damaged)");
      const std::size_t comma = line.rfind(',');
      if (comma == std::string::npos ||
          line.substr(comma + 1) != std::to_string(cksum(std::string_view(line).substr(0, comma))))
        throw_data(where, "the row is damaged (its text does not give its check)");
      const std::vector<std::string> fields = split_commas(line);
      if (fields.size() != header.size())
        throw_data(where, "the row does not have the header's columns");
      Eigen::VectorXd row(static_cast<Eigen::Index>(fields.size()));
      for (std::size_t i = 0; i < fields.size(); ++i)
        if (!read_number(fields[i].data(), fields[i].data() + fields[i].size(),
                         row[static_cast<Eigen::Index>(i)]))
          throw_data(where, "'" + fields[i] + "' is not a number");
      if (row[0] != static_cast<double>(++number))
        throw_data(where, "the roll-outs are not numbered 1, 2, ...");
      log.logged_.push_back(row);
    }
  }
  // A section begun but cut before its header (a kill): begun again.
  if (!log.header_written_ && !log.section_.empty() && !log.sealed_) keep = section_offset;
  log.fd_ = ::open(name.c_str(), O_WRONLY | O_CLOEXEC);
  if (log.fd_ < 0 || ::ftruncate(log.fd_, static_cast<off_t>(keep)) != 0 ||
      ::lseek(log.fd_, 0, SEEK_END) < 0)
    throw_data(name, std::string("cannot continue the log: ") + std::strerror(errno));
  if (!log.header_written_ && keep > 0 && log.section_.empty() && ::ftruncate(log.fd_, 0) == 0)
    ::lseek(log.fd_, 0, SEEK_SET);
  return log;
}

RolloutLog::RolloutLog(RolloutLog&& other) noexcept
    : path_(std::move(other.path_)),
      parameter_names_(std::move(other.parameter_names_)),
      outcome_columns_(std::move(other.outcome_columns_)),
      metadata_(std::move(other.metadata_)),
      logged_(std::move(other.logged_)),
      replayed_(other.replayed_),
      fd_(std::exchange(other.fd_, -1)),
      header_written_(other.header_written_),
      sealed_(other.sealed_),
      repeat_columns_(other.repeat_columns_) {
  section_ = std::move(other.section_);
  other.path_.clear();
}

RolloutLog& RolloutLog::operator=(RolloutLog&& other) noexcept {
  if (this != &other) {
    if (fd_ >= 0) ::close(fd_);
    path_ = std::move(other.path_);
    other.path_.clear();
    parameter_names_ = std::move(other.parameter_names_);
    outcome_columns_ = std::move(other.outcome_columns_);
    metadata_ = std::move(other.metadata_);
    logged_ = std::move(other.logged_);
    replayed_ = other.replayed_;
    fd_ = std::exchange(other.fd_, -1);
    header_written_ = other.header_written_;
    section_ = std::move(other.section_);
    sealed_ = other.sealed_;
    repeat_columns_ = other.repeat_columns_;
  }
  return *this;
}

RolloutLog::~RolloutLog() {
  if (fd_ >= 0) ::close(fd_);
}

void RolloutLog::check_columns(const std::vector<std::string>& columns, const std::string& where,
                               bool repeats) const {
  if (!enabled()) return;
  for (const std::string& c : columns)  // the log's own columns must stay distinct
    if (c == "rollout" || c == "error" || c == "reward" || c == "check" || c.starts_with("p.") ||
        (repeats && (c == "repeat" || c == "mean_error" || c == "spread")))
      throw_data(where,
                 "its outcome column '" + c + "' has a name the log uses for its own columns");
}

void RolloutLog::check_repeats(bool repeats, std::size_t row) const {
  if (repeats != repeat_columns_)
    throw_data(path_, "roll-out " + std::to_string(row) + " of the log was made " +
                          (repeat_columns_ ? "with" : "without") +
                          " repeated executions, this run " + (repeats ? "repeats" : "does not") +
                          ": the log is of another run or other options");
}

std::optional<Eigen::VectorXd> RolloutLog::replay(const Eigen::VectorXd& parameters, long repeat) {
  if (replayed_ >= logged_.size()) return std::nullopt;
  const Eigen::VectorXd& row = logged_[replayed_];
  const auto p = parameters.size();
  check_repeats(repeat > 0, replayed_ + 1);
  if (repeat > 0 && row[row.size() - 4] != static_cast<double>(repeat))
    throw_data(path_, "roll-out " + std::to_string(replayed_ + 1) + " of the log is execution " +
                          format_number(row[row.size() - 4]) + " of its movement, this run's " +
                          std::to_string(repeat) + ": the log is of other --repeats");
  for (Eigen::Index i = 0; i < p; ++i)
    if (row[1 + i] != parameters[i])
      throw_data(path_, "roll-out " + std::to_string(replayed_ + 1) +
                            " of the log was made with other parameters (p." +
                            parameter_names_[static_cast<std::size_t>(i)] + " = " +
                            format_number(row[1 + i]) + ", this run asks for " +
                            format_number(parameters[i]) +
                            "): the log is of another run or other options");
  ++replayed_;
  return Eigen::VectorXd(row.segment(1 + p, row.size() - (repeat_columns_ ? 7 : 4) - p));
}

void RolloutLog::write_header(const std::vector<std::string>& outcome_columns) {
  if (fd_ < 0) {
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
    if (fd_ < 0 && errno == EEXIST) exists(path_);
    if (fd_ < 0) throw_data(path_, std::string("cannot create the log: ") + std::strerror(errno));
  }
  std::string text = section_.empty() ? "" : "# section=" + section_ + "\n";
  text += "# kind=rollout-log\n";
  for (const auto& [k, v] : metadata_) text += "# " + k + "=" + v + "\n";
  text += "rollout";
  for (const auto& p : parameter_names_) text += ",p." + p;
  for (const auto& c : outcome_columns) text += "," + c;
  text +=
      repeat_columns_ ? ",error,reward,repeat,mean_error,spread,check\n" : ",error,reward,check\n";
  write_all(fd_, text, path_);
  sync_directory(path_);
  header_written_ = true;
}

void RolloutLog::append(long number, const Eigen::VectorXd& parameters,
                        const std::vector<std::string>& outcome_columns,
                        const Eigen::VectorXd& outcome, double error, double reward,
                        std::optional<Repeat> repeat) {
  if (!enabled()) return;
  if (sealed_)
    throw_data(path_, "its section " + section_ +
                          " is followed by another, so it cannot grow: the log is of another run");
  if (!header_written_) {
    repeat_columns_ = repeat.has_value();
    write_header(outcome_columns);
  }
  check_repeats(repeat.has_value(), static_cast<std::size_t>(number));
  std::string line = std::to_string(number);
  for (Eigen::Index i = 0; i < parameters.size(); ++i)
    line.append(",").append(format_number(parameters[i]));
  for (Eigen::Index i = 0; i < outcome.size(); ++i)
    line.append(",").append(format_number(outcome[i]));
  line.append(",").append(format_number(error)).append(",").append(format_number(reward));
  if (repeat)
    line.append(",")
        .append(std::to_string(repeat->index))
        .append(",")
        .append(format_number(repeat->mean_error))
        .append(",")
        .append(format_number(repeat->spread));
  const std::uint32_t check = cksum(line);  // of the text before it
  line.append(",").append(std::to_string(check)).append("\n");
  write_all(fd_, line, path_);
}

}  // namespace dmptk
