// Stage 3's learners, without the environment. Target (the issue): the
// learner's own overhead per roll-out <= 50 us for 36 parameters and 1,000
// kept roll-outs.
//
//   Power/rollout/best:<N>/adapt:<0|1>  one PoWER roll-out as search_policy does it with
//                       --rollouts-per-update 1: explore(), add(theta, reward), update(),
//                       36 parameters, about 1,000 roll-outs kept (see BM_power_rollout)
//   Power/run/...       whole runs of 1,000 roll-outs, construction and the store's first
//                       page faults included (see BM_power_run)
//   Cmaes/rollout/n:36  one CMA-ES roll-out: ask(), tell(cost); the generation update (every
//                       lambda = 14 tells) is amortized over the roll-outs
//   Search/<method>     whole runs of search_policy (the learning layer's loop, as
//                       power-learn runs it) over an in-process FunctionEvaluation whose
//                       outcome is theta itself, target 0: 36 parameters (w of 3 DOFs x 11
//                       basis functions and 3 goals), 1,000 roll-outs per run, no log; the
//                       time of a run divided by 1,000 is what the learner costs per roll-out
//                       beyond the environment (see BM_search)
//   Part/...            the pieces: explore(), update() alone, ask() alone, and the stand-in
//                       reward exp(-|theta|) (which the roll-out rows include)
//
// Counter `allocs`: heap allocations per iteration in the timed region (calls of malloc,
// calloc, realloc and the aligned allocators, which operator new and Eigen's allocator both
// end in), from the counting malloc below. PoWER's update() is documented allocation-free
// once the store has room; the Power rows check it for the whole roll-out.
#include "dmptk/core/rng.hpp"
#include "dmptk/learn/cmaes.hpp"
#include "dmptk/learn/evaluation.hpp"
#include "dmptk/learn/policy_search.hpp"
#include "dmptk/learn/power.hpp"

#include "bench_util.hpp"

#include <benchmark/benchmark.h>
#include <malloc.h>

#include <atomic>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

// A counting malloc. glibc lets a program interpose malloc and its family (the
// executable's definitions win over libc's for libdmptk and libstdc++ too); these
// count and forward to glibc's own allocator, so glibc's free() stays right.
extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
}

namespace {
std::atomic<long> heap_calls{0};
inline void count_call() { heap_calls.fetch_add(1, std::memory_order_relaxed); }
long allocations() { return heap_calls.load(std::memory_order_relaxed); }
}  // namespace

extern "C" {
void* malloc(std::size_t size) noexcept {
  count_call();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_call();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_call();
  return __libc_realloc(p, size);
}
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_call();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_call();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  count_call();
  void* p = __libc_memalign(alignment, size);
  if (!p) return 12;  // ENOMEM
  *out = p;
  return 0;
}
}

