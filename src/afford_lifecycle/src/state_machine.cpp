#include "afford_lifecycle/state_machine.hpp"

#include <exception>

namespace afford::lifecycle {

const char* to_string(CallbackReturn r) {
  switch (r) {
    case CallbackReturn::SUCCESS: return "SUCCESS";
    case CallbackReturn::FAILURE: return "FAILURE";
    case CallbackReturn::ERROR: return "ERROR";
  }
  return "?";
}

State make_state(uint8_t id) {
  static const std::map<uint8_t, const char*> labels = {
      {state::kUnconfigured, "unconfigured"}, {state::kInactive, "inactive"},
      {state::kActive, "active"},             {state::kFinalized, "finalized"},
      {state::kConfiguring, "configuring"},   {state::kCleaningUp, "cleaningup"},
      {state::kShuttingDown, "shuttingdown"}, {state::kActivating, "activating"},
      {state::kDeactivating, "deactivating"}, {state::kErrorProcessing, "errorprocessing"}};
  auto it = labels.find(id);
  return State{it == labels.end() ? state::kUnknown : id, it == labels.end() ? "unknown" : it->second};
}

bool is_primary(uint8_t id) { return id >= state::kUnconfigured && id <= state::kFinalized; }

namespace {
// rcl_lifecycle's labels for the callback results.
constexpr const char* kSuccess = "transition_success";
constexpr const char* kFailure = "transition_failure";
constexpr const char* kError = "transition_error";
}  // namespace

StateMachine::StateMachine() {
  using namespace transition;
  using namespace state;
  edges_ = {
      {kConfigure, "configure", kUnconfigured, kConfiguring},
      {kCleanup, "cleanup", kInactive, kCleaningUp},
      {kActivate, "activate", kInactive, kActivating},
      {kDeactivate, "deactivate", kActive, kDeactivating},
      {kUnconfiguredShutdown, "shutdown", kUnconfigured, kShuttingDown},
      {kInactiveShutdown, "shutdown", kInactive, kShuttingDown},
      {kActiveShutdown, "shutdown", kActive, kShuttingDown},
      {kOnConfigureSuccess, kSuccess, kConfiguring, kInactive},
      {kOnConfigureFailure, kFailure, kConfiguring, kUnconfigured},
      {kOnConfigureError, kError, kConfiguring, kErrorProcessing},
      {kOnCleanupSuccess, kSuccess, kCleaningUp, kUnconfigured},
      {kOnCleanupFailure, kFailure, kCleaningUp, kInactive},
      {kOnCleanupError, kError, kCleaningUp, kErrorProcessing},
      {kOnActivateSuccess, kSuccess, kActivating, kActive},
      {kOnActivateFailure, kFailure, kActivating, kInactive},
      {kOnActivateError, kError, kActivating, kErrorProcessing},
      {kOnDeactivateSuccess, kSuccess, kDeactivating, kInactive},
      {kOnDeactivateFailure, kFailure, kDeactivating, kActive},
      {kOnDeactivateError, kError, kDeactivating, kErrorProcessing},
      {kOnShutdownSuccess, kSuccess, kShuttingDown, kFinalized},
      {kOnShutdownFailure, kFailure, kShuttingDown, kFinalized},
      {kOnShutdownError, kError, kShuttingDown, kErrorProcessing},
      {kOnErrorSuccess, kSuccess, kErrorProcessing, kUnconfigured},
      {kOnErrorFailure, kFailure, kErrorProcessing, kFinalized},
      {kOnErrorError, kError, kErrorProcessing, kFinalized},
  };
}

void StateMachine::set_callback(uint8_t transition_state_id, Callback cb) {
  std::lock_guard<std::mutex> lock(mutex_);
  callbacks_[transition_state_id] = std::move(cb);
}
void StateMachine::set_error_callback(ErrorCallback cb) {
  std::lock_guard<std::mutex> lock(mutex_);
  on_error_ = std::move(cb);
}
void StateMachine::set_observer(Observer obs) {
  std::lock_guard<std::mutex> lock(mutex_);
  observer_ = std::move(obs);
}

State StateMachine::current_state() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return make_state(current_);
}

