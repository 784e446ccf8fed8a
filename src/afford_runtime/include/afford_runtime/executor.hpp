// Executors: run the ready work of the nodes added to them. A single-threaded executor runs one
// callback at a time; a multi-threaded one runs up to N, honouring callback groups (a
// MutuallyExclusive group runs one callback at a time, a Reentrant group any number).
// spin() returns after cancel() or context shutdown (SIGINT/SIGTERM), once callbacks in flight
// have finished. A cancel() that comes while nothing spins is kept: the next spin* returns at
// once (as rclcpp's do since ros2/rclcpp#3174; Humble's lost such a cancel, so a thread started
// to spin and cancelled before it began spun forever). Each spin* clears the request it
// returned for, so the one after it runs.
//
// Threading contract (README, "Threads"): while spin() runs, a subscription's callback runs in
// place on the Fast DDS thread that received the sample when one of the executor's callback
// slots (threads) and the subscription's MutuallyExclusive group are free; otherwise the sample
// waits for an executor thread. Either way at most thread_count() callbacks of this executor run
// at once and a MutuallyExclusive group runs one at a time. spin_some/spin_once/spin_until run
// everything on the calling thread(s).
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
namespace detail {
class DispatchGate;
}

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
  // Makes the running spin* return, or the next one if none runs.
  void cancel();
  size_t thread_count() const { return threads_; }

 private:
  // The nodes and their waitables of one pass. The nodes outlive the waitables (members are
  // destroyed in reverse order): a node whose last other reference went during the pass is
  // destroyed after it, once its waitables are released here, so its subscriptions' destructors
  // detach them before the objects their callbacks point to are gone. Releasing the nodes first
  // (ASan, session 12) let a dying node's bond subscription, still held by the pass, receive
  // another node's goodbye and call into its freed Bond.
  struct Snapshot {
    std::vector<std::shared_ptr<Node>> nodes;
    std::vector<std::shared_ptr<Waitable>> waitables;
  };
  Snapshot collect();
  // Runs at most one job of each ready waitable; true if anything ran. `*blocked`: stopped
  // because in-place deliveries held every callback slot (the caller is a registered waiter).
  bool run_ready(bool just_one, bool* blocked = nullptr);
  void wait_for_work(uint64_t generation, bool blocked, std::chrono::steady_clock::time_point cap);
  std::chrono::steady_clock::time_point next_wake(std::chrono::steady_clock::time_point cap);
  void worker(const std::function<bool()>& done, std::chrono::steady_clock::time_point until);

  std::shared_ptr<Context> ctx_;
  size_t threads_;
  std::mutex nodes_mutex_;
  std::vector<std::weak_ptr<Node>> nodes_;
  std::atomic<bool> cancelled_{false};
  std::atomic<int> spinning_{0};
  std::shared_ptr<detail::DispatchGate> gate_;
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
