// afford_components::PipelineComponent: what every pipeline stage's lifecycle node shares, so each
// component keeps only its parameters, topics and stage logic.
//   - DropCounts: the messages a stage dropped, per problem, and the one way a drop is logged;
//   - subscriptions and timers held while Active (made in on_activate, released on deactivate);
//   - refuse(): a configure that fails logs why.
#pragma once

#include <chrono>
#include <cstddef>
#include <map>
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "afford_lifecycle/lifecycle_node.hpp"

namespace afford_components {

// Drops per problem ("malformed", "out_of_order", ...). A stage's counts struct holds one.
class DropCounts {
 public:
  using Map = std::map<std::string, std::size_t>;
  void add(const std::string& problem) { ++by_problem_[problem]; ++total_; }
  std::size_t total() const { return total_; }
  std::size_t at(const std::string& problem) const { return by_problem_.at(problem); }
  std::size_t count(const std::string& problem) const { return by_problem_.count(problem); }
  Map::const_iterator begin() const { return by_problem_.begin(); }
  Map::const_iterator end() const { return by_problem_.end(); }
  // The first 20 drops are logged in full, then one in 100: a flood of bad input must not flood
  // the log, and the count in each line says how many went unlogged.
  bool worth_logging() const { return total_ <= 20 || total_ % 100 == 0; }

 private:
  Map by_problem_;
  std::size_t total_ = 0;
};

// The counters every stage has besides its own: drops per problem, messages that arrived while
// the node was not Active.
struct StageCounts {
  DropCounts dropped;
  std::size_t inactive = 0;
  std::size_t dropped_total() const { return dropped.total(); }
};

class PipelineComponent : public afford::lifecycle::LifecycleNode {
 public:
  using LifecycleNode::LifecycleNode;

 protected:
  using CallbackReturn = afford::lifecycle::CallbackReturn;
  using State = afford::lifecycle::State;

  bool active() const { return get_current_state().id == afford::lifecycle::state::kActive; }

  // Logs why configure fails; returns FAILURE.
  CallbackReturn refuse(const std::string& why) {
    get_logger().error(why);
    return CallbackReturn::FAILURE;
  }

  // Counts one drop of `problem` and logs "dropped <what>: <why> (<n> dropped so far)"; `why`
  // defaults to the problem.
  void count_drop(DropCounts& counts, const std::string& problem, const std::string& what,
                  const std::string& why = {}) {
    counts.add(problem);
    if (counts.worth_logging())
      get_logger().warn("dropped " + what + ": " + (why.empty() ? problem : why) + " (" +
                        std::to_string(counts.total()) + " dropped so far)");
  }

  // A subscription held while Active: made now (call it from on_activate), released by
  // release_while_active().
  template <class T, class F>
  void subscribe_while_active(const std::string& topic, const afford::runtime::QoS& qos, F&& callback) {
    while_active_.push_back(create_subscription<T>(topic, qos, std::forward<F>(callback)));
  }
  // A wall timer held while Active, cancelled by release_while_active().
  template <class F>
  void run_while_active(std::chrono::nanoseconds period, F&& callback) {
    auto timer = create_wall_timer(period, std::forward<F>(callback));
    while_active_.push_back(timer);
    timers_.push_back(timer);
  }
  // Cancels the timers and drops the subscriptions made while Active. A component with timers
  // calls it from its destructor too, before its members (which the callbacks use) go.
  void release_while_active() {
    for (auto& t : timers_) t->cancel();
    timers_.clear();
    while_active_.clear();
  }

  // Deactivating releases what was held while Active; a stage that does more overrides it and
  // calls this one.
  CallbackReturn on_deactivate(const State&) override {
    release_while_active();
    return CallbackReturn::SUCCESS;
  }

 private:
  std::vector<std::shared_ptr<void>> while_active_;
  std::vector<std::shared_ptr<afford::runtime::Timer>> timers_;
};

}  // namespace afford_components
