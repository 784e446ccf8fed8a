// afford_runtime::testing (an exported header-only target, for tests only): the DDS test
// helpers every package's tests share: a context on a test binary's own domain, topic names
// unique per test and process (ctest runs tests in parallel), an executor spinning on its own
// thread, and wait_until (afford_test_support/wait_until.hpp). It lives here, not in
// afford_test_support, so that afford_test_support depends on nothing and builds first, and no
// package's tests wait for afford_runtime unless they use DDS.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <cctype>
#include <chrono>
#include <memory>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include <std_msgs/msg/String.h>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"
#include "afford_test_support/wait_until.hpp"

namespace afford::runtime::testing {

using namespace std::chrono_literals;
using afford::testing::wait_until;

inline std::shared_ptr<Context> make_context(int domain, std::vector<std::string> args = {}) {
  Context::Options o;
  o.domain_id = domain;
  o.arguments = std::move(args);
  return Context::create(std::move(o));
}

// "/t_<test>_<pid>_<suffix>": no two tests (or two runs) share a topic.
inline std::string unique_topic(const std::string& suffix = "") {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string("t_") + info->name() + "_" + std::to_string(getpid());
  for (auto& c : name) {
    if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
  }
  return "/" + (suffix.empty() ? name : name + "_" + suffix);
}

inline NodeOptions in_namespace(const std::string& ns) {
  NodeOptions o;
  o.name_space = ns;
  return o;
}

inline std_msgs::msg::String text(const std::string& s) {
  std_msgs::msg::String m;
  m.data(s);
  return m;
}

// Spins an executor the test owns on a thread of its own. join() cancels the executor and waits
// for spin() to return; the destructor does the same, so an ASSERT's early return ends the test
// with its failure listed, not with std::terminate on a joinable thread.
class SpinningThread {
 public:
  explicit SpinningThread(Executor& exec) : exec_(exec), thread_([this] { exec_.spin(); }) {}
  ~SpinningThread() { join(); }
  SpinningThread(const SpinningThread&) = delete;
  SpinningThread& operator=(const SpinningThread&) = delete;
  std::thread::id thread_id() const { return thread_.get_id(); }
  void join() {
    if (!thread_.joinable()) return;
    exec_.cancel();
    thread_.join();
  }

 private:
  Executor& exec_;
  std::thread thread_;
};

// An executor spinning on its own thread from start() until stop() or destruction.
class Spinner {
 public:
  explicit Spinner(std::shared_ptr<Context> ctx, size_t threads = 1) : exec_(std::move(ctx), threads) {}
  void add(std::shared_ptr<Node> n) { exec_.add_node(std::move(n)); }
  void start() { thread_.emplace(exec_); }
  // A cancel() that comes before the thread has begun to spin is kept by the executor.
  void stop() { thread_.reset(); }

 private:
  Executor exec_;
  std::optional<SpinningThread> thread_;  // after exec_: joined before the executor goes
};

}  // namespace afford::runtime::testing
