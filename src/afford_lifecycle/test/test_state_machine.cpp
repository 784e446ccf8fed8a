// The pure state machine against rcl_lifecycle's default state machine: every transition id from
// every primary state (valid and invalid), every callback returning SUCCESS / FAILURE / ERROR or
// throwing, ErrorProcessing's own outcomes, labels, and the steps an observer sees.
#include <gtest/gtest.h>

#include <set>
#include <stdexcept>
#include <tuple>

#include "afford_lifecycle/state_machine.hpp"

using namespace afford::lifecycle;
namespace st = afford::lifecycle::state;
namespace tr = afford::lifecycle::transition;

namespace {
// Brings a fresh machine to a primary state with all-SUCCESS callbacks.
void reach(StateMachine& sm, uint8_t target) {
  switch (target) {
    case st::kUnconfigured: break;
    case st::kInactive: ASSERT_TRUE(sm.trigger(tr::kConfigure).accepted); break;
    case st::kActive:
      ASSERT_TRUE(sm.trigger(tr::kConfigure).accepted);
      ASSERT_TRUE(sm.trigger(tr::kActivate).accepted);
      break;
    case st::kFinalized: ASSERT_TRUE(sm.trigger(tr::kUnconfiguredShutdown).accepted); break;
  }
  ASSERT_EQ(sm.current_state().id, target);
}

// rcl's table: (start, transition id) -> the transition state it enters.
const std::map<std::pair<uint8_t, uint8_t>, uint8_t> kValid = {
    {{st::kUnconfigured, tr::kConfigure}, st::kConfiguring},
    {{st::kUnconfigured, tr::kUnconfiguredShutdown}, st::kShuttingDown},
    {{st::kInactive, tr::kCleanup}, st::kCleaningUp},
    {{st::kInactive, tr::kActivate}, st::kActivating},
    {{st::kInactive, tr::kInactiveShutdown}, st::kShuttingDown},
    {{st::kActive, tr::kDeactivate}, st::kDeactivating},
    {{st::kActive, tr::kActiveShutdown}, st::kShuttingDown},
};
// With every callback SUCCESS: where each valid transition ends.
const std::map<std::pair<uint8_t, uint8_t>, uint8_t> kGoal = {
    {{st::kUnconfigured, tr::kConfigure}, st::kInactive},
    {{st::kUnconfigured, tr::kUnconfiguredShutdown}, st::kFinalized},
    {{st::kInactive, tr::kCleanup}, st::kUnconfigured},
    {{st::kInactive, tr::kActivate}, st::kActive},
    {{st::kInactive, tr::kInactiveShutdown}, st::kFinalized},
    {{st::kActive, tr::kDeactivate}, st::kInactive},
    {{st::kActive, tr::kActiveShutdown}, st::kFinalized},
};
const uint8_t kPrimaries[] = {st::kUnconfigured, st::kInactive, st::kActive, st::kFinalized};
}  // namespace

TEST(StateMachine, StartsUnconfiguredWithRclLabels) {
  StateMachine sm;
  EXPECT_EQ(sm.current_state().id, 1);
  EXPECT_EQ(sm.current_state().label, "unconfigured");
  EXPECT_EQ(make_state(15).label, "errorprocessing");
  EXPECT_EQ(make_state(11).label, "cleaningup");
  EXPECT_EQ(make_state(99).label, "unknown");
  EXPECT_EQ(make_state(99).id, 0);
  const auto states = sm.available_states();
  ASSERT_EQ(states.size(), 10u);
  std::set<int> ids;
  for (const auto& s : states) ids.insert(s.id);
  EXPECT_EQ(ids, (std::set<int>{1, 2, 3, 4, 10, 11, 12, 13, 14, 15}));
}

TEST(StateMachine, TransitionGraphHasAllTwentyFiveTransitions) {
  StateMachine sm;
  const auto graph = sm.transition_graph();
  EXPECT_EQ(graph.size(), 25u);
  std::set<int> ids;
  for (const auto& t : graph) ids.insert(t.id);
  EXPECT_EQ(ids, (std::set<int>{1, 2, 3, 4, 5, 6, 7, 10, 11, 12, 20, 21, 22, 30, 31, 32, 40, 41,
                                42, 50, 51, 52, 60, 61, 62}));
  for (const auto& t : graph) {
    if (t.id == 12 || t.id == 22 || t.id == 32 || t.id == 42 || t.id == 52) {
      EXPECT_EQ(t.goal.id, st::kErrorProcessing) << int(t.id);
      EXPECT_EQ(t.label, "transition_error");
    }
  }
}

