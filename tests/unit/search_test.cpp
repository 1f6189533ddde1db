// The learning layer's shared loop in process: the evaluation seam, the
// roll-out log (write, replay on resume), goal and budget, best kept.
#include "dmptk/learn/search.hpp"

#include "dmptk/core/checksum.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/io.hpp"
#include "dmptk/core/rng.hpp"

#include <gtest/gtest.h>

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>

using namespace dmptk;

namespace {

Dmp one_dof() {
  Dmp d;
  d.dofs = {"x"};
  d.y0 = Eigen::VectorXd::Zero(1);
  d.g = Eigen::VectorXd::Ones(1);
  d.w = Eigen::MatrixXd::Zero(3, 1);
  return d;
}

std::string error_of(const std::function<void()>& body) {
  try {
    body();
  } catch (const Error& e) {
    return e.what();
  }
  return "";
}

struct TempPath {
  std::string path;
  TempPath() {
    char name[] = "/tmp/dmptk-search-test.XXXXXX";
    const int fd = ::mkstemp(name);
    ::close(fd);
    ::unlink(name);
    path = name;
  }
  ~TempPath() { std::remove(path.c_str()); }
};

std::string read(const std::string& path) {
  std::ifstream in(path);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// outcome o = 2 p: the target o = 1 is at p = 0.5; error |2p - 1|.
FunctionEvaluation doubling() {
  return FunctionEvaluation({"o"}, [](const Eigen::VectorXd& p) { return Eigen::VectorXd(2 * p); });
}

}  // namespace

TEST(Search, ScoresKeepsTheBestAndStopsAtTheGoalOrTheBudget) {
  FunctionEvaluation world = doubling();
  Search::Options o;
  o.max_rollouts = 4;
  Search search(world, Target::from({{"o", 1}}), Goal(0.01), {"p"}, RolloutLog(), o);
  const Dmp dmp = one_dof();
  const Search::Trial a = search.roll_out(Eigen::VectorXd::Constant(1, 0.2), dmp, "a");
  EXPECT_DOUBLE_EQ(a.error, 0.6);
  EXPECT_DOUBLE_EQ(a.reward, std::exp(-0.6));
  EXPECT_FALSE(a.reached);
  search.roll_out(Eigen::VectorXd::Constant(1, 0.4), dmp, "b");  // error 0.2: the best
  search.roll_out(Eigen::VectorXd::Constant(1, 0.9), dmp, "c");  // error 0.8
  EXPECT_FALSE(search.done());
  EXPECT_DOUBLE_EQ(search.best().error, 0.2);
  EXPECT_DOUBLE_EQ(search.best().parameters[0], 0.4);
  search.roll_out(Eigen::VectorXd::Constant(1, 0.3), dmp, "d");
  EXPECT_TRUE(search.done());  // the budget
  EXPECT_EQ(search.rollouts(), 4);
  EXPECT_EQ(world.evaluations(), 4);
}

TEST(Search, TheFirstRolloutThatReachesTheGoalIsTheResult) {
  FunctionEvaluation world = doubling();
  Search search(world, Target::from({{"o", 1}}), Goal(0.1), {"p"}, RolloutLog(), {});
  const Dmp dmp = one_dof();
  search.roll_out(Eigen::VectorXd::Constant(1, 0.46), dmp, "");  // error 0.08: reached
  EXPECT_TRUE(search.done());
  EXPECT_TRUE(search.best().reached);
  EXPECT_DOUBLE_EQ(search.best().parameters[0], 0.46);
}

// A probe within the goal neither stops the search nor becomes its result.
TEST(Search, AProbeNeitherStopsTheSearchNorBecomesTheResult) {
  FunctionEvaluation world = doubling();
  Search search(world, Target::from({{"o", 1}}), Goal(0.1), {"p"}, RolloutLog(), {});
  const Dmp dmp = one_dof();
  search.roll_out(Eigen::VectorXd::Constant(1, 0.2), dmp, "");  // error 0.6
  const Search::Trial p =
      search.roll_out(Eigen::VectorXd::Constant(1, 0.5), dmp, "", Search::Role::probe);
  EXPECT_TRUE(p.reached);  // error 0: within the goal, but a probe
  EXPECT_FALSE(search.done());
  EXPECT_DOUBLE_EQ(search.best().error, 0.6);
  EXPECT_DOUBLE_EQ(search.best().parameters[0], 0.2);
  search.roll_out(Eigen::VectorXd::Constant(1, 0.48), dmp, "");  // error 0.04: reached
  EXPECT_TRUE(search.done());
  EXPECT_TRUE(search.best().reached);
  EXPECT_DOUBLE_EQ(search.best().parameters[0], 0.48);
}

// The stall rule: with N = 3 and F = 0.1, after roll-out k > 3 the search is
// done when best_k > 0.9 best_{k-3}. Errors 0.8, 0.6, 0.5, 0.45, 0.44, 0.43:
// best_4 = 0.45 <= 0.9 * 0.8, best_5 = 0.44 <= 0.9 * 0.6 = 0.54, best_6 = 0.43 <= 0.45 = 0.9 * 0.5,
// then 0.42 at roll-out 7 is above 0.9 * 0.45 = 0.405: stalled there.
TEST(Search, StallsWhenNRolloutsImproveTheBestByLessThanTheFraction) {
  FunctionEvaluation world = doubling();
  Search::Options o;
  o.stall = 3;
  o.stall_fraction = 0.1;
  Search search(world, Target::from({{"o", 1}}), Goal(0.01), {"p"}, RolloutLog(), o);
  const Dmp dmp = one_dof();
  int k = 0;
  for (const double e : {0.8, 0.6, 0.5, 0.45, 0.44, 0.43, 0.42}) {
    EXPECT_FALSE(search.done()) << "before roll-out " << k + 1;
    search.roll_out(Eigen::VectorXd::Constant(1, (1 - e) / 2), dmp, "");
    ++k;
    EXPECT_EQ(search.stalled(), k == 7) << "roll-out " << k;
  }
  EXPECT_TRUE(search.done());
  EXPECT_NEAR(search.best().error, 0.42, 1e-12);
  // An error that does not fall at all stalls at roll-out N + 1 exactly.
  FunctionEvaluation flat({"o"}, [](const Eigen::VectorXd&) { return Eigen::VectorXd::Zero(1); });
  Search::Options f;
  f.stall = 4;
  Search stuck(flat, Target::from({{"o", 1}}), Goal(0.01), {"p"}, RolloutLog(), f);
  while (!stuck.done()) stuck.roll_out(Eigen::VectorXd::Constant(1, 0), dmp, "");
  EXPECT_TRUE(stuck.stalled());
  EXPECT_EQ(stuck.rollouts(), 5);
}

TEST(Search, ToleranceGroupsAndSuccessColumn) {
  FunctionEvaluation world({"x", "y", "ok"}, [](const Eigen::VectorXd& p) {
    return Eigen::Vector3d(p[0], p[1], p[0] > 1 ? 1 : 0).eval();
  });
  const Target target = Target::from({{"x", 1}, {"y", 2}});
  Search tolerant(
      world, target,
      Goal(1e-9, "",
           {Goal::tolerance_group({"x"}, 0.1, target), Goal::tolerance_group({"y"}, 0.5, target)}),
      {"a", "b"}, RolloutLog(), {});
  EXPECT_TRUE(tolerant.roll_out(Eigen::Vector2d(1.05, 2.4), one_dof(), "").reached);
  Search succeeding(world, target, Goal(1e-9, "ok"), {"a", "b"}, RolloutLog(), {});
  EXPECT_FALSE(succeeding.roll_out(Eigen::Vector2d(0.9, 2), one_dof(), "").reached);
  EXPECT_TRUE(succeeding.roll_out(Eigen::Vector2d(1.1, 0), one_dof(), "").reached);
  EXPECT_EQ(error_of([&] { Goal::tolerance_group({"z"}, 0.1, target); }),
            "the tolerance: 'z' is not a column of the target");
}

TEST(Search, TheLogIsWrittenAndReplayedOnResume) {
  TempPath log;
  const Dmp dmp = one_dof();
  const std::vector<double> ps = {0.1, 0.3, 0.45};
  {
    FunctionEvaluation world = doubling();
    Search search(world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
                  RolloutLog::create(log.path, {"p"}, {{"tool", "test"}}), {});
    for (double p : ps) search.roll_out(Eigen::VectorXd::Constant(1, p), dmp, "");
  }
  std::string expected = "# kind=rollout-log\n# tool=test\nrollout,p.p,o,error,reward,check\n";
  for (std::size_t i = 0; i < ps.size(); ++i) {
    const double e = std::abs(2 * ps[i] - 1);
    const std::string row = std::to_string(i + 1) + "," + format_number(ps[i]) + "," +
                            format_number(2 * ps[i]) + "," + format_number(e) + "," +
                            format_number(std::exp(-e));
    expected += row + "," + std::to_string(cksum(row)) + "\n";
  }
  EXPECT_EQ(read(log.path), expected);
  // Resumed: the three are answered from the log, the fourth by the evaluation and appended.
  FunctionEvaluation world = doubling();
  Search search(world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
                RolloutLog::resume(log.path, {"p"}, {}), {});
  for (double p : ps)
    EXPECT_TRUE(search.roll_out(Eigen::VectorXd::Constant(1, p), dmp, "").replayed);
  EXPECT_EQ(world.evaluations(), 0);
  EXPECT_FALSE(search.roll_out(Eigen::VectorXd::Constant(1, 0.5), dmp, "").replayed);
  EXPECT_EQ(world.evaluations(), 1);
  EXPECT_TRUE(search.done());
  EXPECT_NE(read(log.path).find("\n4,0.5,1,0,1,4072018580\n"), std::string::npos);  // (cksum)
  // A run that asks for other parameters is not this log's.
  FunctionEvaluation other = doubling();
  Search wrong(other, Target::from({{"o", 1}}), Goal(0.01), {"p"},
               RolloutLog::resume(log.path, {"p"}, {}), {});
  EXPECT_NE(error_of([&] { wrong.roll_out(Eigen::VectorXd::Constant(1, 0.2), dmp, ""); })
                .find("roll-out 1 of the log was made with other parameters (p.p = 0.1, this run "
                      "asks for 0.2)"),
            std::string::npos);
}

// Two runs in one log (dmp-learn's stages): section "a" of parameter p, then
// section "b" of parameter u; each resumed run replays only its own section.
TEST(Search, ALogHoldsSectionsOfSeveralRunsEachReplayedAlone) {
  TempPath log;
  const Dmp dmp = one_dof();
  auto row = [](long n, double p) {
    const double e = std::abs(2 * p - 1);
    const std::string text = std::to_string(n) + "," + format_number(p) + "," +
                             format_number(2 * p) + "," + format_number(e) + "," +
                             format_number(std::exp(-e));
    return text + "," + std::to_string(cksum(text)) + "\n";
  };
  {
    FunctionEvaluation world = doubling();
    Search a(world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
             RolloutLog::create(log.path, {"p"}, {{"stage", "a"}}, "a"), {});
    a.roll_out(Eigen::VectorXd::Constant(1, 0.1), dmp, "");
    a.roll_out(Eigen::VectorXd::Constant(1, 0.2), dmp, "");
  }
  {
    FunctionEvaluation world = doubling();
    Search b(world, Target::from({{"o", 1}}), Goal(0.01), {"u"},
             RolloutLog::resume(log.path, {"u"}, {{"stage", "b"}}, "b"), {});
    EXPECT_FALSE(b.roll_out(Eigen::VectorXd::Constant(1, 0.3), dmp, "").replayed);
  }
  const std::string expected =
      "# section=a\n# kind=rollout-log\n# stage=a\nrollout,p.p,o,error,reward,check\n" +
      row(1, 0.1) + row(2, 0.2) +
      "# section=b\n# kind=rollout-log\n# stage=b\nrollout,p.u,o,error,reward,check\n" +
      row(1, 0.3);
  EXPECT_EQ(read(log.path), expected);
  // Each section replays its own roll-outs only.
  FunctionEvaluation again = doubling();
  Search a(again, Target::from({{"o", 1}}), Goal(0.01), {"p"},
           RolloutLog::resume(log.path, {"p"}, {}, "a"), {});
  EXPECT_TRUE(a.roll_out(Eigen::VectorXd::Constant(1, 0.1), dmp, "").replayed);
  EXPECT_TRUE(a.roll_out(Eigen::VectorXd::Constant(1, 0.2), dmp, "").replayed);
  // Section a is followed by b: it cannot grow.
  EXPECT_NE(error_of([&] {
              a.roll_out(Eigen::VectorXd::Constant(1, 0.4), dmp, "");
            }).find("its section a is followed by another"),
            std::string::npos);
  Search b(again, Target::from({{"o", 1}}), Goal(0.01), {"u"},
           RolloutLog::resume(log.path, {"u"}, {}, "b"), {});
  EXPECT_TRUE(b.roll_out(Eigen::VectorXd::Constant(1, 0.3), dmp, "").replayed);
  EXPECT_FALSE(b.roll_out(Eigen::VectorXd::Constant(1, 0.5), dmp, "").replayed);  // appended
  EXPECT_EQ(again.evaluations(), 2);  // a's refused roll-out (evaluated, not logged) and b's
  EXPECT_EQ(read(log.path), expected + row(2, 0.5));
  // A section begun but cut before its header is begun again.
  {
    std::ofstream out(log.path, std::ios::app);
    out << "# section=c\n# kind=rollout-log\n";
  }
  FunctionEvaluation third = doubling();
  Search c(third, Target::from({{"o", 1}}), Goal(0.01), {"v"},
           RolloutLog::resume(log.path, {"v"}, {}, "c"), {});
  c.roll_out(Eigen::VectorXd::Constant(1, 0.45), dmp, "");
  EXPECT_EQ(read(log.path),
            expected + row(2, 0.5) +
                "# section=c\n# kind=rollout-log\nrollout,p.v,o,error,reward,check\n" +
                row(1, 0.45));
}

TEST(Checksum, IsTheCrcOfPosixCksum) {
  // What `printf '%s' TEXT | cksum` prints (coreutils 9.1).
  EXPECT_EQ(cksum(""), 4294967295u);
  EXPECT_EQ(cksum("a"), 1220704766u);
  EXPECT_EQ(cksum("123456789"), 930766865u);
  EXPECT_EQ(cksum("1,0.5,2"), 4219892512u);
}

TEST(Search, ADamagedLogIsRefusedAtItsLine) {
  TempPath log;
  const Dmp dmp = one_dof();
  {
    FunctionEvaluation world = doubling();
    Search search(world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
                  RolloutLog::create(log.path, {"p"}, {{"tool", "test"}}), {});
    for (double p : {0.1, 0.3, 0.45, 0.2})
      search.roll_out(Eigen::VectorXd::Constant(1, p), dmp, "");
  }
  const std::string good = read(log.path);  // lines 1-2 metadata, 3 header, 4-7 rows
  const auto resumed = [&](const std::string& text) {
    std::ofstream(log.path, std::ios::trunc) << text;
    return error_of([&] { RolloutLog::resume(log.path, {"p"}, {}); });
  };
  EXPECT_EQ(resumed(good), "");
  // Every single-byte change of a row, and a blank line anywhere after the header.
  const std::size_t rows = good.find("rollout,");
  const std::size_t first_row = good.find('\n', rows) + 1;
  int refused = 0, changes = 0;
  for (std::size_t at = first_row; at < good.size(); ++at) {
    if (good[at] == '\n') continue;
    const long line = 4 + std::count(good.begin() + first_row, good.begin() + at, '\n');
    for (const char c : {'0', '7', ',', '.', 'x', ' '}) {
      if (c == good[at]) continue;
      std::string bad = good;
      bad[at] = c;
      ++changes;
      const std::string e = resumed(bad);
      refused += e.starts_with(log.path + ":" + std::to_string(line) + ": ");
      EXPECT_FALSE(e.empty()) << "byte " << at << " changed to " << c;
    }
  }
  EXPECT_EQ(refused, changes);
  for (const std::size_t line : {4, 5, 6, 7}) {
    std::size_t at = first_row;
    for (std::size_t l = 4; l < line; ++l) at = good.find('\n', at) + 1;
    std::string bad = good;
    bad.insert(at, "\n");
    EXPECT_EQ(resumed(bad), log.path + ":" + std::to_string(line) +
                                ": a blank line inside the log (the log is damaged)");
  }
  // The last line cut short by a kill (no newline) is no damage: it is dropped.
  EXPECT_EQ(resumed(good.substr(0, good.size() - 5)), "");
}

TEST(Search, ALogIsNeverOverwritten) {
  TempPath log;
  std::ofstream(log.path) << "x\n";
  EXPECT_NE(
      error_of([&] { RolloutLog::create(log.path, {"p"}, {}); }).find("exists: continue it with"),
      std::string::npos);
}

TEST(Evaluation, AFunctionsValuesAreChecked) {
  const Dmp dmp = one_dof();
  FunctionEvaluation short_one(
      {"a", "b"}, [](const Eigen::VectorXd&) { return Eigen::VectorXd::Zero(1).eval(); });
  Search s1(short_one, Target::from({{"a", 0}}), Goal(0.1), {"p"}, RolloutLog(), {});
  EXPECT_EQ(error_of([&] { s1.roll_out(Eigen::VectorXd::Zero(1), dmp, ""); }),
            "function: it returned 1 values for the 2 outcome columns");
  FunctionEvaluation nan(
      {"a"}, [](const Eigen::VectorXd&) { return Eigen::VectorXd::Constant(1, NAN).eval(); });
  Search s2(nan, Target::from({{"a", 0}}), Goal(0.1), {"p"}, RolloutLog(), {});
  EXPECT_EQ(error_of([&] { s2.roll_out(Eigen::VectorXd::Zero(1), dmp, ""); }),
            "function: its outcome 'a' is nan, not a finite number");
  EXPECT_EQ(error_of([] {
              FunctionEvaluation({"a", "a"}, FunctionEvaluation::OfParameters{});
            }),
            "the outcome names column 'a' twice");
  EXPECT_EQ(error_of([] { FunctionEvaluation({"a"}, FunctionEvaluation::OfParameters{}); }),
            "an evaluation needs a function to call (it is empty)");
  EXPECT_EQ(error_of([] { FunctionEvaluation({"a"}, FunctionEvaluation::OfTrajectory{}); }),
            "an evaluation needs a function to call (it is empty)");
}

TEST(Evaluation, TheTargetMustBeInTheOutcome) {
  FunctionEvaluation world = doubling();
  Search search(world, Target::from({{"q", 1}}), Goal(0.1), {"p"}, RolloutLog(), {});
  EXPECT_EQ(error_of([&] { search.roll_out(Eigen::VectorXd::Zero(1), one_dof(), ""); }),
            "the target: the environment's outcome has no column 'q' (it has o)");
}

// Library messages name the caller's parameters by their meaning; a tool
// renders them as its options (cli::shown; see cli_test).
TEST(Error, ParametersAreNamedByTheirMeaning) {
  EXPECT_EQ(error_of([] {
              Target::from({{"x", 1}, {"x", 2}});
            }),
            "the target names column 'x' twice");
  try {
    Target::from({{"x", 1}, {"x", 2}});
  } catch (const Error& e) {
    EXPECT_EQ(render(e.message(), [](std::string_view key,
                                     std::string_view) { return "--" + std::string(key); }),
              "--target names column 'x' twice");
  }
}

namespace {
std::vector<Search::Candidate> candidates(const std::vector<double>& ps) {
  std::vector<Search::Candidate> c;
  for (double p : ps) c.push_back({Eigen::VectorXd::Constant(1, p), one_dof(), "c"});
  return c;
}
}  // namespace

// A batch is its roll-outs one by one, up to the goal or the budget; the log is the same.
TEST(Search, ABatchIsItsRolloutsOneByOneUntilTheSearchIsDone) {
  const std::vector<double> ps = {0.2, 0.4, 0.5, 0.9};  // the third reaches o = 1
  for (const long budget : {2L, 10L}) {
    TempPath one_log, batch_log;
    FunctionEvaluation one_world = doubling(), batch_world = doubling();
    Search::Options o;
    o.max_rollouts = budget;
    Search one(one_world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
               RolloutLog::create(one_log.path, {"p"}, {}), o);
    Search batch(batch_world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
                 RolloutLog::create(batch_log.path, {"p"}, {}), o);
    std::vector<Search::Trial> expected;
    for (const Search::Candidate& c : candidates(ps)) {
      if (one.done()) break;
      expected.push_back(one.roll_out(c.parameters, c.dmp, c.what));
    }
    const std::vector<Search::Trial> trials = batch.roll_out_batch(candidates(ps));
    ASSERT_EQ(trials.size(), budget == 2 ? 2u : 3u);
    ASSERT_EQ(trials.size(), expected.size());
    for (std::size_t i = 0; i < trials.size(); ++i) {
      EXPECT_EQ(trials[i].error, expected[i].error);
      EXPECT_EQ(trials[i].reached, expected[i].reached);
    }
    EXPECT_TRUE(batch.done());
    EXPECT_EQ(batch.rollouts(), one.rollouts());
    EXPECT_EQ(batch.best().error, one.best().error);
    EXPECT_EQ(read(batch_log.path), read(one_log.path));
    EXPECT_TRUE(batch.roll_out_batch(candidates(ps)).empty());  // done: no more
  }
}

// The roll-outs before a failure are kept (and logged), then the failure is the error.
TEST(Search, ABatchFailsAtItsFirstFailureAfterKeepingThoseBefore) {
  TempPath log;
  FunctionEvaluation world({"o"}, [](const Eigen::VectorXd& p) -> Eigen::VectorXd {
    if (p[0] > 0.6) throw_data("world", "it broke");
    return 2 * p;
  });
  Search search(world, Target::from({{"o", 1}}), Goal(0.01), {"p"},
                RolloutLog::create(log.path, {"p"}, {}), {});
  EXPECT_EQ(error_of([&] {
              search.roll_out_batch(candidates({0.1, 0.2, 0.7, 0.3}));
            }),
            "world: it broke");
  EXPECT_EQ(search.rollouts(), 2);
  const std::string logged = read(log.path);
  EXPECT_EQ(std::count(logged.begin(), logged.end(), '\n'), 2 + 2);  // its header, two rows
  // Resumed: the logged two are replayed, the rest evaluated.
  FunctionEvaluation fine = doubling();
  Search resumed(fine, Target::from({{"o", 1}}), Goal(0.01), {"p"},
                 RolloutLog::resume(log.path, {"p"}, {}), {});
  const std::vector<Search::Trial> trials = resumed.roll_out_batch(candidates({0.1, 0.2, 0.3}));
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_TRUE(trials[0].replayed && trials[1].replayed && !trials[2].replayed);
  EXPECT_EQ(fine.evaluations(), 1);
  EXPECT_DOUBLE_EQ(trials[2].error, 0.4);
}

namespace {

// A noisy closed-form world: o_i = 2 p + sigma n_i (i = 1, 2), n_i standard normal drawn from
// the roll-out's own stream (its number), as an environment draws its noise per roll-out.
class NoisyDoubling final : public Evaluation {
 public:
  explicit NoisyDoubling(double sigma) : sigma_(sigma) {}
  Eigen::VectorXd evaluate(const Movement& m) override {
    numbers.push_back(m.number);
    Rng rng(stream_seed(17, static_cast<std::uint64_t>(m.number)));
    Eigen::VectorXd o(2);
    o[0] = 2 * m.parameters[0] + sigma_ * rng.normal();
    o[1] = 2 * m.parameters[0] + sigma_ * rng.normal();
    return o;
  }
  const std::vector<std::string>& outcome_columns() const override { return columns_; }
  std::string name() const override { return "noisy"; }
  std::vector<long> numbers;  // of the roll-outs made, in order

