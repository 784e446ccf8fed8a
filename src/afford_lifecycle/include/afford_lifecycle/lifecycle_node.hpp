// A managed node (rclcpp_lifecycle::LifecycleNode): a runtime::Node with the StateMachine, the
// lifecycle_msgs services `<node>/change_state`, `get_state`, `get_available_states`,
// `get_available_transitions`, `get_transition_graph` and the `<node>/transition_event` topic,
// so `ros2 lifecycle get/set` from a ROS 2 machine works against it.
//
// Override on_configure / on_activate / ... (each gets the state the transition started from);
// an exception escaping one counts as ERROR. on_error also gets the failed transition and its
// cause. Lifecycle publishers send only while the node is Active. While Active the node keeps a
// bond (topic `bond`, id = node name) so a lifecycle manager notices when the process dies;
// the parameter `bond_heartbeat_period` (seconds, default 0.1; 0 disables) sets its period.
#pragma once

#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "afford_lifecycle/bond.hpp"
#include "afford_lifecycle/lifecycle_publisher.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/node.hpp"

namespace afford::lifecycle {

class LifecycleServices;  // lifecycle_node.cpp: the services and the transition_event publisher

class LifecycleNode : public runtime::Node {
 public:
  LifecycleNode(std::shared_ptr<runtime::Context> ctx, const std::string& name,
                runtime::NodeOptions options = {});
  ~LifecycleNode() override;

  State get_current_state() const { return sm_.current_state(); }
  std::vector<State> get_available_states() const { return sm_.available_states(); }
  std::vector<TransitionDescription> get_available_transitions() const { return sm_.available_transitions(); }
  std::vector<TransitionDescription> get_transition_graph() const { return sm_.transition_graph(); }

  // Run a transition here (what change_state does for a remote caller).
  TriggerResult trigger_transition(uint8_t transition_id) { return sm_.trigger(transition_id); }
  TriggerResult trigger_transition(const std::string& label) { return sm_.trigger(label); }
  State configure() { return sm_.trigger(transition::kConfigure).final_state; }
  State activate() { return sm_.trigger(transition::kActivate).final_state; }
  State deactivate() { return sm_.trigger(transition::kDeactivate).final_state; }
  State cleanup() { return sm_.trigger(transition::kCleanup).final_state; }
  State shutdown() { return sm_.trigger(std::string("shutdown")).final_state; }

  template <class T>
  std::shared_ptr<LifecyclePublisher<T>> create_lifecycle_publisher(const std::string& topic,
                                                                    const runtime::QoS& qos) {
    auto p = std::make_shared<LifecyclePublisher<T>>(create_publisher<T>(topic, qos), get_logger());
    add_managed_entity(p);
    return p;
  }
  void add_managed_entity(const std::weak_ptr<ManagedEntity>& e);

 protected:
  virtual CallbackReturn on_configure(const State& previous);
  virtual CallbackReturn on_cleanup(const State& previous);
  virtual CallbackReturn on_activate(const State& previous);
  virtual CallbackReturn on_deactivate(const State& previous);
  virtual CallbackReturn on_shutdown(const State& previous);
  // Default: log the cause and return SUCCESS (-> Unconfigured), as rclcpp does.
  virtual CallbackReturn on_error(const State& previous, const ErrorInfo& error);

 private:
  void on_step(const TransitionDescription& step);
  void set_entities_active(bool active);

  StateMachine sm_;
  std::unique_ptr<LifecycleServices> services_;
  std::mutex entities_mutex_;
  std::vector<std::weak_ptr<ManagedEntity>> entities_;
  double bond_period_ = 0.1;
  std::unique_ptr<Bond> bond_;
};

}  // namespace afford::lifecycle
