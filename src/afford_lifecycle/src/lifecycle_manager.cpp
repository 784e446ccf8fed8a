#include "afford_lifecycle/lifecycle_manager.hpp"

#include <algorithm>

#include "afford_lifecycle/lifecycle_types.hpp"

namespace afford::lifecycle {

using namespace std::chrono_literals;
namespace srvs = lifecycle_msgs::srv;
using Manage = nav2_msgs::srv::ManageLifecycleNodes;
using Trigger = std_srvs::srv::Trigger;

namespace {
std::chrono::nanoseconds ns(std::chrono::duration<double> d) {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(d);
}
// The primary state each transition ends in when it succeeds.
uint8_t goal_of(uint8_t t) {
  switch (t) {
    case transition::kConfigure: return state::kInactive;
    case transition::kCleanup: return state::kUnconfigured;
    case transition::kActivate: return state::kActive;
    case transition::kDeactivate: return state::kInactive;
    default: return state::kFinalized;  // the shutdowns
  }
}
// The primary state each transition starts from; none (255, no state's id) for the shutdowns,
// which start from several.
uint8_t start_of(uint8_t t) {
  switch (t) {
    case transition::kConfigure: return state::kUnconfigured;
    case transition::kCleanup: return state::kInactive;
    case transition::kActivate: return state::kInactive;
    case transition::kDeactivate: return state::kActive;
    default: return 255;
  }
}
const char* label_of(uint8_t t) {
  switch (t) {
    case transition::kConfigure: return "configure";
    case transition::kCleanup: return "cleanup";
    case transition::kActivate: return "activate";
    case transition::kDeactivate: return "deactivate";
    default: return "shutdown";
  }
}
}  // namespace

// nav2_util::LifecycleServiceClient: change_state and get_state of one managed node. Discovery
// of the node's services may take longer than a short service_timeout on a loaded machine, so
// the wait for the service gets at least kDiscoveryWait; the call itself gets service_timeout.
constexpr auto kDiscoveryWait = std::chrono::seconds(3);
// How often the supervision timer looks at the bonds (a broken bond is acted on within this of
// the bond declaring it broken; nav2's bond timer uses 200 ms).
constexpr auto kSupervisionPeriod = std::chrono::milliseconds(20);
class ManagedNodeClient {
 public:
  ManagedNodeClient(runtime::Node& node, const std::string& name)
      : change(node.create_client<srvs::ChangeState>(name + "/change_state")),
        get(node.create_client<srvs::GetState>(name + "/get_state")) {}
  // nullopt: no reply in time.
  std::optional<bool> change_state(uint8_t id, std::chrono::nanoseconds timeout) {
    if (!change->wait_for_service(std::max<std::chrono::nanoseconds>(timeout, kDiscoveryWait))) return std::nullopt;
    srvs::ChangeState_Request req;
    req.transition().id(id);
    auto r = change->call(req, timeout);
    if (!r) return std::nullopt;
    return r->success();
  }
  std::optional<uint8_t> get_state(std::chrono::nanoseconds timeout,
                                   std::chrono::nanoseconds discovery = kDiscoveryWait) {
    if (!get->wait_for_service(std::max<std::chrono::nanoseconds>(timeout, discovery))) return std::nullopt;
    auto r = get->call(srvs::GetState_Request(), timeout);
    if (!r) return std::nullopt;
    return r->current_state().id();
  }
  std::shared_ptr<runtime::Client<srvs::ChangeState>> change;
  std::shared_ptr<runtime::Client<srvs::GetState>> get;
};

LifecycleManager::LifecycleManager(std::shared_ptr<runtime::Context> ctx, const std::string& name,
                                   runtime::NodeOptions options)
    : runtime::Node(std::move(ctx), name, std::move(options)) {
  node_names_ = declare_parameter<std::vector<std::string>>("node_names", {});
  autostart_ = declare_parameter<bool>("autostart", false);
  bond_timeout_ = std::chrono::duration<double>(declare_parameter<double>("bond_timeout", 4.0));
  service_timeout_ = std::chrono::duration<double>(declare_parameter<double>("service_timeout", 5.0));
  discovery_timeout_ = std::chrono::duration<double>(declare_parameter<double>("discovery_timeout", 20.0));
  attempt_respawn_ = declare_parameter<bool>("attempt_respawn_reconnection", true);
  respawn_max_ = std::chrono::duration<double>(declare_parameter<double>("bond_respawn_max_duration", 10.0));
  for (const auto& n : node_names_) {
    clients_[n] = std::make_unique<ManagedNodeClient>(*this, n);
    if (bond_timeout_.count() > 0) {
      Bond::Options o;
      o.heartbeat_timeout = bond_timeout_;
      o.heartbeat_period = std::chrono::duration<double>(0.1);
      bonds_[n] = std::make_unique<Bond>(*this, "bond", n, o);
    }
  }

  manage_srv_ = create_service<Manage>(
      "~/manage_nodes", [this](const Manage::Request& req, Manage::Response& resp) {
        if (req.command() > static_cast<uint8_t>(Command::Cleanup)) {
          get_logger().error("manage_nodes: unknown command " + std::to_string(req.command()));
          resp.success(false);
          return;
        }
        resp.success(manage(static_cast<Command>(req.command())));
      });
  is_active_srv_ = create_service<Trigger>(
      "~/is_active", [this](const Trigger::Request&, Trigger::Response& resp) {
        resp.success(active_.load());
        resp.message(active_ ? "active" : "inactive");
      });
  supervision_group_ = create_callback_group(runtime::CallbackGroup::Type::MutuallyExclusive);
  if (autostart_) {
    // nav2's init timer: once, as soon as an executor spins the manager.
    autostart_timer_ = create_wall_timer(1ms, [this] {
      autostart_timer_->cancel();
      startup();
    }, supervision_group_);
  }
  supervision_timer_ = create_wall_timer(kSupervisionPeriod, [this] { supervise(); }, supervision_group_);
}

LifecycleManager::~LifecycleManager() {
  // Owner's contract, as for any node: no executor runs its callbacks any more. The timers are
  // cancelled and a command in progress (a service call) is waited for.
  if (autostart_timer_) autostart_timer_->cancel();
  supervision_timer_->cancel();
  std::lock_guard<std::recursive_mutex> lock(op_mutex_);
  bonds_.clear();
}

std::vector<LifecycleManager::Event> LifecycleManager::events() const {
  std::lock_guard<std::mutex> lock(events_mutex_);
  return events_;
}

void LifecycleManager::record(Event::Kind kind, const std::string& node, uint8_t transition) {
  std::lock_guard<std::mutex> lock(events_mutex_);
  events_.push_back({kind, node, transition, std::chrono::steady_clock::now()});
}

bool LifecycleManager::manage(Command c) {
  std::lock_guard<std::recursive_mutex> lock(op_mutex_);
  respawn_waiting_ = false;  // an explicit command ends a respawn wait
  return run(c);
}

bool LifecycleManager::run(Command c) {
  using namespace transition;
  bool ok = false;
  switch (c) {
    case Command::Startup:
      get_logger().info("Starting managed nodes bringup...");
      ok = wait_for_nodes() && change_all(kConfigure, false) && change_all(kActivate, false);
      active_ = ok;
      get_logger().info(ok ? "Managed nodes are active" : "Failed to bring up all requested nodes. Aborting bringup.");
      return ok;
    case Command::Configure:
      return change_all(kConfigure, false);
    case Command::Cleanup:
      active_ = false;
      return change_all(kCleanup, false);
    case Command::Pause:
      active_ = false;
      return change_all(kDeactivate, false);
    case Command::Resume:
      ok = change_all(kActivate, false);
      active_ = ok;
      return ok;
    case Command::Reset:
      active_ = false;
      return change_all(kDeactivate, false) && change_all(kCleanup, false);
    case Command::Shutdown:
      active_ = false;
      get_logger().info("Shutting down managed nodes...");
      // nav2: deactivate, cleanup, then shutdown (from Unconfigured); a step that finds a node
      // already past it is tolerated (hard), so the set ends Finalized whatever state it was in.
      change_all(kDeactivate, true);
      change_all(kCleanup, true);
      ok = change_all(kUnconfiguredShutdown, true);
      for (auto& [n, b] : bonds_) b->stop(false);
      return ok;
  }
  return false;
}

bool LifecycleManager::wait_for_nodes() {
  // All nodes at once: their services are discovered in parallel, so the wait is the slowest
  // node's, not the sum (the manager may start together with the containers that load them).
  const auto start = std::chrono::steady_clock::now();
  const auto until = start + ns(discovery_timeout_);
  auto left = [&] { return std::max<std::chrono::nanoseconds>(until - std::chrono::steady_clock::now(), 0ns); };
  for (const auto& n : node_names_) {
    auto& c = *clients_.at(n);
    if (!c.change->wait_for_service(left()) || !c.get->wait_for_service(left())) {
      get_logger().error("Managed node " + n + " offers no " + n + "/change_state and " + n +
                         "/get_state after " + std::to_string(discovery_timeout_.count()) +
                         " s (discovery_timeout); is it running?");
      return false;
    }
  }
  const auto took = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start);
  get_logger().info("Found the lifecycle services of all " + std::to_string(node_names_.size()) +
                    " managed nodes after " + std::to_string(static_cast<int>(took.count())) + " ms");
  return true;
}

