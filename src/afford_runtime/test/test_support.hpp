// Shared by the runtime tests: a context on this binary's own domain, topic names unique per
// test and process (ctest runs tests in parallel), and polling helpers with short deadlines.
#pragma once

#include <gtest/gtest.h>
#include <unistd.h>

#include <chrono>
#include <functional>
#include <string>
#include <thread>

#include <std_msgs/msg/String.h>
#include <std_srvs/srv/Trigger.h>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"
#include "test_watchdog.hpp"

namespace afford::runtime::testing {

using namespace std::chrono_literals;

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

inline bool wait_until(const std::function<bool()>& pred,
                       std::chrono::milliseconds timeout = 10000ms) {  // generous: CI is 2 loaded cores
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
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

}  // namespace afford::runtime::testing
