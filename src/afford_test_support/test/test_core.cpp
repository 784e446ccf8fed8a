// The core helpers do what the tests of every package rely on.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <string>
#include <thread>

#include "afford_test_support/cad120.hpp"
#include "afford_test_support/run_command.hpp"
#include "afford_test_support/temp_dir.hpp"
#include "afford_test_support/wait_until.hpp"

namespace fs = std::filesystem;
using afford::testing::TempDir;

TEST(TempDir, IsFreshPerObjectAndRemovedWithWhatItHolds) {
  fs::path kept;
  {
    TempDir a, b("named");
    EXPECT_NE(a.path, b.path);
    EXPECT_TRUE(fs::is_directory(a.path));
    EXPECT_TRUE(fs::is_empty(a.path));
    EXPECT_NE(b.path.filename().string().find("named_"), std::string::npos);
    const auto file = a.write("x.txt", "line\n");
    EXPECT_EQ(file, a / "x.txt");
    std::ifstream in(file);
    std::string text;
    std::getline(in, text);
    EXPECT_EQ(text, "line");
    fs::create_directories(a / "sub" / "deeper");
    kept = a.path;
  }
  EXPECT_FALSE(fs::exists(kept));
}

TEST(RunCommand, GivesTheExitCodeAndBothStreams) {
  const auto r = afford::testing::run_command("echo out; echo err >&2; exit 3");
  EXPECT_EQ(r.code, 3);
  EXPECT_NE(r.out.find("out"), std::string::npos);
  EXPECT_NE(r.out.find("err"), std::string::npos);
  EXPECT_EQ(afford::testing::run_command("true").code, 0);
}

TEST(WaitUntil, ReturnsOnceTrueAndFalseAtTheDeadline) {
  std::atomic<bool> flag{false};
  std::thread t([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
    flag = true;
  });
  EXPECT_TRUE(afford::testing::wait_until([&] { return flag.load(); }));
  t.join();
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(afford::testing::wait_until([] { return false; }, std::chrono::milliseconds(100)));
  EXPECT_GE(std::chrono::steady_clock::now() - start, std::chrono::milliseconds(100));
}

TEST(WaitUntil, TheTimeScaleLengthensEveryWaitAndIgnoresNonsense) {
  const char* before = std::getenv("AFFORD_TEST_TIME_SCALE");
  const std::string saved = before ? before : "";
  using std::chrono::milliseconds;
  ::setenv("AFFORD_TEST_TIME_SCALE", "3", 1);
  EXPECT_EQ(afford::testing::scaled(milliseconds(100)), milliseconds(300));
  const auto start = std::chrono::steady_clock::now();
  EXPECT_FALSE(afford::testing::wait_until([] { return false; }, milliseconds(40)));
  EXPECT_GE(std::chrono::steady_clock::now() - start, milliseconds(120));
  for (const char* nonsense : {"", "fast", "0.5", "-2", "2x"}) {
    ::setenv("AFFORD_TEST_TIME_SCALE", nonsense, 1);
    EXPECT_EQ(afford::testing::scaled(milliseconds(100)), milliseconds(100)) << nonsense;
  }
  if (before) {
    ::setenv("AFFORD_TEST_TIME_SCALE", saved.c_str(), 1);
  } else {
    ::unsetenv("AFFORD_TEST_TIME_SCALE");
  }
}

TEST(Cad120, TheEnvironmentWins) {
  ::setenv("AFFORD_CAD120_DIR", "/nonexistent/afford_cad120", 1);
  EXPECT_EQ(afford::testing::cad120_path("folds"), fs::path("/nonexistent/afford_cad120/folds"));
  ::unsetenv("AFFORD_CAD120_DIR");
  EXPECT_FALSE(afford::testing::cad120_dir().empty());
}
