// A watchdog for every runtime test: a test still running after AFFORD_TEST_WATCHDOG_S seconds
// (default 40, below ctest's 60 s TIMEOUT) is reported by name, with every thread's backtrace
// (gdb, when installed), and the process exits with status 1 instead of hanging silently until
// ctest kills it. Output is unbuffered so that what a hung test printed is not lost with it.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <mutex>
#include <string>
#include <thread>

namespace afford::runtime::testing {

class Watchdog : public ::testing::EmptyTestEventListener {
 public:
  Watchdog() : s_(new State) {  // leaked on purpose: the detached thread may outlive gtest
    std::setvbuf(stdout, nullptr, _IONBF, 0);
    const char* env = std::getenv("AFFORD_TEST_WATCHDOG_S");
    if (env && std::atoi(env) > 0) s_->limit = std::chrono::seconds(std::atoi(env));
    std::thread([s = s_] { watch(*s); }).detach();  // never joined: ends with the process
  }

  void OnTestStart(const ::testing::TestInfo& info) override {
    std::lock_guard<std::mutex> lock(s_->mutex);
    s_->name = std::string(info.test_suite_name()) + "." + info.name();
    s_->started = std::chrono::steady_clock::now();
    s_->running = true;
  }
  void OnTestEnd(const ::testing::TestInfo&) override {
    std::lock_guard<std::mutex> lock(s_->mutex);
    s_->running = false;
  }

 private:
  struct State {
    std::mutex mutex;
    std::string name;
    std::chrono::steady_clock::time_point started;
    bool running = false;
    std::chrono::seconds limit{40};
  };

  static void watch(State& s) {
    while (true) {
      std::this_thread::sleep_for(std::chrono::seconds(1));
      std::string hung;
      {
        std::lock_guard<std::mutex> lock(s.mutex);
        if (s.running && std::chrono::steady_clock::now() - s.started > s.limit) hung = s.name;
      }
      if (hung.empty()) continue;
      std::fprintf(stderr, "\nWATCHDOG: test %s is still running after %lld s: it hangs. Threads:\n",
                   hung.c_str(), static_cast<long long>(s.limit.count()));
      const std::string gdb = "gdb -p " + std::to_string(getpid()) +
                              " -batch -nx -ex 'thread apply all bt' 1>&2 2>/dev/null";
      if (std::system(gdb.c_str()) != 0) std::fprintf(stderr, "(no backtrace: gdb failed)\n");
      std::fprintf(stderr, "WATCHDOG: %s failed (hung)\n", hung.c_str());
      std::_Exit(1);
    }
  }

  State* s_;
};

// One per test binary (inline: every file that includes this shares it), appended before main.
inline const bool kWatchdogInstalled = [] {
  ::testing::UnitTest::GetInstance()->listeners().Append(new Watchdog);
  return true;
}();

}  // namespace afford::runtime::testing
