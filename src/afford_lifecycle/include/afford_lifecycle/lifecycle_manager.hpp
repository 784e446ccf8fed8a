// A lifecycle manager with nav2_lifecycle_manager's semantics:
//   parameters  node_names (bring-up order), autostart (false), bond_timeout (4.0 s, 0 = no
//               bonds), service_timeout (5.0 s), attempt_respawn_reconnection (true),
//               bond_respawn_max_duration (10.0 s), discovery_timeout (20.0 s; not in nav2,
//               whose manager waits for the nodes' services without a bound)
//   services    ~/manage_nodes (nav2_msgs/ManageLifecycleNodes: STARTUP 0, PAUSE 1, RESUME 2,
//               RESET 3, SHUTDOWN 4, CONFIGURE 5, CLEANUP 6), ~/is_active (std_srvs/Trigger)
// STARTUP first waits, for all nodes at once, until every node's change_state and get_state
// services are discovered (up to discovery_timeout), so the manager may be started together
// with the processes and containers of its nodes. Configure and activate go through node_names
// in order; deactivate, cleanup and shutdown in reverse. A change_state call that times out is
// not a failure by itself: the manager asks get_state and accepts the transition when the node
// reached the goal state.
//
// Supervision (as nav2's checkBondConnections): after ACTIVATE the manager forms a bond with the
// node and waits up to bond_timeout for it. When a bond breaks (no heartbeat for bond_timeout;
// the process died) the manager logs "CRITICAL FAILURE: SERVER <n> IS DOWN after not receiving a
// heartbeat for <ms> ms", hard-resets the whole set (deactivate + cleanup of every other node,
// in reverse order, failures ignored) and, with attempt_respawn_reconnection, checks once a second for
// bond_respawn_max_duration whether every node answers get_state again; if they all do it runs
// STARTUP, otherwise it gives up and stays inactive.
//
// Supervision and autostart run on the executor that spins the manager, as timers in a
// MutuallyExclusive callback group of their own (nav2's bond timer and init timer): the bond
// check every 20 ms, skipped while a command runs. A command blocks the thread it runs on (it
// waits for the nodes' replies), so spin the manager with at least two threads, or alone on its
// executor, when its nodes share that executor (afford_lifecycle_manager spins a two-thread
// executor; in a container, use --executor multi or isolated).
//
// A component (afford_composition): `afford component load /container afford_lifecycle
// afford::lifecycle::LifecycleManager -p node_names:="[a, b]"` loads it into a container.
#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "afford_lifecycle/bond.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/node.hpp"

namespace afford::lifecycle {

class ManagedNodeClient;  // lifecycle_manager.cpp: change_state / get_state clients of one node

class LifecycleManager : public runtime::Node {
 public:
  enum class Command : uint8_t {
    Startup = 0, Pause = 1, Resume = 2, Reset = 3, Shutdown = 4, Configure = 5, Cleanup = 6
  };
  // What happened, for tests and logs (also printed by the logger).
  struct Event {
    enum class Kind { Transition, TransitionFailed, BondBroken, Reset, RespawnStartup, RespawnGaveUp };
    Kind kind;
    std::string node;       // the managed node concerned (empty for set-wide events)
    uint8_t transition = 0;
    std::chrono::steady_clock::time_point when;
  };

  LifecycleManager(std::shared_ptr<runtime::Context> ctx, const std::string& name = "lifecycle_manager",
                   runtime::NodeOptions options = {});
  // The component constructor (afford_composition), named "lifecycle_manager".
  LifecycleManager(std::shared_ptr<runtime::Context> ctx, const runtime::NodeOptions& options)
      : LifecycleManager(std::move(ctx), "lifecycle_manager", options) {}
  ~LifecycleManager() override;

  bool manage(Command c);
  bool startup() { return manage(Command::Startup); }
  bool shutdown() { return manage(Command::Shutdown); }
  bool is_active() const { return active_; }
  const std::vector<std::string>& node_names() const { return node_names_; }
  std::vector<Event> events() const;

 private:
  bool run(Command c);
  bool wait_for_nodes();  // every node's lifecycle services discovered, within discovery_timeout
  bool change_all(uint8_t transition, bool hard);
  bool change_one(const std::string& node, uint8_t transition);
  void record(Event::Kind kind, const std::string& node, uint8_t transition = 0);
  void stop_bond(const std::string& node);
  void supervise();  // one tick of the supervision timer
  void check_bonds();
  void check_respawn();

  std::vector<std::string> node_names_;
  bool autostart_ = false;
  std::chrono::duration<double> bond_timeout_{4.0};
  std::chrono::duration<double> service_timeout_{5.0};
  std::chrono::duration<double> discovery_timeout_{20.0};
  bool attempt_respawn_ = true;
  std::chrono::duration<double> respawn_max_{10.0};

  std::map<std::string, std::unique_ptr<ManagedNodeClient>> clients_;
  std::map<std::string, std::unique_ptr<Bond>> bonds_;
  std::shared_ptr<void> manage_srv_, is_active_srv_;
  std::recursive_mutex op_mutex_;  // one command at a time; supervision runs between commands
  std::atomic<bool> active_{false};
  bool respawn_waiting_ = false;
  std::string skip_;  // a dead node left out of a hard reset
  std::chrono::steady_clock::time_point respawn_since_, respawn_last_check_;
  mutable std::mutex events_mutex_;
  std::vector<Event> events_;
  std::shared_ptr<runtime::CallbackGroup> supervision_group_;
  std::shared_ptr<runtime::Timer> autostart_timer_, supervision_timer_;
};

}  // namespace afford::lifecycle
