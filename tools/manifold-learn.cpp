// manifold-learn: stage 2 (section III): search the query q of the
// generalization (eq. 6) until the environment's outcome meets the target.
#include "common/cli.hpp"
#include "common/learner.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/generalize/database.hpp"
#include "dmptk/generalize/example_cache.hpp"
#include "dmptk/learn/manifold.hpp"

#include <getopt.h>

#include <cstdio>

namespace {

const char* help_text = R"(Usage: manifold-learn --db DIR --target C=V[,C=V...] --env CMD [OPTIONS]
Learn on the manifold of the examples of DIR: search the query q whose
generalized movement (dmp-generalize) makes the environment CMD's outcome
meet the target, and write the best movement as a dmp row.

  -d, --db DIR             the example database (see dmp-db(1))
%ROLLOUT%  -m, --method M           secant (default), const (eq. 14) or fd (eqs. 10-12)
      --step S             fd's step: newton (default, ours: error/|grad error|,
                           halved after an overshoot), fixed (eq. 10: alpha
                           times the gradient of the reward) or decaying
                           (eq. 10 with alpha/(m+1) at update m)
      --stop-on-update     fd: only an update's roll-out can stop the search and
                           be its result, not a probe of the gradient
      --precision E        stop when the error is at most E (default 0.01)
      --tolerance C[+C...]=T[,...]  stop instead when every group of target
                           columns is within T of the target (Euclidean)
      --success C          stop instead when outcome column C is nonzero (e.g. caught)
      --max-rollouts N     stop after N roll-outs (default 100)
      --stall N            stop also when the best error has fallen by less than
                           a fraction F over the last N roll-outs (default: never)
      --stall-fraction F   that fraction (default 0.01)
      --rate A             alpha of eq. (14); fd: alpha of eq. (10) with --step
                           fixed or decaying (default 0.01), else the largest
                           step factor (default 1)
      --perturbation F     fd and secant: dq as a fraction of each query
                           dimension's range over the examples (default 0.02)
      --start V[,V...]     the first query (default: the target, when the target
                           names the query's own quantities; else the centre of
                           the example queries)
      --dt DT              sample interval of the roll-outs (default: the examples')
%GENERALIZATION%%MODEL%  -o, --output FILE        write the learned dmp row to FILE (atomically)
      --binary             write a binary table
  -q, --quiet              no progress or summary on standard error
  -h, --help               show this help and exit
  -V, --version            show the version and exit

Progress goes to standard error when it is a terminal. See manifold-learn(1).
)";

}  // namespace

