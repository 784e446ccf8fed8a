// afford_test_support::core: polls `done` every 5 ms until it holds or `timeout` passes (then
// false). The default is generous: CI runs the tests on two loaded cores.
#pragma once

#include <chrono>
#include <functional>
#include <thread>

namespace afford::testing {

inline bool wait_until(const std::function<bool()>& done,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace afford::testing