std::vector<State> StateMachine::available_states() const {
  std::vector<State> out;
  for (uint8_t id : {state::kUnconfigured, state::kInactive, state::kActive, state::kFinalized,
                     state::kConfiguring, state::kCleaningUp, state::kShuttingDown,
                     state::kActivating, state::kDeactivating, state::kErrorProcessing})
    out.push_back(make_state(id));
  return out;
}

TransitionDescription StateMachine::describe(const Edge& e) const {
  return TransitionDescription{e.id, e.label, make_state(e.start), make_state(e.goal)};
}

std::vector<TransitionDescription> StateMachine::available_transitions() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<TransitionDescription> out;
  for (const auto& e : edges_)
    if (e.start == current_) out.push_back(describe(e));
  return out;
}

std::vector<TransitionDescription> StateMachine::transition_graph() const {
  std::vector<TransitionDescription> out;
  for (const auto& e : edges_) out.push_back(describe(e));
  return out;
}

const StateMachine::Edge* StateMachine::find(uint8_t from, uint8_t id) const {
  for (const auto& e : edges_)
    if (e.start == from && e.id == id) return &e;
  return nullptr;
}
const StateMachine::Edge* StateMachine::find(uint8_t from, const std::string& label) const {
  for (const auto& e : edges_)
    if (e.start == from && e.label == label) return &e;
  return nullptr;
}

TriggerResult StateMachine::trigger(uint8_t transition_id) {
  const Edge* e = nullptr;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (busy_ || !is_primary(current_)) {
      return {false, make_state(current_), std::nullopt,
              "a transition is already running (state " + make_state(current_).label + ")"};
    }
    e = find(current_, transition_id);
    if (!e || !is_primary(e->start)) {
      return {false, make_state(current_), std::nullopt,
              "no transition " + std::to_string(transition_id) + " from state " +
                  make_state(current_).label};
    }
    busy_ = true;
  }
  return run(*e);
}

TriggerResult StateMachine::trigger(const std::string& label) {
  uint8_t id = 0;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    const Edge* e = is_primary(current_) ? find(current_, label) : nullptr;
    if (!e) {
      return {false, make_state(current_), std::nullopt,
              "no transition '" + label + "' from state " + make_state(current_).label};
    }
    id = e->id;
  }
  return trigger(id);
}

void StateMachine::step(const Edge& e) {
  Observer obs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    current_ = e.goal;
    obs = observer_;
  }
  if (obs) obs(describe(e));
}

CallbackReturn StateMachine::call(uint8_t transition_state, const State& previous,
                                  std::string* cause) {
  Callback cb;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = callbacks_.find(transition_state);
    if (it != callbacks_.end()) cb = it->second;
  }
  if (!cb) return CallbackReturn::SUCCESS;
  try {
    const CallbackReturn r = cb(previous);
    if (r == CallbackReturn::ERROR) *cause = "callback returned ERROR";
    return r;
  } catch (const std::exception& ex) {
    *cause = std::string("exception in callback: ") + ex.what();
  } catch (...) {
    *cause = "exception in callback (not a std::exception)";
  }
  return CallbackReturn::ERROR;
}

TriggerResult StateMachine::run(const Edge& e) {
  const State previous = make_state(e.start);
  step(e);  // into the transition state
  std::string cause;
  const CallbackReturn r = call(e.goal, previous, &cause);
  const char* label = r == CallbackReturn::SUCCESS ? kSuccess
                      : r == CallbackReturn::FAILURE ? kFailure : kError;
  const Edge* result = find(e.goal, label);
  step(*result);
  if (result->goal == state::kErrorProcessing) {
    ErrorInfo info{describe(e), make_state(e.goal), cause};
    ErrorCallback on_error;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      on_error = on_error_;
    }
    CallbackReturn er = CallbackReturn::SUCCESS;
    if (on_error) {
      try {
        er = on_error(previous, info);
      } catch (...) {
        er = CallbackReturn::ERROR;  // an error while handling an error: Finalized
      }
    }
    const char* elabel = er == CallbackReturn::SUCCESS ? kSuccess
                         : er == CallbackReturn::FAILURE ? kFailure : kError;
    step(*find(state::kErrorProcessing, elabel));
  }
  std::lock_guard<std::mutex> lock(mutex_);
  busy_ = false;
  return {true, make_state(current_), r, cause};
}

}  // namespace afford::lifecycle
