// Example component: relays sensor_msgs/Image from each topic named in `topics` (parameter,
// default [image]) to `<topic>_relayed`, RELIABLE, KEEP_LAST `depth` (parameter, default 10),
// while Active. What `afford bench soak` streams RGB-D through: a container that does nothing
// but receive and send, so what it measures (losses, latency, the container's RSS and open
// files over time) is the runtime's.
#include <sensor_msgs/msg/Image.h>

#include <vector>

#include "afford_composition/component.hpp"
#include "afford_lifecycle/lifecycle_node.hpp"

namespace afford_composition {

using afford::lifecycle::CallbackReturn;
using afford::lifecycle::State;
using sensor_msgs::msg::Image;

class ImageRelay : public afford::lifecycle::LifecycleNode {
 public:
  ImageRelay(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& o)
      : LifecycleNode(std::move(ctx), "image_relay", o) {
    topics_ = declare_parameter<std::vector<std::string>>("topics", {"image"});
    depth_ = declare_parameter<int64_t>("depth", 10);
  }

 protected:
  CallbackReturn on_configure(const State&) override {
    const auto qos = afford::runtime::QoS(static_cast<size_t>(depth_)).reliable();
    for (const auto& t : topics_) {
      auto pub = create_lifecycle_publisher<Image>(t + "_relayed", qos);
      pubs_.push_back(pub);
      subs_.push_back(create_subscription<Image>(t, qos, [pub](const Image& m) { pub->publish(m); }));
    }
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_cleanup(const State&) override {
    subs_.clear();
    pubs_.clear();
    return CallbackReturn::SUCCESS;
  }

 private:
  std::vector<std::string> topics_;
  int64_t depth_ = 10;
  std::vector<std::shared_ptr<afford::lifecycle::LifecyclePublisher<Image>>> pubs_;
  std::vector<std::shared_ptr<afford::runtime::Subscription<Image>>> subs_;
};

}  // namespace afford_composition

AFFORD_COMPONENT_REGISTER_NODE(afford_composition::ImageRelay)
