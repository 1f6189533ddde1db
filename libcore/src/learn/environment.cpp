#include "dmptk/learn/environment.hpp"

#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/core/table_io.hpp"

#include <fcntl.h>
#include <poll.h>
#include <pthread.h>
#include <signal.h>
#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <condition_variable>
#include <csignal>
#include <cstring>
#include <mutex>
#include <thread>

namespace dmptk {

namespace {
std::string errno_text() { return std::strerror(errno); }

// The process groups of the environments running now, for the signal handler (the one
// global state of the library): 0 is a free slot.
// Lock-free atomics: safe in the handler, and for the threads of an EnvironmentPool.
constexpr int max_groups = 2 * EnvironmentPool::max_jobs;
std::atomic<pid_t> running_groups[max_groups];
static_assert(std::atomic<pid_t>::is_always_lock_free);
constexpr int stopping_signals[] = {SIGTERM, SIGINT, SIGHUP, SIGQUIT, SIGPIPE};

void register_group(pid_t group) {
  for (auto& slot : running_groups)
    if (pid_t free = 0; slot.compare_exchange_strong(free, group)) return;
}

void unregister_group(pid_t group) {
  for (auto& slot : running_groups)
    if (pid_t mine = group; slot.compare_exchange_strong(mine, 0)) return;
}

// Installed with SA_RESETHAND: the signal's action is the default again, and the signal,
// raised again, is delivered when the handler returns.
extern "C" void stop_environments_and_die(int signal) {
  for (const auto& slot : running_groups)
    if (const pid_t group = slot.load(); group > 0) ::kill(-group, SIGKILL);
  ::raise(signal);
}

// The learner gives each table its roll-out's number as `rollout` metadata.
void check_movement(const Table& trajectory, long number) {
  if (trajectory.meta("rollout"))
    throw_data("roll-out " + std::to_string(number),
               "the movement has a task parameter 'rollout', the metadata key the roll-out "
               "protocol gives the roll-out's number");
}
}  // namespace

Environment::Environment(std::string command, double timeout)
    : command_(std::move(command)), timeout_(timeout) {
  if (command_.empty()) throw_usage("the environment command is empty");
  if (!(timeout > 0)) throw_usage("the environment timeout must be positive");
  // Standard input through a socket, so that writing to an environment that
  // has exited gives EPIPE (MSG_NOSIGNAL) instead of killing us with SIGPIPE.
  int in_pair[2], out_pipe[2];
  if (::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, in_pair) != 0)
    throw_data("", "cannot create the environment's input: " + errno_text());
  if (::pipe2(out_pipe, O_CLOEXEC) != 0) {
    ::close(in_pair[0]);
    ::close(in_pair[1]);
    throw_data("", "cannot create the environment's output: " + errno_text());
  }
  ::shutdown(in_pair[1], SHUT_WR);  // the child only reads its end
  // The stopping signals wait until the child's group is registered for the handler.
  sigset_t stopping, before;
  sigemptyset(&stopping);
  for (const int signal : stopping_signals) sigaddset(&stopping, signal);
  ::pthread_sigmask(SIG_BLOCK, &stopping, &before);
  const pid_t pid = ::fork();
  if (pid < 0) {
    const std::string why = errno_text();
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    throw_data("", "cannot start the environment: " + why);
  }
  if (pid == 0) {
    ::setpgid(0, 0);  // its own process group: stopping it stops a pipeline's every process
    for (const int signal : stopping_signals) {  // our handler is not the child's
      struct sigaction action {};
      if (::sigaction(signal, nullptr, &action) == 0 &&
          action.sa_handler == stop_environments_and_die)
        ::signal(signal, SIG_DFL);
    }
    ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
    ::dup2(in_pair[1], STDIN_FILENO);
    ::dup2(out_pipe[1], STDOUT_FILENO);
    ::execl("/bin/sh", "sh", "-c", command_.c_str(), static_cast<char*>(nullptr));
    ::_exit(127);
  }
  pid_ = pid;
  ::setpgid(pid, pid);  // (also here: whichever runs first)
  register_group(pid);
  ::pthread_sigmask(SIG_SETMASK, &before, nullptr);
  ::close(in_pair[1]);
  ::close(out_pipe[1]);
  to_ = in_pair[0];
  ::shutdown(to_, SHUT_RD);
  from_ = out_pipe[0];
}

