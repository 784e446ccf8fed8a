// afford_test_support::core: polls `done` every 5 ms until it holds or `timeout` passes (then
// false). The default is generous: CI runs the tests on two loaded cores.
//
// Every wait is multiplied by $AFFORD_TEST_TIME_SCALE (a number >= 1; 1 when unset or not a
// number): sanitized builds (tools/sanitize.sh sets it) run several times slower, and a wait
// that is only a bound on how long something may take stays the same check when it is longer.
#pragma once

#include <chrono>
#include <cstdlib>
#include <functional>
#include <thread>

namespace afford::testing {

inline double time_scale() {
  const char* text = std::getenv("AFFORD_TEST_TIME_SCALE");
  if (text == nullptr) return 1.0;
  char* end = nullptr;
  const double scale = std::strtod(text, &end);
  return (end != text && *end == '\0' && scale >= 1.0) ? scale : 1.0;
}

// `timeout` times time_scale(): for a test's own bounds on how long a thing may take.
inline std::chrono::milliseconds scaled(std::chrono::milliseconds timeout) {
  return std::chrono::milliseconds(static_cast<long long>(timeout.count() * time_scale()));
}

inline bool wait_until(const std::function<bool()>& done,
                       std::chrono::milliseconds timeout = std::chrono::milliseconds(10000)) {
  const auto until = std::chrono::steady_clock::now() + scaled(timeout);
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  return true;
}

}  // namespace afford::testing
