// Shared by the lifecycle tests: contexts on this binary's own domain, a spinning executor, and
// a polling helper with a bounded deadline (long enough for a loaded machine).
#pragma once

#include <gtest/gtest.h>

#include <chrono>
#include <functional>
#include <thread>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"

namespace afford::lifecycle::testing {

using namespace std::chrono_literals;

inline std::shared_ptr<runtime::Context> make_context(int domain) {
  runtime::Context::Options o;
  o.domain_id = domain;
  return runtime::Context::create(std::move(o));
}

inline bool wait_until(const std::function<bool()>& pred, std::chrono::milliseconds timeout = 10000ms) {
  const auto until = std::chrono::steady_clock::now() + timeout;
  while (!pred()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(5ms);
  }
  return true;
}

// An executor spinning on its own thread until destroyed.
class Spinner {
 public:
  Spinner(std::shared_ptr<runtime::Context> ctx, size_t threads = 1) : exec_(std::move(ctx), threads) {}
  ~Spinner() { stop(); }
  void add(std::shared_ptr<runtime::Node> n) { exec_.add_node(std::move(n)); }
  void start() { thread_ = std::thread([this] { exec_.spin(); }); }
  void stop() {
    if (!thread_.joinable()) return;
    exec_.cancel();
    thread_.join();
  }

 private:
  runtime::Executor exec_;
  std::thread thread_;
};

}  // namespace afford::lifecycle::testing