Environment::~Environment() { stop(); }

void Environment::stop() {
  if (to_ >= 0) ::close(to_);  // end of input: an environment ends its outcome table and exits
  to_ = -1;
  if (pid_ > 0) {
    int status = 0;
    bool done = false;
    for (int i = 0; i < 100 && !done; ++i) {  // up to 1 s
      done = ::waitpid(pid_, &status, WNOHANG) == pid_;
      if (!done) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    ::kill(-pid_, SIGKILL);  // the group: children of a script or pipeline too
    if (!done) ::waitpid(pid_, &status, 0);
    unregister_group(pid_);
    pid_ = -1;
  }
  if (from_ >= 0) ::close(from_);
  from_ = -1;
}

void Environment::fail(const std::string& what, const std::string& note) {
  stop();
  std::string shown = what;  // its answer may hold control bytes, even NUL
  for (char& c : shown)
    if (static_cast<unsigned char>(c) < 0x20 || c == 0x7f) c = '?';
  throw_data("environment '" + command_ + "'",
             shown + note + " (roll-out " + std::to_string(number_) + ")");
}

void Environment::too_late() {
  fail("no answer within " + format_number(timeout_) + " s",
       " (" + parameter("env-timeout", "the environment's timeout") + ")");
}

namespace {
// Milliseconds to the deadline for poll(), at least 1 while it is ahead; 0 once passed.
int left_ms(std::chrono::steady_clock::time_point deadline) {
  const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(
      deadline - std::chrono::steady_clock::now());
  if (left.count() <= 0) return 0;
  return static_cast<int>(std::min<long long>(left.count() + 1, 1 << 30));
}
}  // namespace

void Environment::send(const std::string& data) {
  for (std::size_t sent = 0; sent < data.size();) {
    const ssize_t n =
        ::send(to_, data.data() + sent, data.size() - sent, MSG_NOSIGNAL | MSG_DONTWAIT);
    if (n >= 0) {
      sent += static_cast<std::size_t>(n);
      continue;
    }
    if (errno == EINTR) continue;
    if (errno != EAGAIN && errno != EWOULDBLOCK)
      fail(ended("cannot send the trajectory: " + errno_text()));
    // It does not read as fast as we write: wait until it does, or the roll-out's time is up.
    const int ms = left_ms(deadline_);
    if (ms == 0) too_late();
    pollfd p{to_, POLLOUT, 0};
    if (::poll(&p, 1, ms) < 0 && errno != EINTR) fail("cannot wait for it: " + errno_text());
  }
}

std::string Environment::next_line() {
  for (;;) {
    const std::size_t newline = buffer_.find('\n');
    if (newline != std::string::npos) {
      std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      return line;
    }
    const int ms = left_ms(deadline_);
    if (ms == 0) too_late();
    pollfd p{from_, POLLIN, 0};
    const int ready = ::poll(&p, 1, ms);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) fail("cannot wait for its answer: " + errno_text());
    if (ready == 0) continue;
    char chunk[4096];
    const ssize_t got = ::read(from_, chunk, sizeof chunk);
    if (got < 0 && errno == EINTR) continue;
    if (got <= 0) fail(ended("it closed its output"));
    buffer_.append(chunk, static_cast<std::size_t>(got));
    if (buffer_.size() > (1u << 24)) fail("its answer is a line of more than 16 MiB");
  }
}

