// A publisher that sends only while its node is Active (rclcpp_lifecycle::LifecyclePublisher):
// LifecycleNode activates its lifecycle publishers on entering Active and deactivates them on
// leaving it. publish() while inactive drops the message, logs once, and returns false.
#pragma once

#include <atomic>
#include <memory>

#include "afford_runtime/logger.hpp"
#include "afford_runtime/publisher.hpp"

namespace afford::lifecycle {

class ManagedEntity {
 public:
  virtual ~ManagedEntity() = default;
  virtual void on_activate() = 0;
  virtual void on_deactivate() = 0;
};

template <class T>
class LifecyclePublisher : public ManagedEntity {
 public:
  LifecyclePublisher(std::shared_ptr<runtime::Publisher<T>> pub, runtime::Logger logger)
      : pub_(std::move(pub)), logger_(std::move(logger)) {}
  void on_activate() override { active_ = true; warned_ = false; }
  void on_deactivate() override { active_ = false; }
  bool is_activated() const { return active_; }
  bool publish(const T& msg) {
    if (!active_) {
      if (!warned_.exchange(true))
        logger_.warn("Trying to publish message on the topic '" + pub_->topic_name() +
                     "', but the publisher is not activated");
      return false;
    }
    return pub_->publish(msg);
  }
  runtime::Publisher<T>& publisher() { return *pub_; }
  size_t subscription_count() const { return pub_->subscription_count(); }

 private:
  std::shared_ptr<runtime::Publisher<T>> pub_;
  runtime::Logger logger_;
  std::atomic<bool> active_{false};
  std::atomic<bool> warned_{false};
};

}  // namespace afford::lifecycle
