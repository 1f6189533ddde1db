#include "dmptk/generalize/database.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/table_io.hpp"
#include "dmptk/generalize/example_cache.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

using namespace dmptk;
namespace fs = std::filesystem;

namespace {

struct TempDir {
  fs::path path;
  TempDir() {
    char pattern[] = "/tmp/dmptk-db-test.XXXXXX";
    path = ::mkdtemp(pattern);
  }
  ~TempDir() { fs::remove_all(path); }
};

Table trajectory(const std::string& dofs, double scale) {
  Input in =
      Input::from_string("# kind=trajectory\n# release=0.5\nt," + dofs + "\n0,0,0\n0.5," +
                             std::to_string(scale) + ",1\n1," + std::to_string(2 * scale) + ",2\n",
                         "example");
  return read_one_table(in);
}

}  // namespace

TEST(Database, InitAddListRemove) {
  TempDir tmp;
  const std::string db = (tmp.path / "db").string();
  Database::init(db, {"x", "y"});
  EXPECT_TRUE(Database::check(db).empty());
  EXPECT_EQ(Database::add(db, Eigen::Vector2d(2, 0), trajectory("a,b", 1)), 1);
  EXPECT_EQ(Database::add(db, Eigen::Vector2d(1.5, 0.5), trajectory("a,b", 2)), 2);
  EXPECT_EQ(Database::add(db, Eigen::Vector2d(3.5, 0), trajectory("a,b", 3)), 3);
  DatabaseIndex index = Database::read_index(db);
  EXPECT_EQ(index.ids, (std::vector<long>{1, 2, 3}));
  EXPECT_EQ(index.dofs, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(index.queries(1, 1), 0.5);
  // The stored example is the table added.
  const Trajectory t = Database::load_example(db, 2);
  EXPECT_EQ(t.y(2, 0), 4);
  Database::remove(db, {2});
  index = Database::read_index(db);
  EXPECT_EQ(index.ids, (std::vector<long>{1, 3}));
  EXPECT_FALSE(fs::exists(Database::example_path(db, 2)));
  EXPECT_EQ(Database::add(db, Eigen::Vector2d(0, 0), trajectory("a,b", 1)),
            4);  // ids are not reused
  EXPECT_TRUE(Database::check(db).empty());
}

TEST(Database, ChangesThatWouldBreakItAreRefused) {
  TempDir tmp;
  const std::string db = (tmp.path / "db").string();
  Database::init(db, {"x"});
  EXPECT_THROW(Database::init(db, {"x"}), Error);  // not empty
  Database::add(db, Eigen::VectorXd::Constant(1, 1), trajectory("a,b", 1));
  EXPECT_THROW(Database::add(db, Eigen::Vector2d(1, 2), trajectory("a,b", 1)),
               Error);  // query dimension
  EXPECT_THROW(Database::add(db, Eigen::VectorXd::Constant(1, 2), trajectory("a,c", 1)),
               Error);  // DOFs
  EXPECT_THROW(Database::remove(db, {7}), Error);
  EXPECT_EQ(Database::read_index(db).ids.size(), 1u);
  EXPECT_THROW(Database::init((tmp.path / "q").string(), {"x", "x"}), Error);
  EXPECT_THROW(Database::read_index((tmp.path / "none").string()), Error);
}

TEST(Database, CheckExplainsEachInconsistency) {
  TempDir tmp;
  const std::string db = (tmp.path / "db").string();
  Database::init(db, {"x"});
  for (int k = 1; k <= 3; ++k)
    Database::add(db, Eigen::VectorXd::Constant(1, k), trajectory("a,b", k));
  // An orphan example (an interrupted add) and a stale temporary file are not inconsistencies.
  std::ofstream(Database::example_path(db, 9)) << "# kind=trajectory\nt,a,b\n0,0,0\n1,1,1\n";
  std::ofstream(db + "/.index.csv.tmp.abc123") << "partial";
  EXPECT_TRUE(Database::check(db).empty());
  fs::remove(Database::example_path(db, 2));
  std::ofstream(Database::example_path(db, 3)) << "# kind=trajectory\nt,a,c\n0,0,0\n1,1,1\n";
  const std::vector<std::string> problems = Database::check(db);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("2.csv: missing"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("degrees of freedom a,c differ from a,b"), std::string::npos)
      << problems[1];
  // Duplicate ids and a broken index.
  std::ofstream(db + "/index.csv") << "# kind=db-index\n# query=x\nid,x\n1,1\n1,2\n";
  ASSERT_EQ(Database::check(db).size(), 1u);
  EXPECT_NE(Database::check(db)[0].find("duplicate id 1"), std::string::npos);
  std::ofstream(db + "/index.csv") << "# kind=db-index\n# query=x,y\nid,x\n1,1\n";
  EXPECT_NE(Database::check(db)[0].find("columns must be id,x,y"), std::string::npos);
}

TEST(Database, TheCacheIsUsedOnlyWhileTheExampleIsUnchanged) {
  TempDir tmp;
  const std::string db = (tmp.path / "db").string();
  Database::init(db, {"x"});
  Database::add(db, Eigen::VectorXd::Constant(1, 1), trajectory("a,b", 1));
  FitOptions fit;
  fit.basis = 2;
  ExampleCache cache(db, fit, GpOptions{});
  const ExampleSummary first = cache.summary(1, Eigen::VectorXd::Constant(1, 1));
  EXPECT_TRUE(fs::exists(cache.directory() + "/1.bin"));
  EXPECT_EQ(cache.summary(1, Eigen::VectorXd::Constant(1, 1)).g, first.g);
  // Rewritten by hand (another size): the summary is recomputed from the new file.
  std::ofstream(Database::example_path(db, 1))
      << "# kind=trajectory\nt,a,b\n0,0,0\n0.5,5,1\n1,10.5,2\n";
  EXPECT_EQ(cache.summary(1, Eigen::VectorXd::Constant(1, 1)).g[0], 10.5);
  // Hyperparameters only for the revision and ids they were stored with.
  GpHyperparameters h;
  h.length = Eigen::VectorXd::Constant(1, 0.7);
  cache.store(3, {1}, {{"tau", h}});
  ASSERT_TRUE(cache.hyperparameters(3, {1}).has_value());
  EXPECT_EQ(cache.hyperparameters(3, {1})->front().second.length[0], 0.7);
  EXPECT_FALSE(cache.hyperparameters(4, {1}).has_value());
  EXPECT_FALSE(cache.hyperparameters(3, {1, 2}).has_value());
}