int main(int argc, char** argv) {
  return dmptk::cli::run("manifold-learn", [&] {
    using namespace dmptk;
    cli::ModelOptions model;
    model.fit.constants.forcing_scale = ForcingScale::amplitude;  // as dmp-generalize
    cli::GeneralizationOptions generalization;
    GeneralizeOptions& generalize = generalization.generalize;
    ManifoldOptions learn;
    cli::LearnerOptions run(100);
    std::string db;
    std::vector<double> start;
    enum { rate = 256, perturbation, start_opt, step, stop_on_update, tolerance, stall, stall_f };
    bool rate_given = false, stall_fraction_given = false;
    std::string tolerance_text;
    using cli::precision_code, cli::success_code, cli::max_rollouts_code, cli::dt_code,
        cli::binary_code;
    const std::vector<option> longs = cli::with_model_options(cli::with_generalization_options(
        cli::with_rollout_options({{"db", required_argument, nullptr, 'd'},
                                   {"method", required_argument, nullptr, 'm'},
                                   {"precision", required_argument, nullptr, precision_code},
                                   {"success", required_argument, nullptr, success_code},
                                   {"max-rollouts", required_argument, nullptr, max_rollouts_code},
                                   {"rate", required_argument, nullptr, rate},
                                   {"step", required_argument, nullptr, step},
                                   {"stop-on-update", no_argument, nullptr, stop_on_update},
                                   {"tolerance", required_argument, nullptr, tolerance},
                                   {"stall", required_argument, nullptr, stall},
                                   {"stall-fraction", required_argument, nullptr, stall_f},
                                   {"perturbation", required_argument, nullptr, perturbation},
                                   {"start", required_argument, nullptr, start_opt},
                                   {"dt", required_argument, nullptr, dt_code},
                                   {"output", required_argument, nullptr, 'o'},
                                   {"binary", no_argument, nullptr, binary_code},
                                   {"quiet", no_argument, nullptr, 'q'},
                                   {"help", no_argument, nullptr, 'h'},
                                   {"version", no_argument, nullptr, 'V'}})));
    opterr = 0;
    for (int c; (c = getopt_long(argc, argv, ":d:t:e:j:m:n:o:qhV", longs.data(), nullptr)) != -1;) {
      if (model.handle(c, optarg) || generalization.handle(c, optarg) || run.handle(c, optarg))
        continue;
      switch (c) {
        case 'd': db = optarg; break;
        case 'm':
          learn.method = static_cast<ManifoldMethod>(
              cli::parse_choice("--method", optarg, {"fd", "const", "secant"}));
          break;
        case rate:
          learn.rate = cli::parse_positive("--rate", optarg);
          rate_given = true;
          break;
        case step:
          learn.step = static_cast<FdStep>(
              cli::parse_choice("--step", optarg, {"newton", "fixed", "decaying"}));
          break;
        case stop_on_update: learn.stop_on_update = true; break;
        case tolerance:
          tolerance_text = optarg;
          if (tolerance_text.empty()) throw_usage("--tolerance names no columns");
          break;
        case stall: run.stall = cli::parse_int("--stall", optarg, 1, 1000000000); break;
        case stall_f:
          run.stall_fraction = cli::parse_positive("--stall-fraction", optarg);
          if (run.stall_fraction >= 1) throw_usage("--stall-fraction must be below 1");
          stall_fraction_given = true;
          break;
        case perturbation:
          learn.perturbation = cli::parse_positive("--perturbation", optarg);
          break;
        case start_opt:
          start = cli::parse_numbers("--start", optarg, 1, max_query_parameters);
          break;
        case 'h':
          std::fputs(cli::expand_help(help_text, ForcingScale::amplitude).c_str(), stdout);
          return 0;
        case 'V': cli::print_version(); return 0;
        default: cli::bad_option(c, argv, longs.data());
      }
    }
    if (optind < argc) throw_usage("manifold-learn takes no FILE");
    if (db.empty()) throw_usage("--db DIR is required");
    if (learn.method != ManifoldMethod::fd &&
        (learn.step != FdStep::newton || learn.stop_on_update))
      throw_usage(std::string(learn.step != FdStep::newton ? "--step" : "--stop-on-update") +
                  " is an option of --method fd");
    if (learn.step != FdStep::newton && !rate_given) learn.rate = 0.01;
    if (stall_fraction_given && run.stall == 0) throw_usage("--stall-fraction needs --stall N");
    Target target = run.rollout.target();
    std::vector<Goal::Tolerance> tolerances;
    if (!tolerance_text.empty()) {
      if (!run.success.empty())
        throw_usage("--tolerance and --success are two different goals; give one");
      tolerances = cli::parse_tolerances(tolerance_text, target);
    }
    run.check_output();
    model.finish();
    generalize.fit = model.fit;

    DatabaseLock lock(db, false);
    DatabaseModel model_of_db(db, generalize);
    const DatabaseIndex& index = model_of_db.index();
    const auto dims = static_cast<Eigen::Index>(index.query_names.size());
    Eigen::VectorXd initial(dims);
    if (!start.empty()) {
      if (static_cast<Eigen::Index>(start.size()) != dims)
        throw_usage("--start has " + std::to_string(start.size()) +
                    " values; the database's queries have " + std::to_string(dims));
      initial = Eigen::Map<const Eigen::VectorXd>(start.data(), dims);
    } else {
      initial = index.queries.colwise().mean().transpose();
      for (Eigen::Index i = 0; i < dims; ++i)
        for (std::size_t c = 0; c < target.columns.size(); ++c)
          if (target.columns[c] == index.query_names[static_cast<std::size_t>(i)])
            initial[i] = target.values[static_cast<Eigen::Index>(c)];
    }
    std::vector<std::string> warnings;
    const Generalizer& generalizer = model_of_db.for_query(initial, 0, warnings);
    if (!generalizer.orientations().empty())
      throw_data(db, "the examples have orientations (q." + generalizer.orientations().front() +
                         ".*): manifold-learn searches position DMPs only");
    if (!run.quiet)
      for (const auto& w : warnings)
        std::fprintf(stderr, "manifold-learn: warning: %s\n", w.c_str());
    Output out = run.open_output();  // before the first roll-out: a bad -o costs none
    RolloutLog::Metadata log_metadata = {{"tool", "manifold-learn"},
                                         {"db", db},
                                         {"target", run.rollout.target_text},
                                         {"method", to_string(learn.method)}};
    if (learn.step != FdStep::newton) log_metadata.emplace_back("step", to_string(learn.step));
    cli::Run learning(run, target, Goal(run.precision, run.success, std::move(tolerances)),
                      index.query_names, std::move(log_metadata));
    const ManifoldResult result = learn_on_manifold(generalizer, index.queries, index.query_names,
                                                    initial, learning.search(), learn);
    Dmp learned = result.dmp;
    cli::add_learned_metadata(learned, result.error, result.reached, result.rollouts,
                              result.updates);
    if (run.stall > 0) learned.extra_metadata.emplace_back("stalled", result.stalled ? "1" : "0");
    learning.add_result_metadata(learned);
    std::string q_text;
    for (Eigen::Index i = 0; i < result.query.size(); ++i)
      q_text += (i ? "," : "") + format_number(result.query[i]);
    learned.extra_metadata.emplace_back("query", q_text);
    cli::write_learned(out, run, learned);
    if (!run.quiet)
      std::fprintf(stderr,
                   "manifold-learn: %s: error %s%s after %ld roll-outs (%ld updates), q = %s\n",
                   result.reached   ? "reached"
                   : result.stalled ? "NOT reached (stalled)"
                                    : "NOT reached",
                   format_number(result.error).c_str(), learning.repeat_summary().c_str(),
                   result.rollouts, result.updates, q_text.c_str());
    return 0;
  });
}
