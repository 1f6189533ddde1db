#include "common/learner.hpp"

#include "common/cli.hpp"
#include "dmptk/core/io.hpp"

#include <unistd.h>

#include <cmath>
#include <cstdio>

namespace dmptk::cli {

namespace {
enum RolloutCode {
  weights_code = 1200,
  reward_code,
  env_timeout_code,
  env_restart_code,
  jobs_code,
  log_code,
  resume_code,
  log_section_code,
  repeats_code
};
}  // namespace

const char* const rollout_options_help =
    R"(  -t, --target C=V[,...]   target values of outcome columns, e.g. x=2.5,y=0.25
      --weights C=W[,...]  weights of the target's columns in the error (default 1)
      --reward SHAPE       exp (default, r = exp(-error) as in the paper) or
                           inverse (r = 1/(1+error))
  -e, --env CMD            the environment, run once as /bin/sh -c CMD
      --env-timeout S      seconds a roll-out's answer may take (default 60)
      --env-restart N      when the environment fails during a roll-out, start
                           it again and repeat the roll-out, up to N times in a
                           row (default 0)
  -j, --jobs N             run N copies of the environment and make independent
                           roll-outs (fd's probes, a CMA-ES generation, a PoWER
                           batch) at once; the result is that of --jobs 1
                           (default 1)
      --repeats N          execute each movement N times, each a roll-out of its
                           own (its own number and noise; --jobs may make them
                           at once), and learn from the mean outcome; the log
                           adds the columns repeat, mean_error and spread (the
                           mean's standard error); the budget counts every
                           execution (default 1)
      --log FILE           append every roll-out to FILE as it completes (never
                           overwrites an existing FILE)
      --resume FILE        continue the run logged in FILE: its roll-outs are
                           not repeated, new ones are appended to it
      --log-section NAME   the log holds the runs of several stages (dmp-learn):
                           this run's is section NAME, begun at its end
                           with --resume when it is not there yet
)";

std::vector<option> with_rollout_options(std::vector<option> o) {
  for (const option& m :
       std::initializer_list<option>{{"target", required_argument, nullptr, 't'},
                                     {"weights", required_argument, nullptr, weights_code},
                                     {"reward", required_argument, nullptr, reward_code},
                                     {"env", required_argument, nullptr, 'e'},
                                     {"env-timeout", required_argument, nullptr, env_timeout_code},
                                     {"env-restart", required_argument, nullptr, env_restart_code},
                                     {"jobs", required_argument, nullptr, 'j'},
                                     {"repeats", required_argument, nullptr, repeats_code},
                                     {"log", required_argument, nullptr, log_code},
                                     {"resume", required_argument, nullptr, resume_code},
                                     {"log-section", required_argument, nullptr, log_section_code}})
    o.push_back(m);
  return o;
}

bool RolloutOptions::handle(int code, const char* value) {
  switch (code) {
    case 't': target_text = value; return true;
    case weights_code:
      weights_text = value;
      if (weights_text.empty()) throw_usage("--weights names no columns");
      return true;
    case reward_code:
      reward = static_cast<Target::Reward>(parse_choice("--reward", value, {"exp", "inverse"}));
      return true;
    case 'e': environment.command = value; return true;
    case env_timeout_code:
      environment.timeout = parse_positive("--env-timeout", value);
      return true;
    case env_restart_code:
      environment.restarts = parse_int("--env-restart", value, 0, 1000000);
      return true;
    case 'j': jobs = parse_int("--jobs", value, 1, EnvironmentPool::max_jobs); return true;
    case repeats_code: repeats = parse_int("--repeats", value, 1, 1000000); return true;
    case log_code: log = output_path(value, "--log"); return true;
    case resume_code: resume = output_path(value, "--resume"); return true;
    case log_section_code:
      if (!valid_name(value))
        throw_usage("--log-section: '" + std::string(value) + "' is not a name");
      log_section = value;
      return true;
    default: return false;
  }
}

Target RolloutOptions::target() const {
  if (target_text.empty()) throw_usage("--target is required");
  if (environment.command.empty()) throw_usage("--env CMD is required");
  if (!log_section.empty() && log.empty() && resume.empty())
    throw_usage("--log-section needs --log FILE or --resume FILE");
  Target t = Target::from(parse_assignments("--target", target_text));
  if (!weights_text.empty()) t.weigh(parse_assignments("--weights", weights_text));
  t.reward_shape = reward;
  return t;
}

std::vector<Goal::Tolerance> parse_tolerances(std::string_view text, const Target& target) {
  std::vector<Goal::Tolerance> groups;
  for (const std::string& item : split_commas(text)) {
    const std::size_t eq = item.find('=');
    if (eq == std::string::npos)
      throw_usage(parameter("tolerance", "the tolerance") + ": '" + item + "' is not C[+C...]=T");
    std::vector<std::string> names;
    const std::string_view joined = std::string_view(item).substr(0, eq);
    for (std::size_t from = 0;;) {
      const std::size_t plus = joined.find('+', from);
      names.emplace_back(joined.substr(
          from, plus == std::string_view::npos ? std::string_view::npos : plus - from));
      if (plus == std::string_view::npos) break;
      from = plus + 1;
    }
    const auto value = parse_number(std::string_view(item).substr(eq + 1));
    groups.push_back(Goal::tolerance_group(names, value ? *value : std::nan(""), target));
  }
  if (groups.empty()) throw_usage(parameter("tolerance", "the tolerance") + " names no columns");
  return groups;
}

bool LearnerOptions::handle(int code, const char* value) {
  if (rollout.handle(code, value)) return true;
  switch (code) {
    case precision_code: precision = parse_positive("--precision", value); return true;
    case success_code:
      if (!valid_name(value))
        throw_usage("--success: '" + std::string(value) + "' is not a column name");
      success = value;
      return true;
    case max_rollouts_code:
      max_rollouts = parse_int("--max-rollouts", value, 1, 1000000000);
      return true;
    case dt_code: dt = parse_positive("--dt", value); return true;
    case 'o': output = output_path(value); return true;
    case binary_code: format = TableFormat::binary; return true;
    case 'q': quiet = true; return true;
    default: return false;
  }
}

void LearnerOptions::check_output() const {
  if (output != "-" && (same_file(output, rollout.log) || same_file(output, rollout.resume)))
    throw_usage("-o and the log name the same file");
}

RolloutLog open_log(const LearnerOptions& o, const std::vector<std::string>& parameter_names,
                    RolloutLog::Metadata metadata) {
  const RolloutOptions& r = o.rollout;
  if (!r.log_section.empty() && r.log.empty() && r.resume.empty())
    throw_usage(parameter("log-section", "the log section") + " needs " +
                parameter("log", "a log") + " FILE or " + parameter("resume", "a resumed log") +
                " FILE");
  if (r.repeats > 1) metadata.emplace_back("repeats", std::to_string(r.repeats));
  if (!r.resume.empty()) {
    if (!r.log.empty() && !same_file(r.log, r.resume))
      throw_usage(parameter("resume", "the resumed log") + " FILE continues the log FILE; give " +
                  "no other " + parameter("log", "log"));
    return RolloutLog::resume(r.resume, parameter_names, std::move(metadata), r.log_section);
  }
  if (!r.log.empty())
    return RolloutLog::create(r.log, parameter_names, std::move(metadata), r.log_section);
  return {};
}

Search::Options search_options(const LearnerOptions& o) {
  Search::Options search;
  search.max_rollouts = o.max_rollouts;
  search.stall = o.stall;
  search.stall_fraction = o.stall_fraction;
  search.repeats = o.rollout.repeats;
  search.dt = o.dt;
  if (!o.success.empty()) search.required.push_back(o.success);
  return search;
}

Run::Run(const LearnerOptions& o, Target target, Goal goal,
         std::vector<std::string> parameter_names, RolloutLog::Metadata metadata) {
  RolloutLog log = open_log(o, parameter_names, std::move(metadata));
  EnvironmentEvaluation::Options environment = o.rollout.environment;
  const bool quiet = o.quiet;
  environment.warn = [quiet](const std::string& what) {
    if (!quiet)
      std::fprintf(stderr, "%s: warning: %s\n", tool_name().c_str(), escaped(shown(what)).c_str());
  };
  stop_environments_on_signals();  // a learner killed by a signal leaves no environment behind
  environment_ = std::make_unique<EnvironmentPool>(environment, o.rollout.jobs);
  Search::Options search = search_options(o);
  if (!o.quiet && ::isatty(STDERR_FILENO))
    search.progress = [](const std::string& line) {
      std::fprintf(stderr, "%s: %s\n", tool_name().c_str(), line.c_str());
    };
  search_ = std::make_unique<Search>(*environment_, std::move(target), std::move(goal),
                                     std::move(parameter_names), std::move(log), std::move(search));
}

void add_result_metadata(Dmp& learned, const Search& search) {
  const Search::Best& best = search.best();
  if (best.outcome.size() > 0) {
    std::string text;
    for (std::size_t c = 0; c < search.outcome_columns().size(); ++c)
      text.append(c ? "," : "")
          .append(search.outcome_columns()[c])
          .append("=")
          .append(format_number(best.outcome[static_cast<Eigen::Index>(c)]));
    learned.extra_metadata.emplace_back("outcome", text);
  }
  if (search.repeats() == 1) return;
  learned.extra_metadata.emplace_back("repeats", std::to_string(search.repeats()));
  learned.extra_metadata.emplace_back("spread", format_number(best.spread));
}

void Run::add_result_metadata(Dmp& learned) const { cli::add_result_metadata(learned, *search_); }

std::string Run::repeat_summary() const {
  if (search_->repeats() == 1) return "";
  return ", mean of " + std::to_string(search_->best().executions) + " executions, spread " +
         format_number(search_->best().spread);
}

void add_learned_metadata(Dmp& learned, double error, bool reached, long rollouts, long updates) {
  learned.extra_metadata.emplace_back("learned_error", format_number(error));
  learned.extra_metadata.emplace_back("reached", reached ? "1" : "0");
  learned.extra_metadata.emplace_back("rollouts", std::to_string(rollouts));
  learned.extra_metadata.emplace_back("updates", std::to_string(updates));
}

void write_learned(Output& out, const LearnerOptions& options, const Dmp& learned) {
  at(out.name(), [&] { write_table(out, dmps_to_table({learned}), options.format); });
  out.commit();
}

}  // namespace dmptk::cli