 private:
  double sigma_;
  std::vector<std::string> columns_ = {"a", "b"};
};

Search::Options repeating(long repeats, long budget) {
  Search::Options o;
  o.repeats = repeats;
  o.max_rollouts = budget;
  return o;
}

}  // namespace

// The mean of N executions is off the noise-free outcome by sigma sqrt(2 / N) (root mean square
// over two columns), and the spread reported estimates just that: both fall as 1 / sqrt(N).
TEST(Search, RepeatsAverageNExecutionsAndTheSpreadFallsAsOneOverSqrtN) {
  const double sigma = 0.1;
  const int movements = 400;
  std::vector<double> rms;
  for (const long n : {4L, 16L, 64L}) {
    NoisyDoubling world(sigma);
    Search search(world, Target::from({{"a", 1}, {"b", 1}}), Goal(1e-9), {"p"}, RolloutLog(),
                  repeating(n, n * movements));
    double squares = 0, spreads = 0;
    for (int k = 0; k < movements; ++k) {
      const Search::Trial t = search.roll_out(Eigen::VectorXd::Constant(1, 0.5), one_dof(), "");
      ASSERT_EQ(t.executions, n);
      EXPECT_DOUBLE_EQ(t.error, std::hypot(t.outcome[0] - 1, t.outcome[1] - 1));
      squares += t.error * t.error;
      spreads += t.spread * t.spread;
    }
    EXPECT_EQ(search.rollouts(), n * movements);
    ASSERT_EQ(world.numbers.size(), static_cast<std::size_t>(n * movements));
    for (std::size_t i = 0; i < world.numbers.size(); ++i)  // each execution a roll-out
      EXPECT_EQ(world.numbers[i], static_cast<long>(i + 1));
    const double expected = 2 * sigma * sigma / static_cast<double>(n);
    // 800 squared normals: the mean square is within 5 % (one sd) of its expectation; 15 % is 3 sd
    EXPECT_NEAR(squares / movements / expected, 1, 0.15) << n;
    EXPECT_NEAR(spreads / movements / expected, 1, 0.15) << n;  // s^2 / N is unbiased
    rms.push_back(std::sqrt(squares / movements));
  }
  EXPECT_NEAR(rms[0] / rms[1], 2, 0.3);  // sqrt(16 / 4)
  EXPECT_NEAR(rms[1] / rms[2], 2, 0.3);
}

// Each execution is logged with its own number; the columns repeat, mean_error and spread
// follow the movement's mean so far; a batch is the same roll-outs as one by one, and the
// budget counts executions (the last movement's cut short).
TEST(Search, RepeatsAreLoggedEachAndABatchIsTheSameAsOneByOne) {
  const Target target = Target::from({{"a", 1}, {"b", 1}});
  TempPath one_log, batch_log;
  NoisyDoubling one_world(0.1), batch_world(0.1);
  Search one(one_world, target, Goal(1e-9), {"p"}, RolloutLog::create(one_log.path, {"p"}, {}),
             repeating(3, 7));
  Search batch(batch_world, target, Goal(1e-9), {"p"},
               RolloutLog::create(batch_log.path, {"p"}, {}), repeating(3, 7));
  std::vector<Search::Trial> expected;
  for (const Search::Candidate& c : candidates({0.2, 0.4, 0.5, 0.9}))
    if (!one.done()) expected.push_back(one.roll_out(c.parameters, c.dmp, c.what));
  const std::vector<Search::Trial> trials = batch.roll_out_batch(candidates({0.2, 0.4, 0.5, 0.9}));
  ASSERT_EQ(trials.size(), 3u);
  ASSERT_EQ(expected.size(), 3u);
  EXPECT_EQ(trials[2].executions, 1);  // 3 + 3 + 1 = 7
  EXPECT_EQ(trials[2].spread, 0);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(trials[i].error, expected[i].error);
    EXPECT_EQ(trials[i].spread, expected[i].spread);
  }
  EXPECT_EQ(read(batch_log.path), read(one_log.path));
  // The log: 7 rows, each execution's own outcome and error, and the mean's so far.
  std::istringstream text(read(one_log.path));
  std::vector<std::vector<std::string>> rows;
  for (std::string line; std::getline(text, line);)
    if (line[0] != '#') rows.push_back(split_commas(line));
  ASSERT_EQ(rows.size(), 8u);
  EXPECT_EQ(rows[0], (std::vector<std::string>{"rollout", "p.p", "a", "b", "error", "reward",
                                               "repeat", "mean_error", "spread", "check"}));
  Eigen::VectorXd sum = Eigen::VectorXd::Zero(2);
  for (int r = 1; r <= 3; ++r) {
    const std::vector<std::string>& row = rows[static_cast<std::size_t>(r)];
    EXPECT_EQ(row[0], std::to_string(r));
    EXPECT_EQ(row[6], std::to_string(r));
    const double a = std::stod(row[2]), b = std::stod(row[3]);
    EXPECT_NEAR(std::stod(row[4]), std::hypot(a - 1, b - 1), 1e-12);
    sum += Eigen::Vector2d(a, b);
    const Eigen::VectorXd mean = sum / r;
    EXPECT_NEAR(std::stod(row[7]), std::hypot(mean[0] - 1, mean[1] - 1), 1e-12);
  }
  EXPECT_EQ(std::stod(rows[3][7]), expected[0].error);
  EXPECT_EQ(std::stod(rows[3][8]), expected[0].spread);
  EXPECT_EQ(rows[7][6], "1");  // the third movement's one execution
}