namespace {

using dmptk::Cmaes;
using dmptk::Power;
using dmptk::PowerOptions;

constexpr int kParams = 36;
// The Power store is held at 1,000 +- 50 kept roll-outs: every kSpan roll-outs the learner
// is put back (timer paused) to a state after kKept - kSpan / 2 roll-outs.
constexpr long kKept = 1000;
constexpr long kSpan = 100;
// Distinct runs (seeds) the learner is put back to, in turn: the timed roll-outs are not
// the same 100 over and over. Replaying one saved state measured 25 % less than fresh
// runs (0.74 against 1.0 us): the branch predictors learn a sequence that short.
constexpr int kRuns = 32;

// The stand-in environment: reward exp(-|theta|) (a cost |theta| for CMA-ES), best at 0.
// 36 multiply-adds, a square root and an exponential: Part/reward, about 0.01 us.
double reward_of(const Eigen::VectorXd& theta) { return std::exp(-theta.norm()); }

// theta_0 = 0.5 and sigma_0 = 0.1 per parameter (far from the optimum at 0: the
// returns are about exp(-3) and rise as the learner moves).
Eigen::VectorXd start() { return Eigen::VectorXd::Constant(kParams, 0.5); }
Eigen::VectorXd spread() { return Eigen::VectorXd::Constant(kParams, 0.1); }

// A learner after `kept` roll-outs of a run as search_policy makes it with
// --rollouts-per-update 1: the store reserved (as for --max-rollouts), the start's
// roll-out, then explore(), add(), update() per roll-out.
Power power_after(const PowerOptions& options, long kept, std::uint64_t seed, long reserve) {
  Power power(start(), spread(), options, seed);
  power.reserve(reserve);
  const Eigen::VectorXd theta0 = start();
  power.add(theta0, reward_of(theta0));
  while (power.kept() < kept) {
    const Eigen::VectorXd& theta = power.explore();
    power.add(theta, reward_of(theta));
    power.update();
  }
  return power;
}

PowerOptions power_options(const benchmark::State& state) {
  PowerOptions options;
  options.best = static_cast<int>(state.range(0));
  options.adapt_variance = state.range(1) != 0;
  return options;
}

// One roll-out per iteration: explore(), add(), update(). Each add() grows the store, so
// every kSpan = 100 iterations the learner is copied back, with the timer paused, to the
// state after 950 roll-outs of one of kRuns runs (seeds 1..32, in turn): the timed
// roll-outs run with 951 to 1,050 kept (1,000.5 on average; counter `kept`). The copy
// assignment keeps the learner's own storage (same sizes, and std::vector keeps its
// capacity), so the store always has room, as in power-learn, which reserves
// --max-rollouts, and its pages are already faulted in (counter `faults`; Power/run
// below includes the first touches). The copies' allocations and faults are not counted.
// A pause and resume adds about 1.4 us of CPU time to the timed region (measured on the
// machine of bench/README.md), so 0.014 us per roll-out.
void BM_power_rollout(benchmark::State& state) {
  const PowerOptions options = power_options(state);
  std::vector<Power> saved;
  for (int k = 0; k < kRuns; ++k)
    saved.push_back(power_after(options, kKept - kSpan / 2, 1 + k, kKept + kSpan));
  Power power =
      power_after(options, kKept - kSpan / 2, 1, kKept + kSpan);  // reserved, unlike a copy
  long since = 0, untimed_allocs = 0, untimed_faults = 0;
  std::size_t next = 1;
  double kept = 0;
  const long allocs_before = allocations(), faults_before = dmptk_bench::minor_faults();
  for (auto _ : state) {
    if (since == kSpan) {
      const long allocs_paused = allocations(), faults_paused = dmptk_bench::minor_faults();
      state.PauseTiming();
      power = saved[next++ % saved.size()];
      since = 0;
      state.ResumeTiming();
      untimed_allocs += allocations() - allocs_paused;
      untimed_faults += dmptk_bench::minor_faults() - faults_paused;
    }
    const Eigen::VectorXd& theta = power.explore();
    power.add(theta, reward_of(theta));
    power.update();
    kept += static_cast<double>(power.kept());
    ++since;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["allocs"] =
      static_cast<double>(allocations() - allocs_before - untimed_allocs) / iterations;
  state.counters["faults"] =
      static_cast<double>(dmptk_bench::minor_faults() - faults_before - untimed_faults) /
      iterations;
  state.counters["kept"] = kept / iterations;
  benchmark::DoNotOptimize(power.mean().data());
}
BENCHMARK(BM_power_rollout)
    ->Name("Power/rollout")
    ->ArgNames({"best", "adapt"})
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({100, 0})
    ->Args({100, 1})
    ->Unit(benchmark::kMicrosecond);

// A whole run per iteration, as power-learn's learner lives it: the learner built and
// reserved for kKept roll-outs, the start's roll-out, 999 roll-outs (explore, add,
// update), the learner freed; a new seed each run. This includes what Power/rollout
// leaves out: the construction, and the first touch of each page of the store as it
// fills (288 bytes a roll-out, so a fault every 14 roll-outs). With fresh:1, after each
// run, with the timer paused, malloc_trim(0) gives the freed store back to the kernel, so
// that the next run faults it in again, as a new power-learn process does; fresh:0 lets
// glibc reuse the pages (no faults), which shows what the faults cost. Counter
// `per_rollout`: the CPU time per roll-out (time / 1,000); `faults` and `allocs` are per
// run.
void BM_power_run(benchmark::State& state) {
  const PowerOptions options = power_options(state);
  const bool fresh = state.range(2) != 0;
  std::uint64_t seed = 1;
  long untimed_allocs = 0, untimed_faults = 0;
  const long allocs_before = allocations(), faults_before = dmptk_bench::minor_faults();
  for (auto _ : state) {
    {
      const Power power = power_after(options, kKept, seed++, kKept);
      benchmark::DoNotOptimize(power.mean().data());
    }
    const long allocs_paused = allocations(), faults_paused = dmptk_bench::minor_faults();
    state.PauseTiming();
    if (fresh) malloc_trim(0);
    state.ResumeTiming();
    untimed_allocs += allocations() - allocs_paused;
    untimed_faults += dmptk_bench::minor_faults() - faults_paused;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["allocs"] =
      static_cast<double>(allocations() - allocs_before - untimed_allocs) / iterations;
  state.counters["faults"] =
      static_cast<double>(dmptk_bench::minor_faults() - faults_before - untimed_faults) /
      iterations;
  state.counters["per_rollout"] =
      benchmark::Counter(static_cast<double>(kKept), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_power_run)
    ->Name("Power/run")
    ->ArgNames({"best", "adapt", "fresh"})
    ->Args({10, 0, 1})
    ->Args({10, 0, 0})
    ->Unit(benchmark::kMillisecond);

// update() alone on the store of 1,000 roll-outs (the store does not change; the mean
// converges to the importance-weighted mean of the best).
void BM_power_update(benchmark::State& state) {
  Power power = power_after(power_options(state), kKept, 1, kKept + kSpan);
  const long before = allocations();
  for (auto _ : state) {
    power.update();
    benchmark::DoNotOptimize(power.mean().data());
  }
  state.counters["allocs"] =
      static_cast<double>(allocations() - before) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_power_update)
    ->Name("Part/Power::update")
    ->ArgNames({"best", "adapt"})
    ->Args({10, 0})
    ->Args({10, 1})
    ->Args({100, 0})
    ->Args({100, 1})
    ->Unit(benchmark::kMicrosecond);

// explore() alone: 36 normal draws (Box-Muller, two per log/sqrt/sin/cos).
void BM_power_explore(benchmark::State& state) {
  Power power = power_after(PowerOptions{}, kKept, 1, kKept + kSpan);
  for (auto _ : state) benchmark::DoNotOptimize(power.explore().data());
}
BENCHMARK(BM_power_explore)->Name("Part/Power::explore")->Unit(benchmark::kMicrosecond);

// CMA-ES as search_policy runs it: theta / scale with scale = sigma_0 = 0.1 and sigma 1,
// the default population (4 + floor(3 ln 36) = 14). One ask() and one tell() per
// iteration; every lambda-th tell() updates the distribution (sort, weighted means,
// paths, rank-one and rank-mu update of C, and its 36 x 36 eigendecomposition), so the
// time per iteration is the cost per roll-out amortized over the generation. The
// learner starts again (timer paused; a new seed) every 72 generations (1,008 roll-outs,
// a whole number of generations): runs of about 1,000 roll-outs, as the target says,
// and sigma cannot shrink towards subnormal numbers over millions of iterations.
void BM_cmaes_rollout(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  const Eigen::VectorXd mean = Eigen::VectorXd::Constant(n, 0.5),
                        scale = Eigen::VectorXd::Constant(n, 0.1);
  std::uint64_t seed = 1;
  Cmaes cmaes(mean, scale, 1.0, 0, seed);
  const long lambda = cmaes.population();
  const long span = lambda * ((kKept + lambda - 1) / lambda);
  long since = 0, untimed = 0;
  const long before = allocations();
  for (auto _ : state) {
    if (since == span) {
      const long paused = allocations();
      state.PauseTiming();
      cmaes = Cmaes(mean, scale, 1.0, 0, ++seed);
      since = 0;
      state.ResumeTiming();
      untimed += allocations() - paused;
    }
    const Eigen::VectorXd& theta = cmaes.ask();
    cmaes.tell(theta.norm());
    ++since;
  }
  const double iterations = static_cast<double>(state.iterations());
  state.counters["allocs"] = static_cast<double>(allocations() - before - untimed) / iterations;
  state.counters["lambda"] = static_cast<double>(lambda);
  benchmark::DoNotOptimize(cmaes.mean());
}
BENCHMARK(BM_cmaes_rollout)
    ->Name("Cmaes/rollout")
    ->ArgName("n")
    ->Arg(kParams)
    ->Unit(benchmark::kMicrosecond);

// ask() alone (asking again before a tell() redraws the same candidate): 36 normal
// draws and the 36 x 36 product B (D z). The rest of a roll-out's cost is the
// amortized generation update. Its one allocation is Eigen's temporary for D z (288
// bytes): the product's right-hand side is an expression, evaluated on the heap.
void BM_cmaes_ask(benchmark::State& state) {
  Cmaes cmaes(start(), spread(), 1.0, 0, 1);
  const long before = allocations();
  for (auto _ : state) benchmark::DoNotOptimize(cmaes.ask().data());
  state.counters["allocs"] =
      static_cast<double>(allocations() - before) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_cmaes_ask)->Name("Part/Cmaes::ask")->Unit(benchmark::kMicrosecond);

// The stand-in reward, included in the roll-out rows above.
void BM_reward(benchmark::State& state) {
  dmptk::Rng rng(3);
  Eigen::VectorXd theta(kParams);
  for (auto& v : theta) v = 0.5 + 0.1 * rng.normal();
  for (auto _ : state) {
    benchmark::DoNotOptimize(theta.data());
    benchmark::DoNotOptimize(reward_of(theta));
  }
}
BENCHMARK(BM_reward)->Name("Part/reward")->Unit(benchmark::kMicrosecond);

// Whole runs of the real loop: search_policy over a Search with a FunctionEvaluation
// (outcome = theta, target 0, so the error is |theta| as in the stand-in reward), 1,000
// roll-outs, a new seed each run. Includes what the rows above leave out: ThetaLayout's
// set/get of theta into the DMP, the Search's scoring, goal and best-keeping (a copy of
// the DMP whenever a roll-out becomes the best), the learner's construction. The
// trajectory is never integrated (the evaluation does not ask for it). Counter
// `per_rollout`: the CPU time per roll-out.
void BM_search(benchmark::State& state) {
  const auto method = static_cast<dmptk::PolicyMethod>(state.range(0));
  dmptk::Dmp start;
  start.dofs = {"s1", "s2", "e1"};
  start.y0 = Eigen::VectorXd::Zero(3);
  start.g = Eigen::VectorXd::Constant(3, 0.5);
  start.w = Eigen::MatrixXd::Constant(11, 3, 0.5);
  const dmptk::ThetaLayout layout(start, {"w", "g"});
  std::vector<std::string> columns;
  std::vector<std::pair<std::string, double>> zero;
  for (const std::string& name : layout.names()) {
    columns.push_back("o." + name);
    zero.emplace_back("o." + name, 0.0);
  }
  const dmptk::Target target = dmptk::Target::from(zero);
  dmptk::FunctionEvaluation evaluation(columns, [](const Eigen::VectorXd& theta) { return theta; });
  dmptk::PolicySearchOptions options;
  options.method = method;
  for (auto _ : state) {
    dmptk::Search::Options so;
    so.max_rollouts = kKept;
    dmptk::Search search(evaluation, target, dmptk::Goal(1e-12), layout.names(),
                         dmptk::RolloutLog(), so);
    const dmptk::PolicySearchResult result = dmptk::search_policy(start, layout, search, options);
    benchmark::DoNotOptimize(result.error);
    ++options.seed;
  }
  state.counters["params"] = static_cast<double>(layout.size());
  state.counters["per_rollout"] =
      benchmark::Counter(static_cast<double>(kKept), benchmark::Counter::kIsIterationInvariantRate |
                                                         benchmark::Counter::kInvert);
}
BENCHMARK(BM_search)->Name("Search/power")->Arg(0)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_search)->Name("Search/cmaes")->Arg(1)->Unit(benchmark::kMillisecond);

// The counting malloc must see libdmptk's allocations (Eigen's and std::vector's), or
// the `allocs` counters mean nothing: a Power built in libdmptk allocates its vectors.
void check_counting() {
  const long before = allocations();
  {
    const Power power(start(), spread(), PowerOptions{}, 1);
    benchmark::DoNotOptimize(&power);
  }
  if (allocations() == before) {
    std::fputs("bench_learner: the counting malloc is not in use; the allocs counters are wrong\n",
               stderr);
    std::exit(1);
  }
}

}  // namespace

int main(int argc, char** argv) {
  check_counting();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
