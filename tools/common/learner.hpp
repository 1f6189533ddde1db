// What the learners (manifold-learn, power-learn) share on the command line:
// the roll-out options (--target/-t, --weights, --reward, --env/-e,
// --env-timeout, --env-restart, --jobs, --log, --resume), the options of a run
// (--precision, --success, --max-rollouts, --dt, -o, --binary, -q), the run
// itself (environment, log, search) and the learned_* metadata of the result.
#pragma once

#include "dmptk/core/table_io.hpp"
#include "dmptk/dmp/dmp.hpp"
#include "dmptk/learn/environment.hpp"
#include "dmptk/learn/search.hpp"

#include <getopt.h>

#include <memory>
#include <string>
#include <utility>
#include <vector>

namespace dmptk::cli {

struct RolloutOptions {
  std::string target_text, weights_text;
  Target::Reward reward = Target::Reward::exp;
  EnvironmentEvaluation::Options environment;
  int jobs = 1;             // copies of the environment (--jobs)
  long repeats = 1;         // executions of each movement, averaged (--repeats; Search::Options)
  std::string log, resume;  // paths, or empty
  std::string log_section;  // --log-section: this run's section of the log (dmp-learn)
  bool handle(int code, const char* value);
  // After parsing: a usage error unless --target and --env were given; the target.
  Target target() const;
};
// Appends those long options (no terminator: add the model options after, or {}).
std::vector<option> with_rollout_options(std::vector<option> tool_options);
extern const char* const rollout_options_help;

// The getopt codes of the run's options, for a tool's long options.
enum LearnerCode { precision_code = 1300, success_code, max_rollouts_code, dt_code, binary_code };

struct LearnerOptions {
  RolloutOptions rollout;
  double precision = 0.01;
  std::string success;
  long max_rollouts;
  long stall = 0;  // Search::Options::stall (the tool's own option, e.g. manifold-learn --stall)
  double stall_fraction = 0.01;
  double dt = -1;
  std::string output = "-";
  TableFormat format = TableFormat::text;
  bool quiet = false;
  explicit LearnerOptions(long default_max_rollouts) : max_rollouts(default_max_rollouts) {}
  // Handles the roll-out options, the codes above, -o and -q.
  bool handle(int code, const char* value);
  // After parsing: a usage error when -o names the log.
  void check_output() const;
  // -o opened before the first roll-out (a temporary file beside FILE, renamed at the end),
  // so that an output that cannot be written costs no roll-out.
  Output open_output() const { return Output::open(output); }
};

// --tolerance "C[+C...]=T[,...]" over the target's columns.
std::vector<Goal::Tolerance> parse_tolerances(std::string_view text, const Target& target);

// The run's log: --resume FILE continued, else --log FILE created, else none (in
// --log-section's section); its metadata gains repeats with --repeats N > 1. Run's, and the
// Python learners' (python/src/module.cpp).
RolloutLog open_log(const LearnerOptions& options, const std::vector<std::string>& parameter_names,
                    RolloutLog::Metadata metadata);
// The search's options of a run: the budget, --stall, --repeats, --dt and --success (no
// progress).
Search::Options search_options(const LearnerOptions& options);

// A learner's run: the environment, the log (--log, --resume) and the search
// over them, with warnings and progress on stderr (progress when it is a terminal).
class Run {
 public:
  Run(const LearnerOptions& options, Target target, Goal goal,
      std::vector<std::string> parameter_names, RolloutLog::Metadata metadata);
  Search& search() { return *search_; }
  // The result's metadata `outcome` (what its roll-out was measured to reach, C=V,... over
  // the outcome's columns; dmp-learn's stage 5 tags the new example with it) and, with
  // --repeats N > 1, `repeats` and `spread` (appended); and the summary's words for the
  // repeats (", mean of N executions, spread S", else nothing).
  void add_result_metadata(Dmp& learned) const;
  std::string repeat_summary() const;

 private:
  std::unique_ptr<EnvironmentPool> environment_;
  std::unique_ptr<Search> search_;
};

// The result's measured outcome (outcome; with repeats, repeats and spread), appended: what
// the tools and the Python bindings write after add_learned_metadata.
void add_result_metadata(Dmp& learned, const Search& search);

// The learned movement's metadata (learned_error, reached, rollouts, updates), appended.
void add_learned_metadata(Dmp& learned, double error, bool reached, long rollouts, long updates);

// Writes one dmp row to `out` (from open_output()) in the chosen format, and commits it.
void write_learned(Output& out, const LearnerOptions& options, const Dmp& learned);

}  // namespace dmptk::cli
