// What an executor runs: subscriptions, timers and services are Waitables in a CallbackGroup.
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <optional>

namespace afford::runtime {

namespace detail {
class DispatchGate;  // dispatch.hpp (internal)
}

// rclcpp's callback groups: callbacks of a MutuallyExclusive group never run at the same time;
// those of a Reentrant group may run in parallel (in a multi-threaded executor).
class CallbackGroup {
 public:
  enum class Type { MutuallyExclusive, Reentrant };
  explicit CallbackGroup(Type type) : type_(type) {}
  Type type() const { return type_; }
  std::mutex& mutex() { return mutex_; }

 private:
  Type type_;
  std::mutex mutex_;
};

class Waitable : public std::enable_shared_from_this<Waitable> {
 public:
  explicit Waitable(std::shared_ptr<CallbackGroup> group) : group_(std::move(group)) {}
  virtual ~Waitable() = default;
  Waitable(const Waitable&) = delete;
  Waitable& operator=(const Waitable&) = delete;

  // Claims one unit of work (a taken sample, an expired timer period) and returns it as a
  // job to run, or an empty function when there is nothing to do. Must be thread-safe.
  virtual std::function<void()> take_work() = 0;
  // When the next unit of work is due without an external event (timers only).
  virtual std::optional<std::chrono::steady_clock::time_point> next_deadline() const {
    return std::nullopt;
  }
  CallbackGroup& group() const { return *group_; }

  // The executor spinning this waitable (set when it collects it, cleared by remove_node()):
  // lets a subscription run its callback in place on the middleware thread (dispatch.hpp).
  void set_dispatch_gate(const std::shared_ptr<detail::DispatchGate>& gate) {
    std::lock_guard<std::mutex> lock(gate_mutex_);
    if (gate_ != gate) gate_ = gate;
  }
  void clear_dispatch_gate(const detail::DispatchGate* gate) {
    std::lock_guard<std::mutex> lock(gate_mutex_);
    if (gate_.get() == gate) gate_.reset();
  }
  std::shared_ptr<detail::DispatchGate> dispatch_gate() const {
    std::lock_guard<std::mutex> lock(gate_mutex_);
    return gate_;
  }

 private:
  std::shared_ptr<CallbackGroup> group_;
  mutable std::mutex gate_mutex_;
  std::shared_ptr<detail::DispatchGate> gate_;
};

}  // namespace afford::runtime