// Every id 0..99 from every primary state: accepted exactly when rcl's table has it, ending
// in the table's goal state; rejected ones leave the state alone.
TEST(StateMachine, EveryTransitionIdFromEveryPrimaryState) {
  for (uint8_t from : kPrimaries) {
    for (int id = 0; id <= 99; ++id) {
      StateMachine sm;
      reach(sm, from);
      std::vector<TransitionDescription> steps;
      sm.set_observer([&](const TransitionDescription& d) { steps.push_back(d); });
      const auto key = std::make_pair(from, static_cast<uint8_t>(id));
      const auto r = sm.trigger(static_cast<uint8_t>(id));
      if (kValid.count(key)) {
        EXPECT_TRUE(r.accepted) << int(from) << " " << id;
        EXPECT_EQ(r.final_state.id, kGoal.at(key)) << int(from) << " " << id;
        ASSERT_EQ(steps.size(), 2u);
        EXPECT_EQ(steps[0].id, id);
        EXPECT_EQ(steps[0].start.id, from);
        EXPECT_EQ(steps[0].goal.id, kValid.at(key));
        EXPECT_EQ(steps[1].start.id, kValid.at(key));
        EXPECT_EQ(steps[1].goal.id, kGoal.at(key));
        EXPECT_EQ(steps[1].label, "transition_success");
      } else {
        EXPECT_FALSE(r.accepted) << int(from) << " " << id;
        EXPECT_FALSE(r.error.empty());
        EXPECT_EQ(sm.current_state().id, from);
        EXPECT_TRUE(steps.empty());
      }
    }
  }
}

TEST(StateMachine, AvailableTransitionsFollowTheCurrentState) {
  for (uint8_t from : kPrimaries) {
    StateMachine sm;
    reach(sm, from);
    std::set<int> got, want;
    for (const auto& t : sm.available_transitions()) got.insert(t.id);
    for (const auto& [k, v] : kValid)
      if (k.first == from) want.insert(k.second);
    EXPECT_EQ(got, want) << int(from);
  }
}

TEST(StateMachine, ShutdownLabelPicksTheTransitionOfTheCurrentState) {
  for (uint8_t from : {st::kUnconfigured, st::kInactive, st::kActive}) {
    StateMachine sm;
    reach(sm, from);
    std::vector<int> ids;
    sm.set_observer([&](const TransitionDescription& d) { ids.push_back(d.id); });
    const auto r = sm.trigger(std::string("shutdown"));
    EXPECT_TRUE(r.accepted);
    EXPECT_EQ(r.final_state.id, st::kFinalized);
    ASSERT_FALSE(ids.empty());
    EXPECT_EQ(ids[0], from == st::kUnconfigured ? 5 : from == st::kInactive ? 6 : 7);
  }
  StateMachine done;
  reach(done, st::kFinalized);
  EXPECT_FALSE(done.trigger(std::string("shutdown")).accepted);
  EXPECT_FALSE(done.trigger(std::string("configure")).accepted);
  StateMachine sm;
  EXPECT_FALSE(sm.trigger(std::string("activate")).accepted);
  EXPECT_FALSE(sm.trigger(std::string("transition_success")).accepted);
  EXPECT_TRUE(sm.trigger(std::string("configure")).accepted);
  EXPECT_EQ(sm.current_state().id, st::kInactive);
}

// Each transition state's callback returning SUCCESS / FAILURE / ERROR / throwing, with the
// error callback succeeding: rcl's result transitions.
enum class Outcome { Success, Failure, Error, Throw };
struct Case {
  uint8_t from, id, transition_state;
  uint8_t on_success, on_failure;  // ERROR and throw go through ErrorProcessing -> Unconfigured
};
class CallbackOutcomes : public ::testing::TestWithParam<std::tuple<Case, Outcome>> {};

TEST_P(CallbackOutcomes, EndInRclsResultState) {
  const auto [c, outcome] = GetParam();
  StateMachine sm;
  reach(sm, c.from);
  std::optional<State> previous_seen;
  sm.set_callback(c.transition_state, [&, outcome = outcome](const State& prev) {
    previous_seen = prev;
    switch (outcome) {
      case Outcome::Success: return CallbackReturn::SUCCESS;
      case Outcome::Failure: return CallbackReturn::FAILURE;
      case Outcome::Error: return CallbackReturn::ERROR;
      case Outcome::Throw: throw std::runtime_error("sensor unplugged");
    }
    return CallbackReturn::SUCCESS;
  });
  std::optional<ErrorInfo> error_seen;
  std::optional<State> error_previous;
  sm.set_error_callback([&](const State& prev, const ErrorInfo& info) {
    error_previous = prev;
    error_seen = info;
    return CallbackReturn::SUCCESS;
  });
  std::vector<TransitionDescription> steps;
  sm.set_observer([&](const TransitionDescription& d) { steps.push_back(d); });

  const auto r = sm.trigger(c.id);
  ASSERT_TRUE(r.accepted);
  ASSERT_TRUE(previous_seen.has_value());
  EXPECT_EQ(previous_seen->id, c.from);
  const bool errs = outcome == Outcome::Error || outcome == Outcome::Throw;
  const uint8_t want = outcome == Outcome::Success ? c.on_success
                       : outcome == Outcome::Failure ? c.on_failure : st::kUnconfigured;
  EXPECT_EQ(r.final_state.id, want);
  EXPECT_EQ(sm.current_state().id, want);
  ASSERT_TRUE(r.callback_result.has_value());
  EXPECT_EQ(*r.callback_result, outcome == Outcome::Success   ? CallbackReturn::SUCCESS
                                : outcome == Outcome::Failure ? CallbackReturn::FAILURE
                                                              : CallbackReturn::ERROR);
  EXPECT_EQ(error_seen.has_value(), errs);
  if (errs) {
    // The error callback learns which transition failed, in which state, and why.
    EXPECT_EQ(error_seen->transition.id, c.id);
    EXPECT_EQ(error_seen->failed_in.id, c.transition_state);
    EXPECT_EQ(error_previous->id, c.from);
    if (outcome == Outcome::Throw) {
      EXPECT_NE(error_seen->cause.find("sensor unplugged"), std::string::npos) << error_seen->cause;
      EXPECT_NE(r.error.find("sensor unplugged"), std::string::npos);
    } else {
      EXPECT_NE(error_seen->cause.find("ERROR"), std::string::npos);
    }
    // Steps: into the transition state, into ErrorProcessing (id x2), out of it (60).
    ASSERT_EQ(steps.size(), 3u);
    EXPECT_EQ(steps[1].goal.id, st::kErrorProcessing);
    EXPECT_EQ(steps[1].id % 10, 2);
    EXPECT_EQ(steps[2].id, tr::kOnErrorSuccess);
  } else {
    ASSERT_EQ(steps.size(), 2u);
    EXPECT_EQ(steps[1].id % 10, outcome == Outcome::Success ? 0 : 1);
  }
}