std::string Environment::ended(const std::string& otherwise) {
  // It has exited, or is about to: wait a little for its status (it may also
  // have closed its output and gone on running; then stop() kills it).
  int status = 0;
  for (int i = 0; i < 100; ++i) {
    if (::waitpid(pid_, &status, WNOHANG) == pid_) {
      ::kill(-pid_, SIGKILL);
      unregister_group(pid_);
      pid_ = -1;
      std::string how = otherwise;
      if (WIFEXITED(status))
        how = "it exited with status " + std::to_string(WEXITSTATUS(status));
      else if (WIFSIGNALED(status))
        how = "it was killed by signal " + std::to_string(WTERMSIG(status));
      return how + " after " + std::to_string(count_) + " roll-outs";
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return otherwise + " after " + std::to_string(count_) + " roll-outs";
}

bool Environment::output_waiting() {
  if (!buffer_.empty()) return true;  // read with its last answer, after the row
  pollfd p{from_, POLLIN, 0};
  int ready;
  do ready = ::poll(&p, 1, 0);
  while (ready < 0 && errno == EINTR);
  if (ready <= 0 || !(p.revents & POLLIN)) return false;
  char chunk[4096];
  ssize_t got;
  do got = ::read(from_, chunk, sizeof chunk);
  while (got < 0 && errno == EINTR);
  if (got <= 0) return false;  // closed (or unreadable): the roll-out says so
  buffer_.append(chunk, static_cast<std::size_t>(got));
  return true;
}

Eigen::VectorXd Environment::roll_out(const Table& trajectory, long number) {
  number_ = number > 0 ? number : count_ + 1;
  if (pid_ < 0 && to_ < 0) fail("it has been stopped");
  // Nothing may come before the table: an answer now belongs to no roll-out it is sent. (Before
  // its first table an environment may have written comment lines and its header, not a row.)
  if (output_waiting()) {
    if (count_ > 0) fail("it answered more than once for roll-out " + std::to_string(previous_));
    for (std::size_t newline; (newline = buffer_.find('\n')) != std::string::npos;) {
      const std::string line = buffer_.substr(0, newline);
      buffer_.erase(0, newline + 1);
      bool row = false;
      try {
        row = parser_.line(line);
      } catch (const Error& e) {
        fail(e.message());
      }
      if (row) fail("it answered before reading its input");
    }
  }
  check_movement(trajectory, number_);
  Table sent = trajectory;
  sent.metadata.emplace_back("rollout", std::to_string(number_));
  Output text = Output::to_string();
  write_table(text, sent);
  text.commit();  // (drains the buffer into the string)
  // The timeout bounds the whole roll-out: a slow reader, comment or blank lines without
  // end, a row that never comes. (Beyond ten years it is no timeout: the clock's range ends
  // near 292 years.)
  deadline_ = std::chrono::steady_clock::now() +
              std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                  std::chrono::duration<double>(std::min(timeout_, 3.2e8)));
  send(text.str());
  try {
    while (!parser_.line(next_line())) {}
  } catch (const Error& e) {
    if (!e.where().empty()) throw;  // from fail(): already complete
    fail(e.message());
  }
  if (echo_ == -2) {
    const auto& columns = parser_.columns();
    const auto at = std::find(columns.begin(), columns.end(), "echo.rollout");
    echo_ = at == columns.end() ? -1 : static_cast<Eigen::Index>(at - columns.begin());
  }
  if (echo_ >= 0 && parser_.row()[echo_] != static_cast<double>(number_))
    fail("its answer is for roll-out " + format_number(parser_.row()[echo_]) + ", not " +
         std::to_string(number_));
  ++count_;
  previous_ = number_;
  return parser_.row();
}

bool OutcomeParser::line(std::string_view line) {
  const auto quote = [&] { return std::string(line.substr(0, 80)); };
  if (line.empty() || (columns_.empty() && line[0] == '#'))
    return false;  // blank lines, and the header's comments
  if (columns_.empty()) {
    std::vector<std::string> names;
    for (std::size_t start = 0;;) {
      const std::size_t comma = line.find(',', start);
      names.emplace_back(line.substr(
          start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    for (std::size_t i = 0; i < names.size(); ++i) {
      if (!valid_name(names[i]))
        throw Error("", "its first line is not an outcome table's header: '" + quote() + "'");
      for (std::size_t j = 0; j < i; ++j)
        if (names[j] == names[i])
          throw Error("", "its header names column '" + names[i] + "' twice");
    }
    columns_ = std::move(names);
    row_.resize(static_cast<Eigen::Index>(columns_.size()));
    return false;
  }
  std::size_t start = 0;
  for (Eigen::Index i = 0; i < row_.size(); ++i) {
    const std::size_t comma = line.find(',', start);
    if ((comma == std::string_view::npos) != (i + 1 == row_.size()))
      throw Error("", "its answer '" + quote() + "' does not have the " +
                          std::to_string(row_.size()) + " values of its header");
    const std::string_view field = line.substr(
        start, comma == std::string_view::npos ? std::string_view::npos : comma - start);
    double v;
    if (!read_number(field.data(), field.data() + field.size(), v))
      throw Error("", "its answer '" + quote() + "' is not an outcome row (column " +
                          columns_[static_cast<std::size_t>(i)] + ")");
    row_[i] = v;
    start = comma + 1;
  }
  return true;
}

void stop_environments_on_signals() {
  for (const int signal : stopping_signals) {
    struct sigaction action {};
    if (::sigaction(signal, nullptr, &action) != 0 || action.sa_handler == SIG_IGN) continue;
    action = {};
    action.sa_handler = stop_environments_and_die;
    sigemptyset(&action.sa_mask);
    for (const int other : stopping_signals) sigaddset(&action.sa_mask, other);
    action.sa_flags = SA_RESETHAND;
    ::sigaction(signal, &action, nullptr);
  }
}

EnvironmentEvaluation::EnvironmentEvaluation(Options options) : options_(std::move(options)) {}

Eigen::VectorXd EnvironmentEvaluation::evaluate(const Movement& movement) {
  return roll_out(movement.trajectory(), movement.number);
}

Eigen::VectorXd EnvironmentEvaluation::roll_out(const Table& table, long number) {
  check_movement(table, number);  // (not a failure of the environment: no restart)
  for (int attempt = 0;; ++attempt) {
    try {
      if (!environment_)
        environment_ = std::make_unique<Environment>(options_.command, options_.timeout);
      return environment_->roll_out(table, number);
    } catch (const Error& e) {
      environment_.reset();  // stopped already; a new one for the next attempt
      if (attempt >= options_.restarts || e.kind() != ErrorKind::data) throw;
      if (options_.warn)
        options_.warn(compose(e.where(), e.message()) + "; roll-out " + std::to_string(number) +
                      " of the run: starting it again (restart " + std::to_string(attempt + 1) +
                      " of " + std::to_string(options_.restarts) + ")");
    }
  }
}

const std::vector<std::string>& EnvironmentEvaluation::outcome_columns() const {
  return environment_ ? environment_->columns() : none_;
}

EnvironmentPool::EnvironmentPool(const EnvironmentEvaluation::Options& options, int jobs) {
  if (jobs < 1 || jobs > max_jobs)
    throw_usage(parameter("jobs", "the number of environments") + " must be from 1 to " +
                std::to_string(max_jobs));
  for (int i = 0; i < jobs; ++i)
    copies_.push_back(std::make_unique<EnvironmentEvaluation>(options));
  warn_ = options.warn;
}

void EnvironmentPool::check_columns(const std::vector<std::string>& columns, std::size_t copy,
                                    long number) {
  if (columns_.empty()) {
    columns_ = columns;
  } else if (columns != columns_) {
    throw_data(name(), "copy " + std::to_string(copy + 1) +
                           " answers with other outcome columns than the first answer (roll-out " +
                           std::to_string(number) + ")");
  }
}

Eigen::VectorXd EnvironmentPool::evaluate(const Movement& movement) {
  Eigen::VectorXd outcome = copies_.front()->evaluate(movement);
  check_columns(copies_.front()->outcome_columns(), 0, movement.number);
  return outcome;
}

void EnvironmentPool::evaluate_batch(const std::vector<Movement>& movements, const Take& take) {
  if (copies_.size() == 1 || movements.size() <= 1)
    return Evaluation::evaluate_batch(movements, take);
  // The trajectories are made in order in this thread (the learner integrates them), while the
  // copies already roll out those made: copy k starts as soon as table k exists, not after the
  // whole batch's. One that cannot be made is the error once take() has had those before it.
  const std::size_t n = movements.size();
  struct Done {
    Eigen::VectorXd outcome;
    std::vector<std::string> columns;
    std::size_t copy = 0;
    std::exception_ptr error;
    bool finished = false;
  };
  std::vector<Table> tables(n);
  std::vector<Done> done(n);
  std::mutex mutex;
  std::condition_variable finished, made_one;
  // Roll-outs are handed out in order; after a failure, or once take() wants no more, none is
  // begun (those begun are finished). `made` tables exist; `last` is how many there will be.
  std::size_t next = 0, made = 0, last = n;
  bool stop = false;
  const auto work = [&](std::size_t copy) {
    for (;;) {
      std::size_t i;
      {
        std::unique_lock lock(mutex);
        made_one.wait(lock, [&] { return stop || next >= last || next < made; });
        if (stop || next >= last) return;
        i = next++;
      }
      Done d;
      d.copy = copy;
      try {
        d.outcome = copies_[copy]->roll_out(tables[i], movements[i].number);
        d.columns = copies_[copy]->outcome_columns();
      } catch (...) {
        d.error = std::current_exception();
      }
      {
        const std::lock_guard lock(mutex);
        stop = stop || d.error;
        d.finished = true;
        done[i] = std::move(d);
      }
      finished.notify_all();
    }
  };
  std::vector<std::jthread> threads;
  const auto halt = [&] {
    {
      const std::lock_guard lock(mutex);
      stop = true;
    }
    made_one.notify_all();
    threads.clear();  // (joined)
  };
  std::exception_ptr table_error;
  try {
    for (std::size_t copy = 0; copy < std::min(copies_.size(), n); ++copy)
      threads.emplace_back(work, copy);
    for (std::size_t i = 0; i < n; ++i) {
      Table table;
      try {
        table = movements[i].trajectory();
      } catch (...) {
        table_error = std::current_exception();
        {
          const std::lock_guard lock(mutex);
          last = i;
        }
        made_one.notify_all();
        break;
      }
      {
        const std::lock_guard lock(mutex);
        if (stop) break;  // a copy failed: its error is taken below, in order
        tables[i] = std::move(table);
        made = i + 1;
      }
      made_one.notify_all();
    }
    const std::size_t count = table_error ? last : n;
    for (std::size_t i = 0; i < count; ++i) {
      Done d;
      {
        std::unique_lock lock(mutex);
        finished.wait(lock, [&] { return done[i].finished; });
        d = std::move(done[i]);
      }
      if (d.error) std::rethrow_exception(d.error);
      check_columns(d.columns, d.copy, movements[i].number);
      if (!take(std::move(d.outcome))) {
        halt();
        // Those begun beside it ran to their end; they are not the run's, so that its result
        // and log are those of --jobs 1 (roll-outs are assigned to numbers, not to copies).
        if (const std::size_t extra = next - (i + 1); extra > 0 && warn_) {
          std::string which = std::to_string(movements[i + 1].number);
          if (extra > 1) which += "-" + std::to_string(movements[next - 1].number);
          warn_(std::string(extra > 1 ? "roll-outs " : "roll-out ") + which +
                ", begun beside roll-out " + std::to_string(movements[i].number) +
                " that ended the run, ran but " + (extra > 1 ? "are" : "is") +
                " neither counted nor logged (the result is that of --jobs 1)");
        }
        return;
      }
    }
  } catch (...) {
    halt();
    throw;
  }
  halt();
  if (table_error) std::rethrow_exception(table_error);
}

}  // namespace dmptk
