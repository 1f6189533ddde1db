// Tool start-up time: posix_spawn of `<bin>/TOOL --help` with stdout and
// stderr on /dev/null, then waitpid; wall-clock time per run.
//
// The tools' directory is DMPTK_BENCH_BIN_DIR from the environment, else the
// build's bin/ directory compiled in. Spawn/true is the floor: the cost of
// creating and reaping any dynamically linked process on this machine.
//
// Besides the mean per run (the benchmark's real time), each repetition reports
// the median of its individual runs as the counter p50_ms, so that a few runs
// slowed by a concurrent compile do not move the figure.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdlib>
#include <cstring>
#include <fcntl.h>
#include <spawn.h>
#include <string>
#include <sys/wait.h>
#include <unistd.h>
#include <vector>

extern char** environ;

namespace {

std::string bin_dir() {
  const char* env = std::getenv("DMPTK_BENCH_BIN_DIR");
  if (env && *env) return env;
  return DMPTK_BENCH_DEFAULT_BIN_DIR;
}

// Runs argv once; returns the exit status, or -1 (with errno) if it could not be started.
int spawn_and_wait(const std::vector<std::string>& args) {
  std::vector<char*> argv;
  for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&actions, 2, "/dev/null", O_WRONLY, 0);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, argv[0], &actions, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (rc != 0) {
    errno = rc;
    return -1;
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0)
    if (errno != EINTR) return -1;
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

void spawn(benchmark::State& state, const std::vector<std::string>& args) {
  if (spawn_and_wait(args) != 0) {
    const std::string why = "cannot run " + args[0] + " (set DMPTK_BENCH_BIN_DIR)";
    state.SkipWithError(why.c_str());
    return;
  }
  std::vector<double> runs;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    const int status = spawn_and_wait(args);
    const auto stop = std::chrono::steady_clock::now();
    if (status != 0) {
      state.SkipWithError("the tool failed");
      break;
    }
    runs.push_back(std::chrono::duration<double, std::milli>(stop - start).count());
  }
  if (!runs.empty()) {
    std::nth_element(runs.begin(), runs.begin() + static_cast<std::ptrdiff_t>(runs.size() / 2), runs.end());
    state.counters["p50_ms"] = runs[runs.size() / 2];
  }
}

void BM_SpawnTrue(benchmark::State& state) { spawn(state, {"/bin/true"}); }
void BM_DmpFitHelp(benchmark::State& state) { spawn(state, {bin_dir() + "/dmp-fit", "--help"}); }
void BM_DmpRunHelp(benchmark::State& state) { spawn(state, {bin_dir() + "/dmp-run", "--help"}); }

BENCHMARK(BM_SpawnTrue)->Name("Spawn/true")->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DmpFitHelp)->Name("Spawn/dmp-fit --help")->UseRealTime()->Unit(benchmark::kMillisecond);
BENCHMARK(BM_DmpRunHelp)->Name("Spawn/dmp-run --help")->UseRealTime()->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
