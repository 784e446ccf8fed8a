#include "afford_lifecycle/lifecycle_node.hpp"

#include <chrono>

#include "afford_lifecycle/lifecycle_types.hpp"

namespace afford::lifecycle {

namespace msgs = lifecycle_msgs::msg;
namespace srvs = lifecycle_msgs::srv;

namespace {
msgs::State to_msg(const State& s) {
  msgs::State m;
  m.id(s.id);
  m.label(s.label);
  return m;
}
msgs::TransitionDescription to_msg(const TransitionDescription& t) {
  msgs::TransitionDescription m;
  msgs::Transition tr;
  tr.id(t.id);
  tr.label(t.label);
  m.transition(tr);
  m.start_state(to_msg(t.start));
  m.goal_state(to_msg(t.goal));
  return m;
}
}  // namespace

// rcl_lifecycle's com interface: five services and the transition_event publisher.
class LifecycleServices {
 public:
  LifecycleServices(LifecycleNode& node, StateMachine& sm) {
    events = node.create_publisher<msgs::TransitionEvent>("~/transition_event", runtime::QoS(10));
    change = node.create_service<srvs::ChangeState>(
        "~/change_state", [&sm](const srvs::ChangeState_Request& req, srvs::ChangeState_Response& resp) {
          // As rclcpp: a label, when given, wins over the id (`ros2 service call` leaves id 0).
          const auto r = req.transition().label().empty() ? sm.trigger(req.transition().id())
                                                          : sm.trigger(req.transition().label());
          resp.success(r.accepted && r.callback_result == CallbackReturn::SUCCESS);
        });
    get = node.create_service<srvs::GetState>(
        "~/get_state", [&sm](const srvs::GetState_Request&, srvs::GetState_Response& resp) {
          resp.current_state(to_msg(sm.current_state()));
        });
    states = node.create_service<srvs::GetAvailableStates>(
        "~/get_available_states",
        [&sm](const srvs::GetAvailableStates_Request&, srvs::GetAvailableStates_Response& resp) {
          for (const auto& s : sm.available_states()) resp.available_states().push_back(to_msg(s));
        });
    transitions = node.create_service<srvs::GetAvailableTransitions>(
        "~/get_available_transitions",
        [&sm](const srvs::GetAvailableTransitions_Request&, srvs::GetAvailableTransitions_Response& resp) {
          for (const auto& t : sm.available_transitions()) resp.available_transitions().push_back(to_msg(t));
        });
    graph = node.create_service<srvs::GetAvailableTransitions>(
        "~/get_transition_graph",
        [&sm](const srvs::GetAvailableTransitions_Request&, srvs::GetAvailableTransitions_Response& resp) {
          for (const auto& t : sm.transition_graph()) resp.available_transitions().push_back(to_msg(t));
        });
  }
  void publish(const TransitionDescription& step) {
    msgs::TransitionEvent e;
    e.timestamp(static_cast<uint64_t>(std::chrono::duration_cast<std::chrono::nanoseconds>(
                                          std::chrono::system_clock::now().time_since_epoch())
                                          .count()));
    msgs::Transition tr;
    tr.id(step.id);
    tr.label(step.label);
    e.transition(tr);
    e.start_state(to_msg(step.start));
    e.goal_state(to_msg(step.goal));
    events->publish(e);
  }

  std::shared_ptr<runtime::Publisher<msgs::TransitionEvent>> events;
  std::shared_ptr<runtime::Service<srvs::ChangeState>> change;
  std::shared_ptr<runtime::Service<srvs::GetState>> get;
  std::shared_ptr<runtime::Service<srvs::GetAvailableStates>> states;
  std::shared_ptr<runtime::Service<srvs::GetAvailableTransitions>> transitions, graph;
};

LifecycleNode::LifecycleNode(std::shared_ptr<runtime::Context> ctx, const std::string& name,
                             runtime::NodeOptions options)
    : runtime::Node(std::move(ctx), name, std::move(options)) {
  bond_period_ = declare_parameter<double>("bond_heartbeat_period", 0.1);
  sm_.set_callback(state::kConfiguring, [this](const State& p) { return on_configure(p); });
  sm_.set_callback(state::kCleaningUp, [this](const State& p) { return on_cleanup(p); });
  sm_.set_callback(state::kActivating, [this](const State& p) { return on_activate(p); });
  sm_.set_callback(state::kDeactivating, [this](const State& p) { return on_deactivate(p); });
  sm_.set_callback(state::kShuttingDown, [this](const State& p) { return on_shutdown(p); });
  sm_.set_error_callback([this](const State& p, const ErrorInfo& e) { return on_error(p, e); });
  services_ = std::make_unique<LifecycleServices>(*this, sm_);
  if (bond_period_ > 0) {
    Bond::Options o;
    o.heartbeat_period = std::chrono::duration<double>(bond_period_);
    bond_ = std::make_unique<Bond>(*this, "bond", get_name(), o);
  }
  sm_.set_observer([this](const TransitionDescription& d) { on_step(d); });
}

LifecycleNode::~LifecycleNode() {
  sm_.set_observer({});
  bond_.reset();
}

void LifecycleNode::add_managed_entity(const std::weak_ptr<ManagedEntity>& e) {
  std::lock_guard<std::mutex> lock(entities_mutex_);
  entities_.push_back(e);
  if (auto p = e.lock(); p && sm_.current_state().id == state::kActive) p->on_activate();
}

void LifecycleNode::set_entities_active(bool active) {
  std::lock_guard<std::mutex> lock(entities_mutex_);
  for (auto& w : entities_)
    if (auto p = w.lock()) active ? p->on_activate() : p->on_deactivate();
}

void LifecycleNode::on_step(const TransitionDescription& step) {
  // Entering Active turns the lifecycle publishers on and starts the bond; leaving it (into
  // Deactivating, ShuttingDown or ErrorProcessing) turns them off first, before the callback.
  if (step.goal.id == state::kActive) {
    set_entities_active(true);
    if (bond_) bond_->start();
  } else if (step.start.id == state::kActive) {
    set_entities_active(false);
    if (bond_) bond_->stop();
  }
  if (step.goal.id == state::kErrorProcessing) set_entities_active(false);
  services_->publish(step);
}

CallbackReturn LifecycleNode::on_configure(const State&) { return CallbackReturn::SUCCESS; }
CallbackReturn LifecycleNode::on_cleanup(const State&) { return CallbackReturn::SUCCESS; }
CallbackReturn LifecycleNode::on_activate(const State&) { return CallbackReturn::SUCCESS; }
CallbackReturn LifecycleNode::on_deactivate(const State&) { return CallbackReturn::SUCCESS; }
CallbackReturn LifecycleNode::on_shutdown(const State&) { return CallbackReturn::SUCCESS; }
CallbackReturn LifecycleNode::on_error(const State& previous, const ErrorInfo& e) {
  get_logger().error("transition '" + e.transition.label + "' from " + previous.label +
                     " failed in " + e.failed_in.label + ": " + e.cause);
  return CallbackReturn::SUCCESS;
}

}  // namespace afford::lifecycle
