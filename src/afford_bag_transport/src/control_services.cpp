#include "afford_bag_transport/control_services.hpp"

#include <rosbag2_interfaces/srv/Burst.h>
#include <rosbag2_interfaces/srv/GetRate.h>
#include <rosbag2_interfaces/srv/IsPaused.h>
#include <rosbag2_interfaces/srv/Pause.h>
#include <rosbag2_interfaces/srv/PlayNext.h>
#include <rosbag2_interfaces/srv/Resume.h>
#include <rosbag2_interfaces/srv/Seek.h>
#include <rosbag2_interfaces/srv/SetRate.h>
#include <rosbag2_interfaces/srv/Snapshot.h>
#include <rosbag2_interfaces/srv/TogglePaused.h>

#include <thread>
#include <vector>

#include "afford_bag_transport/player.hpp"
#include "afford_bag_transport/recorder.hpp"
#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"

namespace afford::bag_transport {

namespace {

namespace srv = rosbag2_interfaces::srv;

// A node without parameter services (rosbag2's player has them, but they would only offer
// use_sim_time here) spun on its own thread until destroyed.
struct SpunNode {
  std::shared_ptr<runtime::Node> node;
  std::unique_ptr<runtime::SingleThreadedExecutor> executor;
  std::vector<std::shared_ptr<runtime::ServiceBase>> services;
  std::thread spinning;

  SpunNode(std::shared_ptr<runtime::Context> ctx, const std::string& name) {
    runtime::NodeOptions o;
    o.start_parameter_services = false;
    o.start_parameter_event_publisher = false;
    node = std::make_shared<runtime::Node>(ctx, name, o);
    executor = std::make_unique<runtime::SingleThreadedExecutor>(ctx);
  }
  void start() {
    executor->add_node(node);
    spinning = std::thread([this] { executor->spin(); });
  }
  ~SpunNode() {
    executor->cancel();
    if (spinning.joinable()) spinning.join();
  }
};

}  // namespace

struct PlayerServices::Impl : SpunNode {
  using SpunNode::SpunNode;
};

PlayerServices::PlayerServices(std::shared_ptr<runtime::Context> ctx, Player& player, const std::string& node_name)
    : impl_(std::make_unique<Impl>(std::move(ctx), node_name)) {
  auto& n = *impl_->node;
  auto& s = impl_->services;
  s.push_back(n.create_service<srv::Pause>("~/pause", [&player](const auto&, auto&) { player.pause(); }));
  s.push_back(n.create_service<srv::Resume>("~/resume", [&player](const auto&, auto&) { player.resume(); }));
  s.push_back(n.create_service<srv::TogglePaused>("~/toggle_paused", [&player](const auto&, auto&) { player.toggle_paused(); }));
  s.push_back(n.create_service<srv::IsPaused>("~/is_paused", [&player](const auto&, auto& r) { r.paused(player.is_paused()); }));
  s.push_back(n.create_service<srv::GetRate>("~/get_rate", [&player](const auto&, auto& r) { r.rate(player.get_rate()); }));
  s.push_back(n.create_service<srv::SetRate>("~/set_rate", [&player](const auto& q, auto& r) { r.success(player.set_rate(q.rate())); }));
  s.push_back(n.create_service<srv::PlayNext>("~/play_next", [&player](const auto&, auto& r) { r.success(player.play_next()); }));
  s.push_back(n.create_service<srv::Burst>("~/burst", [&player](const auto& q, auto& r) {
    r.actually_burst(player.burst(static_cast<std::size_t>(q.num_messages())));
  }));
  s.push_back(n.create_service<srv::Seek>("~/seek", [&player](const auto& q, auto& r) {
    // rosbag2 answers success for any time (an early one is clamped to the bag's start).
    player.seek(static_cast<std::int64_t>(q.time().sec()) * 1'000'000'000 + q.time().nanosec());
    r.success(true);
  }));
  impl_->start();
}

PlayerServices::~PlayerServices() = default;
std::string PlayerServices::node_name() const { return impl_->node->get_fully_qualified_name(); }

struct RecorderServices::Impl : SpunNode {
  using SpunNode::SpunNode;
};

RecorderServices::RecorderServices(std::shared_ptr<runtime::Context> ctx, Recorder& recorder, const std::string& node_name)
    : impl_(std::make_unique<Impl>(std::move(ctx), node_name)) {
  if (recorder.snapshot_mode())
    impl_->services.push_back(impl_->node->create_service<srv::Snapshot>(
        "~/snapshot", [&recorder](const auto&, auto& r) { r.success(recorder.take_snapshot()); }));
  impl_->start();
}

RecorderServices::~RecorderServices() = default;
std::string RecorderServices::node_name() const { return impl_->node->get_fully_qualified_name(); }

}  // namespace afford::bag_transport
