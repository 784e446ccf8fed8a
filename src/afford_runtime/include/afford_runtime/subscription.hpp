// Subscription<T>: a DataReader whose samples reach a callback. Malformed samples are dropped
// and counted per subscription (dropped_count()), never delivered.
//
// As rclcpp's SubscriptionBase, the base class does all of the delivery (on the listener
// thread, in place on the Fast DDS thread, or through the executor: subscription.cpp) through
// a type-erased pair that the typed class implements: create_message() makes an empty T,
// dispatch() hands a taken one to the callback.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <type_traits>
#include <utility>

#include "afford_runtime/publisher.hpp"
#include "afford_runtime/waitable.hpp"

namespace afford::runtime {

struct MessageInfo {
  int64_t source_timestamp_ns = 0;
  int64_t received_timestamp_ns = 0;
  std::string publisher_gid;
  uint64_t sequence_number = 0;
};

struct SubscriptionOptions {
  QoSEventCallback on_event;  // deadline missed, liveliness changed, incompatible QoS, matched
  std::shared_ptr<CallbackGroup> callback_group;  // default: the node's
  // Run the callback on Fast DDS's listener thread as samples arrive, without an executor
  // (graph bookkeeping, command-line tools). The callback must be quick and thread-safe.
  bool on_listener_thread = false;
  // Never run the callback in place on the Fast DDS thread that received the sample, always on
  // an executor thread (executor.hpp): for a callback that blocks on DDS traffic, such as a
  // blocking Client::call() or a KEEP_ALL writer waiting for acknowledgements, which would
  // otherwise stall the very thread that receives the reply.
  bool executor_thread_only = false;
};

class SubscriptionBase : public Waitable {
 public:
  SubscriptionBase(std::shared_ptr<Context> ctx, const std::string& fq_topic,
                   const TypeInfo& type, const QoS& qos, SubscriptionOptions options,
                   std::shared_ptr<CallbackGroup> group);
  ~SubscriptionBase() override;

  const std::string& topic_name() const { return topic_; }
  const std::string& dds_topic_name() const;
  size_t publisher_count() const;
  // Samples that arrived malformed and were dropped, and the reason for the last one.
  uint64_t dropped_count() const { return dropped_.load(); }
  std::string last_drop_reason() const;
  std::string gid() const;
  // Starts delivery; Node::create_subscription calls it once the object is fully built.
  void attach();

  // The executor's path: takes one sample and returns the job that dispatches it.
  std::function<void()> take_work() final;

  // The type-erased pair (rclcpp's create_message / handle_message): an empty message of the
  // subscription's type, and the callback for a message taken into one.
  virtual std::shared_ptr<void> create_message() const = 0;
  virtual void dispatch(const std::shared_ptr<void>& message, const MessageInfo& info) = 0;

 protected:
  // Stops listener-thread delivery; derived classes call it first thing in their destructor
  // (a listener must not dispatch into a half-destroyed object).
  void detach();
  // Takes the next valid sample into `data` (a message of create_message()'s type); false when
  // none is left. `only_if_notified`: skip the DDS take when no data arrived since the last
  // empty take.
  bool take_raw(void* data, MessageInfo* info, bool only_if_notified = true);

 private:
  struct Impl;
  // Takes every sample there is and dispatches each on this thread.
  void drain();

  std::unique_ptr<Impl> impl_;
  std::string topic_;
  std::atomic<uint64_t> dropped_{0};
};

template <class T>
class Subscription final : public SubscriptionBase {
 public:
  using Callback = std::function<void(const T&, const MessageInfo&)>;
  Subscription(std::shared_ptr<Context> ctx, const std::string& fq_topic, const QoS& qos,
               Callback cb, SubscriptionOptions options, std::shared_ptr<CallbackGroup> group)
      : SubscriptionBase(std::move(ctx), fq_topic, type_info<T>(), qos, std::move(options),
                         std::move(group)),
        cb_(std::move(cb)) {}
  ~Subscription() override { detach(); }

  std::shared_ptr<void> create_message() const override { return std::make_shared<T>(); }
  void dispatch(const std::shared_ptr<void>& message, const MessageInfo& info) override {
    cb_(*static_cast<const T*>(message.get()), info);
  }

  // Takes one sample now, outside any executor (tests, tools).
  bool take(T& out, MessageInfo* info = nullptr) {
    MessageInfo dummy;
    return take_raw(&out, info ? info : &dummy, false);
  }

 private:
  Callback cb_;
};

namespace detail {
// Any callable taking (const T&) or (const T&, const MessageInfo&), a std::function of either
// included, as the subscription's Callback.
template <class T, class F>
typename Subscription<T>::Callback subscription_callback(F&& f) {
  using Fn = std::decay_t<F>;
  if constexpr (std::is_invocable_v<Fn&, const T&, const MessageInfo&>) {
    return typename Subscription<T>::Callback(std::forward<F>(f));
  } else {
    static_assert(std::is_invocable_v<Fn&, const T&>,
                  "a subscription callback takes (const T&) or (const T&, const MessageInfo&)");
    return [f = Fn(std::forward<F>(f))](const T& m, const MessageInfo&) mutable { f(m); };
  }
}
}  // namespace detail

}  // namespace afford::runtime
