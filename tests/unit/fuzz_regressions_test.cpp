// Replays every file of fuzz/regressions/<target>/ through the reader that
// libFuzzer target drives, with the same calls (fuzz/fuzz_readers.hpp): each
// input must be read or rejected with dmptk::Error, nothing else (no other
// exception; under `make test` no sanitizer report either).
#include "../../fuzz/fuzz_readers.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <map>

#if defined(__SANITIZE_ADDRESS__)
#define DMPTK_HAVE_LSAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define DMPTK_HAVE_LSAN 1
#endif
#endif
#ifdef DMPTK_HAVE_LSAN
#include <sanitizer/lsan_interface.h>
#endif

namespace fs = std::filesystem;

namespace {

const fs::path regressions = fs::path(DMPTK_SOURCE_DIR) / "fuzz" / "regressions";

void replay(const std::string& target, const std::function<void(std::string_view)>& read) {
  const fs::path dir = regressions / target;
  ASSERT_TRUE(fs::is_directory(dir)) << dir;
  int files = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    if (!entry.is_regular_file()) continue;
    std::ifstream file(entry.path(), std::ios::binary);
    const std::string data{std::istreambuf_iterator<char>(file), std::istreambuf_iterator<char>()};
    ++files;
    try {
      read(data);
    } catch (const dmptk::Error& e) {
      // expected for bad input
    } catch (const std::exception& e) {
      ADD_FAILURE() << entry.path() << ": not a dmptk::Error: " << e.what();
    } catch (...) {
      ADD_FAILURE() << entry.path() << ": an exception that is not a dmptk::Error";
    }
  }
  EXPECT_GT(files, 0) << "no regression files in " << dir;
}

}  // namespace

TEST(FuzzRegressions, TableText) { replay("fuzz_table_text", dmptk_fuzz::table_text); }
TEST(FuzzRegressions, TableBinary) { replay("fuzz_table_binary", dmptk_fuzz::table_binary); }
TEST(FuzzRegressions, TableRoundtrip) {
  replay("fuzz_table_roundtrip", dmptk_fuzz::table_roundtrip);
}
TEST(FuzzRegressions, DbIndex) { replay("fuzz_db_index", dmptk_fuzz::db_index); }
TEST(FuzzRegressions, Urdf) {
#ifdef DMPTK_HAVE_LSAN
  // urdfdom leaks the links of some rejected documents (fuzz/README.md,
  // "Findings"): not dmptk's memory, so not reported here.
  __lsan::ScopedDisabler no_leak_check;
#endif
  replay("fuzz_urdf", dmptk_fuzz::urdf);
}
TEST(FuzzRegressions, Mjcf) {
#ifdef DMPTK_HAVE_LSAN
  __lsan::ScopedDisabler no_leak_check;  // urdfdom's leaks, as in Urdf
#endif
  replay("fuzz_mjcf", dmptk_fuzz::mjcf);
}
// fuzz_mjcf's seeds and regressions must hold a URDF that goes all the way
// through the throw (the shipped PA-10): copies made before its URDF had
// inertials were all rejected before MuJoCo, so the fuzzer never reached
// the simulation (fuzz/README.md, finding 4).
TEST(FuzzRegressions, MjcfSeedsReachTheSimulation) {
#ifdef DMPTK_HAVE_LSAN
  __lsan::ScopedDisabler no_leak_check;  // urdfdom's leaks, as in Urdf
#endif
  for (const fs::path& dir :
       {regressions / "fuzz_mjcf", fs::path(DMPTK_SOURCE_DIR) / "fuzz" / "corpus" / "fuzz_mjcf"}) {
    int simulated = 0;
    for (const auto& entry : fs::directory_iterator(dir)) {
      std::ifstream file(entry.path(), std::ios::binary);
      const std::string data{std::istreambuf_iterator<char>(file),
                             std::istreambuf_iterator<char>()};
      try {
        dmptk_fuzz::mjcf(data);
        ++simulated;
      } catch (const dmptk::Error&) {}
    }
    EXPECT_GT(simulated, 0) << dir << ": no file reaches the dynamic world's simulation";
  }
}
TEST(FuzzRegressions, Outcome) { replay("fuzz_outcome", dmptk_fuzz::outcome); }
TEST(FuzzRegressions, CupMujoco) { replay("fuzz_cup_mujoco", dmptk_fuzz::cup_mujoco); }
