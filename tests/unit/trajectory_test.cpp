#include "dmptk/core/trajectory.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/table_io.hpp"
#include "test_tables.hpp"

#include <gtest/gtest.h>

using namespace dmptk;

namespace {
using test_support::parse_table;
std::string error_of(const std::string& text) {
  return test_support::error_of(text, [](const Table& t) { trajectory_from_table(t); });
}
}  // namespace

TEST(Trajectory, DerivativeColumnsAreMatchedToTheirDofsInAnyOrder) {
  Trajectory tr = trajectory_from_table(
      parse_table("# kind=trajectory\n# "
                  "release=0.5\nydd.b,t,a,yd.b,b,yd.a,ydd.a\n1,0,2,3,4,5,6\n7,1,8,9,10,11,12\n"));
  EXPECT_EQ(tr.dofs, (std::vector<std::string>{"a", "b"}));
  EXPECT_EQ(tr.t, Eigen::Vector2d(0, 1));
  EXPECT_EQ(tr.y(1, 0), 8);
  EXPECT_EQ(tr.y(1, 1), 10);
  EXPECT_EQ(tr.yd(0, 0), 5);
  EXPECT_EQ(tr.yd(0, 1), 3);
  EXPECT_EQ(tr.ydd(1, 0), 12);
  EXPECT_EQ(tr.ydd(1, 1), 7);
  ASSERT_EQ(tr.metadata.size(), 1u);  // kind is not carried
  EXPECT_EQ(tr.metadata[0].first, "release");
}

TEST(Trajectory, TableRoundTrip) {
  Trajectory tr = trajectory_from_table(parse_table("t,x,yd.x\n0,1,2\n0.5,3,4\n"));
  Table back = trajectory_to_table(tr);
  EXPECT_EQ(back.meta("kind"), "trajectory");
  EXPECT_EQ(back.columns, (std::vector<std::string>{"t", "x", "yd.x"}));
  EXPECT_EQ(back.data(1, 2), 4);
}

TEST(Trajectory, ErrorsNameTheTable) {
  EXPECT_EQ(error_of("x,y\n0,1\n1,2\n"), "in:1: a trajectory needs a t column (time in seconds)");
  EXPECT_EQ(error_of("t,x\n0,1\n"), "in:1: a trajectory needs at least 2 samples, this one has 1");
  EXPECT_EQ(error_of("t\n0\n1\n"),
            "in:1: a trajectory needs at least one degree-of-freedom column besides t");
  EXPECT_EQ(error_of("t,x,yd.y\n0,1,2\n1,2,3\n"), "in:1: column yd.y has no position column 'y'");
  EXPECT_EQ(error_of("t,x,y,yd.x\n0,1,2,3\n1,2,3,4\n"),
            "in:1: derivative columns yd.* are given for some DOFs but not for 'y'");
  EXPECT_EQ(error_of("# kind=dmp\nt,x\n0,1\n1,2\n"),
            "in:2: expected a table of kind=trajectory, got kind=dmp");
}
