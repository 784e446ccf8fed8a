// Subscription<T>: a DataReader whose samples the executor hands to a callback. Malformed
// samples are dropped and counted per subscription (dropped_count()), never delivered.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>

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

 protected:
  // Stops listener-thread delivery; derived classes call it first thing in their destructor.
  void detach();
  friend struct SubscriptionImplAccess;
  // Takes every sample there is and calls back in place (listener-thread delivery, and the
  // executor's in-place delivery, which holds a reference for the duration: see pubsub.cpp).
  void drain() { deliver_in_place(); }
  virtual void deliver_in_place() = 0;

  // Takes the next valid sample into `data` (a T); false when none is left.
  // `only_if_notified`: skip the DDS take when no data arrived since the last empty take.
  bool take_raw(void* data, MessageInfo* info, bool only_if_notified = true);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string topic_;
  std::atomic<uint64_t> dropped_{0};
};

template <class T>
class Subscription : public SubscriptionBase {
 public:
  using Callback = std::function<void(const T&, const MessageInfo&)>;
  Subscription(std::shared_ptr<Context> ctx, const std::string& fq_topic, const QoS& qos,
               Callback cb, SubscriptionOptions options, std::shared_ptr<CallbackGroup> group)
      : SubscriptionBase(std::move(ctx), fq_topic, type_info<T>(), qos, std::move(options),
                         std::move(group)),
        cb_(std::move(cb)) {}
  ~Subscription() override { detach(); }

  std::function<void()> take_work() override {
    auto msg = std::make_shared<T>();
    auto info = std::make_shared<MessageInfo>();
    if (!take_raw(msg.get(), info.get())) return {};
    auto self = std::static_pointer_cast<Subscription<T>>(shared_from_this());
    return [self, msg, info] { self->cb_(*msg, *info); };
  }

  void deliver_in_place() override {
    T msg;
    MessageInfo info;
    while (take_raw(&msg, &info, false)) {
      cb_(msg, info);
      msg = T();
    }
  }

  // Takes one sample now, outside any executor (tests, tools).
  bool take(T& out, MessageInfo* info = nullptr) {
    MessageInfo dummy;
    return take_raw(&out, info ? info : &dummy, false);
  }

 private:
  Callback cb_;
};

}  // namespace afford::runtime
