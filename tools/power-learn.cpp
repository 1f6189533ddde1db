// power-learn: stage 3 (section IV): reinforcement learning of the DMP's
// parameters theta themselves, by PoWER (eq. 13), CMA-ES or a model-based local step.
#include "common/cli.hpp"
#include "common/learner.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/learn/policy_search.hpp"

#include <getopt.h>

#include <algorithm>
#include <cstdio>

namespace {

const char* help_text = R"(Usage: power-learn --target C=V[,C=V...] --env CMD [OPTIONS] [FILE]
Learn the parameters theta of the movement in FILE (a dmp table of one row;
default standard input) by reinforcement learning, until the environment
CMD's outcome meets the target; write the best movement as a dmp row.

%ROLLOUT%      --reward-scale S     the reward of error e is exp(-e/S) (inverse: 1/(1+e/S)),
                           always positive (default 1)
  -m, --method M           power (default, eq. 13), cmaes or model (a trust-region
                           Gauss-Newton step on a local linear model of the outcome)
  -l, --learn G[,G...]     the parameter groups learned: w (shape weights), g
                           (goals), tau, or a parameter of the movement such as
                           release (default w,g,tau)
      --sigma G=F[,...]    exploration of group G: F times its scale (defaults
                           w=0.1, others 0.02)
      --decay D            PoWER: sigma shrinks by D per update (default 1)
      --adapt-variance     PoWER: sigma from the best roll-outs instead (clipped)
      --sigma-clip LO,HI   the adapted sigma's bounds, times the initial sigma
                           (default 0.05,2)
      --best N             PoWER: the importance sampler's roll-outs (default 10)
      --batch K            PoWER: K roll-outs per update, each exploring the same
                           mean, made at once with --jobs (default 1, the paper's)
      --rollouts-per-update K  the same as --batch K
      --population L       CMA-ES: candidates per generation (default 4+3 ln n)
      --directions K       model: random directions of the subspace at first, and
                           added at each stall (default 34; at most n)
      --probe H            model: probe length, times sigma (default 8)
      --radius R           model: first trust radius, times sigma (default 8)
      --widen N            model: failed steps in a row before the subspace
                           widens (default 2)
      --broyden            model: between probe sets, Broyden's rank-1 update of
                           the Jacobian after each step instead of a new fit
      --shrink F           model: probes and the radius after a widening times
                           the centre's error over the start's, at least F
                           (0 < F <= 1, default 1: fixed)
  -s, --seed N             seed of the exploration (default 1)
      --precision E        stop when the error is at most E (default 0.01)
      --tolerance C[+C...]=T[,...]  stop instead when every group of target
                           columns is within T of the target (Euclidean), e.g.
                           x+y=0.01,angle=0.0175
      --success C          stop instead when outcome column C is nonzero (e.g. caught)
      --max-rollouts N     stop after N roll-outs (default 200)
      --dt DT              sample interval of the roll-outs (default: the
                           movement's sample_dt)
  -o, --output FILE        write the learned dmp row to FILE (atomically)
      --binary             write a binary table
  -q, --quiet              no progress or summary on standard error
  -h, --help               show this help and exit
  -V, --version            show the version and exit

Progress goes to standard error when it is a terminal. See power-learn(1).
)";

}  // namespace

int main(int argc, char** argv) {
  return dmptk::cli::run("power-learn", [&] {
    using namespace dmptk;
    PolicySearchOptions learn;
    cli::LearnerOptions run(200);
    std::string tolerance_text;
    std::vector<std::string> groups = {"w", "g", "tau"};
    double reward_scale = 1;
    enum {
      reward_scale_opt = 256,
      sigma,
      decay,
      adapt,
      clip,
      best,
      per_update,
      batch,
      population,
      tolerance,
      directions,
      probe,
      radius,
      widen,
      broyden,
      shrink
    };
    using cli::precision_code, cli::success_code, cli::max_rollouts_code, cli::dt_code,
        cli::binary_code;
    std::vector<option> longs =
        cli::with_rollout_options({{"reward-scale", required_argument, nullptr, reward_scale_opt},
                                   {"method", required_argument, nullptr, 'm'},
                                   {"learn", required_argument, nullptr, 'l'},
                                   {"sigma", required_argument, nullptr, sigma},
                                   {"decay", required_argument, nullptr, decay},
                                   {"adapt-variance", no_argument, nullptr, adapt},
                                   {"sigma-clip", required_argument, nullptr, clip},
                                   {"best", required_argument, nullptr, best},
                                   {"batch", required_argument, nullptr, batch},
                                   {"rollouts-per-update", required_argument, nullptr, per_update},
                                   {"population", required_argument, nullptr, population},
                                   {"directions", required_argument, nullptr, directions},
                                   {"probe", required_argument, nullptr, probe},
                                   {"radius", required_argument, nullptr, radius},
                                   {"widen", required_argument, nullptr, widen},
                                   {"broyden", no_argument, nullptr, broyden},
                                   {"shrink", required_argument, nullptr, shrink},
                                   {"seed", required_argument, nullptr, 's'},
                                   {"precision", required_argument, nullptr, precision_code},
                                   {"success", required_argument, nullptr, success_code},
                                   {"tolerance", required_argument, nullptr, tolerance},
                                   {"max-rollouts", required_argument, nullptr, max_rollouts_code},
                                   {"dt", required_argument, nullptr, dt_code},
                                   {"output", required_argument, nullptr, 'o'},
                                   {"binary", no_argument, nullptr, binary_code},
                                   {"quiet", no_argument, nullptr, 'q'},
                                   {"help", no_argument, nullptr, 'h'},
                                   {"version", no_argument, nullptr, 'V'}});
    longs.push_back({nullptr, 0, nullptr, 0});
    std::vector<std::string> power_only, cmaes_only, model_only;  // given options of one method
    opterr = 0;
    for (int c; (c = getopt_long(argc, argv, ":t:e:j:m:l:s:o:qhV", longs.data(), nullptr)) != -1;) {
      const char* name = nullptr;
      for (const option& o : longs)
        if (o.name && o.val == c) name = o.name;
      if (c == decay || c == adapt || c == clip || c == best || c == per_update || c == batch)
        power_only.emplace_back(name);
      if (c == population) cmaes_only.emplace_back(name);
      if (c == directions || c == probe || c == radius || c == widen || c == broyden || c == shrink)
        model_only.emplace_back(name);
      if (run.handle(c, optarg)) continue;
      switch (c) {
        case reward_scale_opt: reward_scale = cli::parse_positive("--reward-scale", optarg); break;
        case 'm':
          learn.method =
              static_cast<PolicyMethod>(
              cli::parse_choice("--method", optarg, {"power", "cmaes", "model"}));
          break;
        case 'l': groups = cli::parse_names("--learn", optarg); break;
        case sigma:
          for (const auto& [group, fraction] : cli::parse_assignments("--sigma", optarg)) {
            if (!(fraction > 0))
              throw_usage("--sigma: the fraction of '" + group + "' must be positive");
            learn.sigma.push_back({group, fraction});
          }
          break;
        case decay:
          learn.power.decay = cli::parse_positive("--decay", optarg);
          if (learn.power.decay > 1) throw_usage("--decay must be at most 1");
          break;
        case adapt: learn.power.adapt_variance = true; break;
        case clip: {
          const std::vector<double> v = cli::parse_numbers("--sigma-clip", optarg, 2, 2);
          if (!(v[0] > 0 && v[0] <= v[1])) throw_usage("--sigma-clip needs 0 < LO <= HI");
          learn.power.min_sigma = v[0];
          learn.power.max_sigma = v[1];
          break;
        }
        case best: learn.power.best = cli::parse_int("--best", optarg, 1, 1000000); break;
        case per_update:
        case batch:
          learn.rollouts_per_update =
              cli::parse_int(c == batch ? "--batch" : "--rollouts-per-update", optarg, 1, 1000000);
          break;
        case population:
          learn.population = cli::parse_int("--population", optarg, 2, 1000000);
          break;
        case directions:
          learn.model.directions = cli::parse_int("--directions", optarg, 1, 1000000);
          break;
        case probe: learn.model.probe = cli::parse_positive("--probe", optarg); break;
        case radius: learn.model.radius = cli::parse_positive("--radius", optarg); break;
        case widen: learn.model.stall = cli::parse_int("--widen", optarg, 1, 1000000); break;
        case broyden: learn.model.broyden = true; break;
        case shrink:
          learn.model.shrink = cli::parse_positive("--shrink", optarg);
          if (learn.model.shrink > 1) throw_usage("--shrink must be at most 1");
          break;
        case 's': learn.seed = cli::parse_seed("--seed", optarg); break;
        case tolerance:
          tolerance_text = optarg;
          if (tolerance_text.empty()) throw_usage("--tolerance names no columns");
          break;
        case 'h':
          std::fputs(cli::expand_help(help_text, ForcingScale::none).c_str(), stdout);
          return 0;
        case 'V': cli::print_version(); return 0;
        default: cli::bad_option(c, argv, longs.data());
      }
    }
    Target target = run.rollout.target();
    if (learn.method != PolicyMethod::cmaes && !cmaes_only.empty())
      throw_usage("--" + cmaes_only[0] + " is an option of --method cmaes");
    if (learn.method != PolicyMethod::power && !power_only.empty())
      throw_usage("--" + power_only[0] + " is an option of --method power");
    if (learn.method != PolicyMethod::model && !model_only.empty())
      throw_usage("--" + model_only[0] + " is an option of --method model");
    if (learn.power.adapt_variance && learn.power.decay != 1)
      throw_usage("--decay and --adapt-variance are two schedules of sigma; give one");
    if (!learn.power.adapt_variance &&
        std::find(power_only.begin(), power_only.end(), "sigma-clip") != power_only.end())
      throw_usage("--sigma-clip bounds the adapted sigma: it needs --adapt-variance");
    run.check_output();
    target.reward_scale = reward_scale;
    std::vector<Goal::Tolerance> tolerances;
    if (!tolerance_text.empty()) {
      if (!run.success.empty())
        throw_usage("--tolerance and --success are two different goals; give one");
      tolerances = cli::parse_tolerances(tolerance_text, target);
    }

    Input in = Input::open(cli::single_input(argc, argv, optind));
    const std::vector<Table> tables = read_tables(in);
    if (tables.size() != 1)
      throw_data(in.name(), "power-learn takes one dmp table (this input has " +
                                std::to_string(tables.size()) + ")");
    const std::vector<Dmp> dmps = dmps_from_table(tables[0]);
    if (dmps.size() != 1)
      throw_data(tables[0].origin, "power-learn takes one dmp row (this table has " +
                                       std::to_string(dmps.size()) + ")");
    const Dmp& start = dmps[0];
    start.check(tables[0].origin);
    const ThetaLayout layout(start, groups);

    const char* method = to_string(learn.method);
    std::string learned_groups;
    for (const auto& g : groups) learned_groups.append(learned_groups.empty() ? "" : ",").append(g);
    Output out = run.open_output();  // before the first roll-out: a bad -o costs none
    cli::Run learning(run, target, Goal(run.precision, run.success, std::move(tolerances)),
                      layout.names(),
                      {{"tool", "power-learn"},
                       {"target", run.rollout.target_text},
                       {"method", method},
                       {"learn", learned_groups},
                       {"seed", std::to_string(learn.seed)}});
    const PolicySearchResult result = search_policy(start, layout, learning.search(), learn);
    Dmp learned = result.dmp;
    std::erase_if(
        learned.extra_metadata, [](const auto& kv) {  // a learner's, from the start: stale now
          for (const char* key : {"learned_error", "reached", "rollouts", "updates", "method",
                                  "mean_error", "query", "repeats", "spread", "outcome"})
            if (kv.first == key) return true;
          return false;
        });
    cli::add_learned_metadata(learned, result.error, result.reached, result.rollouts,
                              result.updates);
    learning.add_result_metadata(learned);
    learned.extra_metadata.emplace_back("method", method);
    if (result.mean_error >= 0)
      learned.extra_metadata.emplace_back("mean_error", format_number(result.mean_error));
    cli::write_learned(out, run, learned);
    if (!run.quiet)
      std::fprintf(
          stderr,
          "power-learn: %s: error %s%s after %ld roll-out%s (%ld update%s, %ld parameters)\n",
          result.reached ? "reached" : "NOT reached", format_number(result.error).c_str(),
          learning.repeat_summary().c_str(), result.rollouts, result.rollouts == 1 ? "" : "s",
          result.updates, result.updates == 1 ? "" : "s", static_cast<long>(layout.size()));
    return 0;
  });
}