bool LifecycleManager::change_all(uint8_t transition, bool hard) {
  std::vector<std::string> order = node_names_;
  if (transition != transition::kConfigure && transition != transition::kActivate)
    std::reverse(order.begin(), order.end());
  for (const auto& n : order) {
    if (n == skip_) continue;
    if (!change_one(n, transition) && !hard) return false;
  }
  return true;
}

bool LifecycleManager::change_one(const std::string& node, uint8_t transition) {
  auto& client = *clients_.at(node);
  const auto timeout = ns(service_timeout_);
  if (transition == transition::kDeactivate || transition == transition::kCleanup ||
      transition == transition::kUnconfiguredShutdown) {
    stop_bond(node);  // nav2 erases the bond on deactivate; we do it first so it can't fire
  }
  get_logger().info(std::string("Transitioning ") + node + " to " + label_of(transition));
  // The shutdown id depends on where the node is; ask it (also skips nodes already there).
  uint8_t id = transition;
  if (transition == transition::kUnconfiguredShutdown || transition == transition::kCleanup ||
      transition == transition::kDeactivate) {
    const auto s = client.get_state(timeout);
    if (!s) {
      record(Event::Kind::TransitionFailed, node, transition);
      return false;
    }
    if (*s == goal_of(transition) || *s == state::kFinalized) return true;  // nothing to do
    if (transition == transition::kUnconfiguredShutdown)
      id = *s == state::kInactive ? transition::kInactiveShutdown
           : *s == state::kActive ? transition::kActiveShutdown : transition::kUnconfiguredShutdown;
    else if (transition == transition::kCleanup && *s == state::kUnconfigured) return true;
    else if (transition == transition::kDeactivate && *s != state::kActive) return true;
  }
  // Timed out: the node may still have got there (a slow on_configure). Believe get_state,
  // asking again while the node is still in the transition state (or busy and silent).
  // The node answers get_state only once its callback is done, so give each query more
  // room than the change_state call had.
  const auto state_after_timeout = [&] {
    std::optional<uint8_t> s;
    const auto verify_timeout = 2 * timeout + std::chrono::seconds(1);
    for (int i = 0; i < 5; ++i) {
      s = client.get_state(verify_timeout);
      if (s && is_primary(*s)) break;
    }
    return s;
  };
  auto reply = client.change_state(id, timeout);
  std::optional<uint8_t> s;
  if (!reply) {
    s = state_after_timeout();
    if (s && *s == start_of(id)) {
      // Still where it started: the request most likely never reached the node. A node that
      // came back under the same name (a respawn) is not yet matched by this client while the
      // dead one's endpoints still are (until its lease ends), so the call went to the dead one
      // alone. Ask once more.
      get_logger().warn(std::string("change_state(") + label_of(transition) + ") of " + node +
                        " timed out and the node is still " + make_state(*s).label + ": asking again");
      reply = client.change_state(id, timeout);
      if (!reply) s = state_after_timeout();
    }
  }
  bool reached = reply.value_or(false);
  if (!reply) {
    reached = s && *s == goal_of(transition);
    get_logger().warn(std::string("change_state(") + label_of(transition) + ") of " + node +
                      " timed out; get_state says " + (s ? make_state(*s).label : "nothing") +
                      (reached ? ": accepted" : ": failed"));
  } else if (reached) {
    s = client.get_state(timeout);
    reached = s && *s == goal_of(transition);
  }
  if (!reached) {
    get_logger().error("Failed to change state for node: " + node);
    record(Event::Kind::TransitionFailed, node, transition);
    return false;
  }
  record(Event::Kind::Transition, node, transition);
  if (auto it = bonds_.find(node); transition == transition::kActivate && it != bonds_.end()) {
    auto& bond = it->second;
    bond->start();
    // The node's side beats from the moment it is Active; a heartbeat or two is enough.
    if (!bond->wait_until_formed(std::max<std::chrono::nanoseconds>(ns(bond_timeout_), kDiscoveryWait))) {
      bond->stop(false);
      get_logger().error("Server " + node + " was unable to be reached after " +
                         std::to_string(bond_timeout_.count()) + "s by bond.");
      record(Event::Kind::TransitionFailed, node, transition);
      return false;
    }
  }
  return true;
}