// Resumed with the same repeats, every execution is replayed; with others, the log is refused.
TEST(Search, ARepeatedRunResumesAndRefusesOtherRepeats) {
  const Target target = Target::from({{"a", 1}, {"b", 1}});
  TempPath log;
  std::vector<Search::Trial> first;
  {
    NoisyDoubling world(0.1);
    Search search(world, target, Goal(1e-9), {"p"}, RolloutLog::create(log.path, {"p"}, {}),
                  repeating(2, 100));
    first = search.roll_out_batch(candidates({0.2, 0.4}));
  }
  NoisyDoubling again(0.1);
  Search resumed(again, target, Goal(1e-9), {"p"}, RolloutLog::resume(log.path, {"p"}, {}),
                 repeating(2, 100));
  const std::vector<Search::Trial> trials = resumed.roll_out_batch(candidates({0.2, 0.4, 0.5}));
  ASSERT_EQ(trials.size(), 3u);
  EXPECT_TRUE(trials[0].replayed && trials[1].replayed && !trials[2].replayed);
  EXPECT_EQ(trials[1].error, first[1].error);
  EXPECT_EQ(trials[1].spread, first[1].spread);
  EXPECT_EQ(again.numbers, (std::vector<long>{5, 6}));
  for (const long repeats : {1L, 3L}) {
    NoisyDoubling other(0.1);
    Search wrong(other, target, Goal(1e-9), {"p"}, RolloutLog::resume(log.path, {"p"}, {}),
                 repeating(repeats, 100));
    const std::string e = error_of([&] { wrong.roll_out_batch(candidates({0.2, 0.2, 0.4})); });
    EXPECT_NE(e.find(repeats == 1 ? "roll-out 1 of the log was made with repeated executions"
                                  : "roll-out 3 of the log is execution 1 of its movement, this "
                                    "run's 3"),
              std::string::npos)
        << e;
  }
}
