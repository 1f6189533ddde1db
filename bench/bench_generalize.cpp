// Stage 1 at the speed of a query (issue 4's targets): a query against the
// shipped 4-example throwing database <= 1 ms, hyperparameter fitting
// included (the database's cache keeps them); a query against a synthetic
// 10,000-example database with --neighbours 32 <= 10 ms. Each iteration does
// what one dmp-generalize run does after start-up: read the index, take the
// cached summaries and hyperparameters, build the generalizer, answer.
#include "bench_util.hpp"

#include "dmptk/core/rng.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/generalize/database.hpp"
#include "dmptk/generalize/example_cache.hpp"
#include "dmptk/generalize/generalize.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <string>

namespace fs = std::filesystem;
using namespace dmptk;

namespace {

std::string data_dir() {
  const char* d = std::getenv("DMPTK_DATA_DIR");
  return d ? d : DMPTK_BENCH_DATA_DIR;
}

GeneralizeOptions options() {
  GeneralizeOptions o;
  o.fit.constants.forcing_scale = ForcingScale::amplitude;
  return o;
}

// A copy of the shipped database in a scratch directory (its cache is then ours).
std::string scratch_copy(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("dmptk-bench-" + name);
  fs::remove_all(dir);
  fs::copy(data_dir() + "/" + name, dir, fs::copy_options::recursive);
  fs::remove_all(dir / "cache");
  return dir.string();
}

// 10,000 examples: minimum-jerk reaches of 3 DOF, 1 s at 50 Hz, whose
// amplitudes and durations depend smoothly on a 2-D query. Written directly
// (dmp-db add would fsync 10,000 times); the index as dmp-db writes it.
std::string synthetic_database(int count) {
  const fs::path dir = fs::temp_directory_path() / "dmptk-bench-synthetic";
  if (fs::exists(dir / "index.csv")) {
    DatabaseIndex index = Database::read_index(dir.string());
    if (static_cast<int>(index.ids.size()) == count) return dir.string();
  }
  fs::remove_all(dir);
  Database::init(dir.string(), {"x", "y"});
  Rng rng(10000);
  DatabaseIndex index;
  index.query_names = {"x", "y"};
  index.dofs = {"a", "b", "c"};
  index.queries.resize(count, 2);
  for (int k = 0; k < count; ++k) {
    const double x = 1.5 + 2 * rng.uniform(), y = 0.5 * rng.uniform();
    const int n = 51;
    const double duration = 0.8 + 0.1 * x;
    Table t;
    t.set_meta("kind", "trajectory");
    t.set_meta("release", 0.45 + 0.02 * y);
    t.columns = {"t", "a", "b", "c"};
    t.data.resize(n, 4);
    for (int i = 0; i < n; ++i) {
      const double u = static_cast<double>(i) / (n - 1), s = u * u * u * (10 - 15 * u + 6 * u * u);
      t.data.row(i) << u * duration, 0.1 + 0.3 * x * s, -0.2 + 0.5 * y * s,
          0.3 * std::sin(x + y) * s + 0.05 * s;
    }
    Output out = Output::open(Database::example_path(dir.string(), k + 1));
    write_table(out, t);
    out.commit();
    index.ids.push_back(k + 1);
    index.queries.row(k) << x, y;
  }
  index.revision = count;
  index.next_id = count + 1;
  Output out = Output::open(dir.string() + "/index.csv");
  write_table(out, index.to_table());
  out.commit();
  return dir.string();
}

void query_once(const std::string& db, const Eigen::VectorXd& q, int neighbours) {
  DatabaseLock lock(db, false);
  DatabaseModel model(db, options());
  std::vector<std::string> warnings;
  const Generalizer& g = model.for_query(q, neighbours, warnings);
  benchmark::DoNotOptimize(g.query(q).dmp.w.data());
}

void BM_Query4(benchmark::State& state) {
  const std::string db = scratch_copy("throw-db");
  const bool warm = state.range(0) != 0;
  const Eigen::Vector2d q(2.5, 0.25);
  if (warm) query_once(db, q, 0);  // fills the cache
  const long before = dmptk_bench::minor_faults();
  for (auto _ : state) {
    if (!warm) {
      state.PauseTiming();
      fs::remove_all(fs::path(db) / "cache");
      state.ResumeTiming();
    }
    query_once(db, q, 0);
  }
  dmptk_bench::count_faults(state, before);
  state.SetLabel(warm ? "4 examples, cache warm (summaries and hyperparameters)"
                      : "4 examples, no cache: summaries and hyperparameters computed");
  fs::remove_all(db);
}
BENCHMARK(BM_Query4)->Name("Generalize/throw-db")->Arg(1)->Arg(0)->Unit(benchmark::kMicrosecond);

void BM_Query10k(benchmark::State& state) {
  const std::string db = synthetic_database(10000);
  {  // warm the cache: every example's summary and the hyperparameters
    DatabaseLock lock(db, false);
    DatabaseModel model(db, options());
    ExampleCache cache(db, options().fit, options().gp);
    const DatabaseIndex index = Database::read_index(db);
    for (std::size_t k = 0; k < index.ids.size(); ++k)
      cache.summary(index.ids[k], index.queries.row(static_cast<Eigen::Index>(k)).transpose());
  }
  Rng rng(1);
  const long before = dmptk_bench::minor_faults();
  for (auto _ : state) {
    const Eigen::Vector2d q(1.6 + 1.8 * rng.uniform(), 0.05 + 0.4 * rng.uniform());
    query_once(db, q, static_cast<int>(state.range(0)));
  }
  dmptk_bench::count_faults(state, before);
  state.SetLabel("10,000 examples, --neighbours " + std::to_string(state.range(0)) +
                 ", cache warm, random queries");
}
BENCHMARK(BM_Query10k)->Name("Generalize/synthetic-10k")->Arg(32)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
