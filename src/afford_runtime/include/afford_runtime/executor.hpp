// Executors: run the ready work of the nodes added to them. A single-threaded executor runs one
// callback at a time; a multi-threaded one runs up to N, honouring callback groups (a
// MutuallyExclusive group runs one callback at a time, a Reentrant group any number).
// spin() returns after cancel() or context shutdown (SIGINT/SIGTERM), once callbacks in flight
// have finished.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <future>
#include <memory>
#include <mutex>
#include <vector>

namespace afford::runtime {

class Context;
class Node;
class Waitable;

class Executor {
 public:
  explicit Executor(std::shared_ptr<Context> ctx, size_t threads = 1);
  ~Executor();
  Executor(const Executor&) = delete;
  Executor& operator=(const Executor&) = delete;

  void add_node(std::shared_ptr<Node> node);
  void remove_node(const std::shared_ptr<Node>& node);

  void spin();
  // Runs everything that is ready now, then returns.
  void spin_some();
  // Waits up to `timeout` for one unit of work and runs it; false when none came.
  bool spin_once(std::chrono::nanoseconds timeout);
  // Spins until `done()` is true, the timeout passes or the executor is cancelled.
  bool spin_until(const std::function<bool()>& done, std::chrono::nanoseconds timeout);
  template <class F>
  bool spin_until_future_complete(F& future, std::chrono::nanoseconds timeout) {
    return spin_until(
        [&] { return future.wait_for(std::chrono::seconds(0)) == std::future_status::ready; },
        timeout);
  }
  void cancel();
  size_t thread_count() const { return threads_; }

 private:
  std::vector<std::shared_ptr<Waitable>> collect();
  // Runs at most one job of each ready waitable; true if anything ran.
  bool run_ready(bool just_one);
  std::chrono::steady_clock::time_point next_wake(std::chrono::steady_clock::time_point cap);
  void worker(const std::function<bool()>& done, std::chrono::steady_clock::time_point until);

  std::shared_ptr<Context> ctx_;
  size_t threads_;
  std::mutex nodes_mutex_;
  std::vector<std::weak_ptr<Node>> nodes_;
  std::atomic<bool> cancelled_{false};
  std::atomic<int> spinning_{0};
};

class SingleThreadedExecutor : public Executor {
 public:
  explicit SingleThreadedExecutor(std::shared_ptr<Context> ctx) : Executor(std::move(ctx), 1) {}
};

class MultiThreadedExecutor : public Executor {
 public:
  // threads == 0: one per hardware thread (at least 2).
  explicit MultiThreadedExecutor(std::shared_ptr<Context> ctx, size_t threads = 0);
};

}  // namespace afford::runtime
