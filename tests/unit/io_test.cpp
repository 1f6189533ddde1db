#include "dmptk/core/io.hpp"
#include "dmptk/core/error.hpp"
#include "dmptk/core/table_io.hpp"

#include <gtest/gtest.h>

#include <sys/stat.h>

#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <thread>

using namespace dmptk;
namespace fs = std::filesystem;

namespace {
fs::path scratch() {
  fs::path p = fs::temp_directory_path() / ("dmptk-io-" + std::to_string(::getpid()));
  fs::create_directories(p);
  return p;
}
std::string slurp(const fs::path& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}
}  // namespace

TEST(Io, LinesAcrossBufferBoundaries) {
  std::string text;
  for (int i = 0; i < 20000; ++i) text += std::to_string(i) + "\n";
  text += "last";
  Input in = Input::from_string(text, "mem");
  std::string_view line;
  int n = 0;
  while (in.next_line(line)) {
    if (n < 20000) {
      EXPECT_EQ(line, std::to_string(n));
    }
    ++n;
  }
  EXPECT_EQ(n, 20001);
  EXPECT_EQ(line, "last");
  EXPECT_EQ(in.line(), 20001);
}

TEST(Io, PipeTableIsAvailableBeforeEndOfInput) {
  // A coprocess must get each table as soon as its blank line arrives.
  int fds[2];
  ASSERT_EQ(::pipe(fds), 0);
  ASSERT_EQ(::write(fds[1], "t,x\n0,1\n\n", 9), 9);
  Input in = Input::from_fd(fds[0], "pipe");
  auto t = read_table(in);  // would hang if the reader waited for end of input
  ASSERT_TRUE(t);
  EXPECT_EQ(t->data(0, 1), 1.0);
  ::close(fds[1]);
  EXPECT_FALSE(read_table(in));
  ::close(fds[0]);
}

TEST(Io, AtomicOutputLeavesTargetUntilCommit) {
  fs::path dir = scratch();
  fs::path target = dir / "out.csv";
  { std::ofstream(target) << "old\n"; }
  {
    Output out = Output::open(target.string());
    out.write("new\n");
    out.flush();
    EXPECT_EQ(slurp(target), "old\n");
  }  // destroyed without commit
  EXPECT_EQ(slurp(target), "old\n");
  for (const auto& e : fs::directory_iterator(dir))
    EXPECT_EQ(e.path().filename(), "out.csv");  // no temp left
  {
    Output out = Output::open(target.string());
    out.write("new\n");
    out.commit();
  }
  EXPECT_EQ(slurp(target), "new\n");
  fs::remove_all(dir);
}

TEST(Io, MissingFileAndDirectoryAreDataErrors) {
  try {
    Input::open("/nonexistent/file.csv");
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(e.kind(), ErrorKind::data);
    EXPECT_EQ(std::string(e.what()),
              "/nonexistent/file.csv: cannot open: No such file or directory");
  }
  EXPECT_THROW(Input::open("/tmp"), Error);
  EXPECT_THROW(Output::open("/nonexistent-dir/x.csv"), Error);
}

TEST(Output, ADeviceIsWrittenInPlaceNotReplaced) {
  {
    Output out = Output::open("/dev/null");
    out.write("nothing\n");
    out.commit();
  }
  struct stat st {};
  ASSERT_EQ(::stat("/dev/null", &st), 0);
  EXPECT_TRUE(S_ISCHR(st.st_mode)) << "/dev/null is no longer a device";
}
