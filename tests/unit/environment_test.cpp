// The learner's side of the roll-out protocol: a soak of 100,000 roll-outs
// through one coprocess (memory and file descriptors must not grow), and
// environments started and stopped many times (none left behind).
#include "dmptk/learn/environment.hpp"
#include "dmptk/core/error.hpp"

#include <gtest/gtest.h>

#include <dirent.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <fstream>

namespace dmptk {
namespace {

long open_descriptors() {
  long n = 0;
  if (DIR* d = ::opendir("/proc/self/fd")) {
    while (const dirent* e = ::readdir(d))
      if (e->d_name[0] != '.') ++n;
    ::closedir(d);
  }
  return n;
}

long resident_kib() {
  std::ifstream statm("/proc/self/statm");
  long size = 0, resident = 0;
  statm >> size >> resident;
  return resident * (::sysconf(_SC_PAGESIZE) / 1024);
}

Table small_trajectory() {
  Table t;
  t.columns = {"t", "x"};
  t.data.resize(3, 2);
  t.data << 0, 0, 0.01, 0.5, 0.02, 1;
  return t;
}

// Answers "x" as its header, then a row "1" for every table (at its blank line).
const char* echo_env = "sed -u -n -e '1i x' -e '/^$/c 1'";

TEST(Environment, SoakOf100000Rollouts) {
  Environment env(echo_env, 10);
  const Table trajectory = small_trajectory();
  for (int i = 0; i < 1000; ++i)
    ASSERT_EQ(env.roll_out(trajectory)[0], 1);  // warm: buffers at their size
  const long fds = open_descriptors(), rss = resident_kib();
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 100000; ++i) ASSERT_EQ(env.roll_out(trajectory)[0], 1);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const long grown = resident_kib() - rss;
  std::printf(
      "100000 roll-outs in %.2f s (%.1f us each); resident memory %+ld KiB, descriptors %ld -> "
      "%ld\n",
      seconds, seconds * 10, grown, fds, open_descriptors());
  EXPECT_EQ(open_descriptors(), fds);
  EXPECT_EQ(env.rollouts(), 101000);
#if !defined(__SANITIZE_ADDRESS__)
  EXPECT_LT(grown, 1024);  // (AddressSanitizer's quarantine keeps freed memory resident)
#endif
}

TEST(Environment, StartedAndStoppedManyTimesLeavesNothing) {
  const long fds = open_descriptors();
  const Table trajectory = small_trajectory();
  for (int i = 0; i < 100; ++i) {
    Environment env(echo_env, 10);
    ASSERT_EQ(env.roll_out(trajectory)[0], 1);
  }
  EXPECT_EQ(open_descriptors(), fds);
  int status;
  EXPECT_EQ(::waitpid(-1, &status, WNOHANG), -1);  // no child left, not even a zombie
}

TEST(Environment, ItsDeathIsAnErrorNamingIt) {
  Environment env("exit 3", 10);
  try {
    env.roll_out(small_trajectory());
    FAIL();
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("environment 'exit 3'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("status 3"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace dmptk