void LifecycleManager::stop_bond(const std::string& node) {
  if (auto it = bonds_.find(node); it != bonds_.end()) it->second->stop(false);
}

void LifecycleManager::supervise() {
  std::unique_lock<std::recursive_mutex> op(op_mutex_, std::try_to_lock);
  if (!op.owns_lock()) return;  // a command is running; the next tick looks again
  check_bonds();
  check_respawn();
}

void LifecycleManager::check_bonds() {
  for (const auto& n : node_names_) {
    auto it = bonds_.find(n);
    if (it == bonds_.end() || !it->second->is_running() || !it->second->is_broken()) continue;
    get_logger().error("CRITICAL FAILURE: SERVER " + n + " IS DOWN after not receiving a heartbeat for " +
                       std::to_string(it->second->silence().count()) + " ms. Shutting down related nodes.");
    record(Event::Kind::BondBroken, n);
    for (auto& [name, b] : bonds_) b->stop(false);
    // Hard reset of the whole set: every other node goes back to Unconfigured (the dead one is
    // skipped: asking it would only wait out the service timeouts).
    active_ = false;
    skip_ = n;
    change_all(transition::kDeactivate, true);
    change_all(transition::kCleanup, true);
    skip_.clear();
    record(Event::Kind::Reset, "");
    if (attempt_respawn_) {
      respawn_waiting_ = true;
      respawn_since_ = respawn_last_check_ = std::chrono::steady_clock::now();
      get_logger().info("Waiting up to " + std::to_string(respawn_max_.count()) +
                        " s for the managed nodes to come back");
    }
    return;
  }
}

void LifecycleManager::check_respawn() {
  if (!respawn_waiting_) return;
  const auto now = std::chrono::steady_clock::now();
  if (now - respawn_last_check_ < 1s) return;
  respawn_last_check_ = now;
  bool all = true;
  for (const auto& n : node_names_) {
    if (!clients_.at(n)->get_state(500ms)) {
      all = false;
      break;
    }
  }
  if (all) {
    respawn_waiting_ = false;
    get_logger().info("Managed nodes are reachable again: starting them up");
    record(Event::Kind::RespawnStartup, "");
    run(Command::Startup);
  } else if (now - respawn_since_ > respawn_max_) {
    respawn_waiting_ = false;
    get_logger().error("Failed to bring up all requested nodes after " +
                       std::to_string(respawn_max_.count()) + "s, aborting.");
    record(Event::Kind::RespawnGaveUp, "");
  }
}

}  // namespace afford::lifecycle
