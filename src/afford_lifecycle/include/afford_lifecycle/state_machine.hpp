// ROS 2's managed-node state machine (rcl_lifecycle's default state machine), with no DDS in it:
// the primary and transition states with lifecycle_msgs' ids and rcl's labels, the 25
// transitions, and the rules for callback results:
//   SUCCESS -> the transition's goal state; FAILURE -> back where it started (configure failure
//   -> Unconfigured, shutdown failure -> Finalized); ERROR or an exception -> ErrorProcessing,
//   whose callback decides Unconfigured (SUCCESS) or Finalized (anything else).
// LifecycleNode puts the lifecycle_msgs services and transition_event topic on top of it.
#pragma once

#include <cstdint>
#include <functional>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace afford::lifecycle {

// lifecycle_msgs/msg/State ids.
namespace state {
constexpr uint8_t kUnknown = 0;
constexpr uint8_t kUnconfigured = 1;
constexpr uint8_t kInactive = 2;
constexpr uint8_t kActive = 3;
constexpr uint8_t kFinalized = 4;
constexpr uint8_t kConfiguring = 10;
constexpr uint8_t kCleaningUp = 11;
constexpr uint8_t kShuttingDown = 12;
constexpr uint8_t kActivating = 13;
constexpr uint8_t kDeactivating = 14;
constexpr uint8_t kErrorProcessing = 15;
}  // namespace state

// lifecycle_msgs/msg/Transition ids.
namespace transition {
constexpr uint8_t kCreate = 0;
constexpr uint8_t kConfigure = 1;
constexpr uint8_t kCleanup = 2;
constexpr uint8_t kActivate = 3;
constexpr uint8_t kDeactivate = 4;
constexpr uint8_t kUnconfiguredShutdown = 5;
constexpr uint8_t kInactiveShutdown = 6;
constexpr uint8_t kActiveShutdown = 7;
constexpr uint8_t kDestroy = 8;
constexpr uint8_t kOnConfigureSuccess = 10, kOnConfigureFailure = 11, kOnConfigureError = 12;
constexpr uint8_t kOnCleanupSuccess = 20, kOnCleanupFailure = 21, kOnCleanupError = 22;
constexpr uint8_t kOnActivateSuccess = 30, kOnActivateFailure = 31, kOnActivateError = 32;
constexpr uint8_t kOnDeactivateSuccess = 40, kOnDeactivateFailure = 41, kOnDeactivateError = 42;
constexpr uint8_t kOnShutdownSuccess = 50, kOnShutdownFailure = 51, kOnShutdownError = 52;
constexpr uint8_t kOnErrorSuccess = 60, kOnErrorFailure = 61, kOnErrorError = 62;
}  // namespace transition

// What a transition callback returns (the ids are lifecycle_msgs' CALLBACK_* 97..99).
enum class CallbackReturn : uint8_t { SUCCESS = 97, FAILURE = 98, ERROR = 99 };
const char* to_string(CallbackReturn r);

struct State {
  uint8_t id = state::kUnknown;
  std::string label;
  bool operator==(const State& o) const { return id == o.id; }
};

struct TransitionDescription {
  uint8_t id = 0;
  std::string label;
  State start;
  State goal;
};

// Why the node went to ErrorProcessing: the transition that failed and the cause. rclcpp's
// on_error gets only the previous state; ours also says what happened.
struct ErrorInfo {
  TransitionDescription transition;  // e.g. configure (1): configuring -> inactive
  State failed_in;                   // the transition state whose callback failed
  std::string cause;                 // "callback returned ERROR" or the exception's what()
};

// rcl's labels: "unconfigured", "configuring", ...; "unknown" for other ids.
State make_state(uint8_t id);
bool is_primary(uint8_t state_id);

// What trigger() did.
struct TriggerResult {
  bool accepted = false;            // false: no such transition from the current state
  State final_state;                // where the machine ended
  std::optional<CallbackReturn> callback_result;  // of the transition state's callback
  std::string error;                // why it was rejected, or the cause of an ERROR
};

class StateMachine {
 public:
  // The callback of a transition state (configuring, cleaningup, shuttingdown, activating,
  // deactivating); gets the primary state the transition started from.
  using Callback = std::function<CallbackReturn(const State& previous)>;
  using ErrorCallback = std::function<CallbackReturn(const State& previous, const ErrorInfo&)>;
  // Called for every step: primary -> transition state and transition state -> next state.
  using Observer = std::function<void(const TransitionDescription& step)>;

  StateMachine();
  // Callbacks not set return SUCCESS (the error callback: SUCCESS too, as rclcpp's default).
  void set_callback(uint8_t transition_state_id, Callback cb);
  void set_error_callback(ErrorCallback cb);
  void set_observer(Observer obs);

  State current_state() const;
  // The 10 registered states (primary 1..4 and transition 10..15), as rcl registers them.
  std::vector<State> available_states() const;
  // The transitions leaving the current state.
  std::vector<TransitionDescription> available_transitions() const;
  // Every transition of the machine.
  std::vector<TransitionDescription> transition_graph() const;

  // Runs a transition by id (1..7) from the current primary state, to completion.
  // Rejected (accepted=false) when the id does not leave the current state, or while another
  // transition is running (a callback that triggers a transition is refused, as in rcl).
  TriggerResult trigger(uint8_t transition_id);
  // By label ("configure", "shutdown", ...); "shutdown" picks the one leaving the current state.
  TriggerResult trigger(const std::string& label);

 private:
  struct Edge {
    uint8_t id;
    std::string label;
    uint8_t start, goal;
  };
  const Edge* find(uint8_t from, uint8_t id) const;
  const Edge* find(uint8_t from, const std::string& label) const;
  TriggerResult run(const Edge& e);
  // Runs one callback, turning exceptions into ERROR with their message.
  CallbackReturn call(uint8_t transition_state, const State& previous, std::string* cause);
  TransitionDescription describe(const Edge& e) const;
  void step(const Edge& e);

  std::vector<Edge> edges_;
  std::map<uint8_t, Callback> callbacks_;
  ErrorCallback on_error_;
  Observer observer_;
  mutable std::mutex mutex_;
  uint8_t current_ = state::kUnconfigured;
  bool busy_ = false;
};

}  // namespace afford::lifecycle
