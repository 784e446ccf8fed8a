// Example component: subscribes to std_msgs/String on `chatter` and logs "I heard: [...]" for
// each message while Active. Also registers
// afford_composition::Throwing, whose constructor throws (the container must survive it).
#include <std_msgs/msg/String.h>

#include <stdexcept>

#include "afford_composition/component.hpp"
#include "afford_lifecycle/lifecycle_node.hpp"

namespace afford_composition {

using afford::lifecycle::CallbackReturn;
using afford::lifecycle::State;

class Listener : public afford::lifecycle::LifecycleNode {
 public:
  Listener(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
      : LifecycleNode(std::move(ctx), "listener", o) {
    sub_ = create_subscription<std_msgs::msg::String>(
        "chatter", afford::runtime::QoS(10),
        [this](const std_msgs::msg::String& m) {
          // Messages count only while Active (a subscription has no lifecycle of its own).
          if (get_current_state().id == afford::lifecycle::state::kActive)
            get_logger().info("I heard: [" + m.data() + "]");
        });
  }

 private:
  std::shared_ptr<afford::runtime::Subscription<std_msgs::msg::String>> sub_;
};

class Throwing : public afford::runtime::Node {
 public:
  Throwing(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
      : Node(std::move(ctx), "throwing", o) {
    throw std::runtime_error("Throwing component: constructor failed on purpose");
  }
};

}  // namespace afford_composition

AFFORD_COMPONENT_REGISTER_NODE(afford_composition::Listener)
AFFORD_COMPONENT_REGISTER_NODE(afford_composition::Throwing)