const Case kCases[] = {
    {st::kUnconfigured, tr::kConfigure, st::kConfiguring, st::kInactive, st::kUnconfigured},
    {st::kInactive, tr::kCleanup, st::kCleaningUp, st::kUnconfigured, st::kInactive},
    {st::kInactive, tr::kActivate, st::kActivating, st::kActive, st::kInactive},
    {st::kActive, tr::kDeactivate, st::kDeactivating, st::kInactive, st::kActive},
    {st::kUnconfigured, tr::kUnconfiguredShutdown, st::kShuttingDown, st::kFinalized, st::kFinalized},
    {st::kInactive, tr::kInactiveShutdown, st::kShuttingDown, st::kFinalized, st::kFinalized},
    {st::kActive, tr::kActiveShutdown, st::kShuttingDown, st::kFinalized, st::kFinalized},
};
INSTANTIATE_TEST_SUITE_P(AllCallbacks, CallbackOutcomes,
                         ::testing::Combine(::testing::ValuesIn(kCases),
                                            ::testing::Values(Outcome::Success, Outcome::Failure,
                                                              Outcome::Error, Outcome::Throw)));

// ErrorProcessing's own result: SUCCESS -> Unconfigured, FAILURE / ERROR / throw -> Finalized.
TEST(StateMachine, ErrorCallbackOutcomes) {
  for (int mode = 0; mode < 4; ++mode) {
    StateMachine sm;
    sm.set_callback(st::kConfiguring, [](const State&) { return CallbackReturn::ERROR; });
    sm.set_error_callback([mode](const State&, const ErrorInfo&) {
      if (mode == 3) throw std::runtime_error("again");
      return mode == 0 ? CallbackReturn::SUCCESS
             : mode == 1 ? CallbackReturn::FAILURE : CallbackReturn::ERROR;
    });
    std::vector<int> ids;
    sm.set_observer([&](const TransitionDescription& d) { ids.push_back(d.id); });
    const auto r = sm.trigger(tr::kConfigure);
    EXPECT_EQ(r.final_state.id, mode == 0 ? st::kUnconfigured : st::kFinalized) << mode;
    ASSERT_EQ(ids.size(), 3u);
    EXPECT_EQ(ids[2], mode == 0 ? 60 : mode == 1 ? 61 : 62) << mode;
  }
}

TEST(StateMachine, ACallbackCannotStartAnotherTransition) {
  StateMachine sm;
  TriggerResult inner;
  State during;
  sm.set_callback(st::kConfiguring, [&](const State&) {
    during = sm.current_state();
    inner = sm.trigger(tr::kActivate);
    return CallbackReturn::SUCCESS;
  });
  EXPECT_TRUE(sm.trigger(tr::kConfigure).accepted);
  EXPECT_EQ(during.id, st::kConfiguring);
  EXPECT_FALSE(inner.accepted);
  EXPECT_EQ(sm.current_state().id, st::kInactive);
}

TEST(StateMachine, FullCycleBackToUnconfiguredAndAgain) {
  StateMachine sm;
  int configures = 0;
  sm.set_callback(st::kConfiguring, [&](const State&) { ++configures; return CallbackReturn::SUCCESS; });
  for (int i = 0; i < 2; ++i) {
    EXPECT_EQ(sm.trigger(tr::kConfigure).final_state.id, st::kInactive);
    EXPECT_EQ(sm.trigger(tr::kActivate).final_state.id, st::kActive);
    EXPECT_EQ(sm.trigger(tr::kDeactivate).final_state.id, st::kInactive);
    EXPECT_EQ(sm.trigger(tr::kCleanup).final_state.id, st::kUnconfigured);
  }
  EXPECT_EQ(configures, 2);
}
