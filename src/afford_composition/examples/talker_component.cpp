// Example component: publishes std_msgs/String "hello N" on `chatter` every `period_ms`
// (parameter, default 100) while Active. A lifecycle node, so a lifecycle manager can bring it up.
#include <std_msgs/msg/String.h>

#include "afford_composition/component.hpp"
#include "afford_lifecycle/lifecycle_node.hpp"

namespace afford_composition {

using afford::lifecycle::CallbackReturn;
using afford::lifecycle::State;

class Talker : public afford::lifecycle::LifecycleNode {
 public:
  Talker(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
      : LifecycleNode(std::move(ctx), "talker", o) {
    period_ms_ = declare_parameter<int64_t>("period_ms", 100);
    pub_ = create_lifecycle_publisher<std_msgs::msg::String>("chatter", afford::runtime::QoS(10));
  }

 protected:
  CallbackReturn on_activate(const State&) override {
    timer_ = create_wall_timer(std::chrono::milliseconds(period_ms_), [this] {
      std_msgs::msg::String m;
      m.data("hello " + std::to_string(++count_));
      pub_->publish(m);
    });
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_deactivate(const State&) override {
    if (timer_) timer_->cancel();
    timer_.reset();
    return CallbackReturn::SUCCESS;
  }

 private:
  int64_t period_ms_ = 100;
  uint64_t count_ = 0;
  std::shared_ptr<afford::lifecycle::LifecyclePublisher<std_msgs::msg::String>> pub_;
  std::shared_ptr<afford::runtime::Timer> timer_;
};

}  // namespace afford_composition

AFFORD_COMPONENT_REGISTER_NODE(afford_composition::Talker)
