// LifecycleNode over DDS: the lifecycle_msgs services answer a client in another participant as
// rclcpp_lifecycle's do, transition_event reports every step, lifecycle publishers send only
// while Active, and a throwing callback ends in ErrorProcessing with its cause.
#include <std_msgs/msg/String.h>

#include <atomic>
#include <set>
#include <stdexcept>

#include "afford_lifecycle/lifecycle_node.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::lifecycle;
using namespace afford::runtime::testing;
using afford::testing::scaled;
namespace srvs = lifecycle_msgs::srv;

namespace {
constexpr int kDomain = 70;

class Talker : public LifecycleNode {
 public:
  Talker(std::shared_ptr<afford::runtime::Context> ctx, const std::string& name)
      : LifecycleNode(std::move(ctx), name) {}
  std::shared_ptr<LifecyclePublisher<std_msgs::msg::String>> pub;
  std::atomic<bool> throw_in_activate{false};
  std::optional<ErrorInfo> last_error;

 protected:
  CallbackReturn on_configure(const State&) override {
    pub = create_lifecycle_publisher<std_msgs::msg::String>("~/chatter", afford::runtime::QoS(10));
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_activate(const State&) override {
    if (throw_in_activate) throw std::runtime_error("camera not found");
    return CallbackReturn::SUCCESS;
  }
  CallbackReturn on_error(const State& prev, const ErrorInfo& e) override {
    last_error = e;
    return LifecycleNode::on_error(prev, e);
  }
};

std::string unique(const std::string& base) {
  return base + "_" + std::to_string(getpid());
}

struct Fixture : ::testing::Test {
  std::shared_ptr<afford::runtime::Context> server_ctx = make_context(kDomain);
  std::shared_ptr<afford::runtime::Context> client_ctx = make_context(kDomain);
  std::string name = unique(::testing::UnitTest::GetInstance()->current_test_info()->name());
  std::shared_ptr<Talker> node = std::make_shared<Talker>(server_ctx, name);
  std::shared_ptr<afford::runtime::Node> caller = std::make_shared<afford::runtime::Node>(client_ctx, "caller");
  Spinner spinner{server_ctx};
  void SetUp() override {
    spinner.add(node);
    spinner.start();
  }
  // One client per service for the whole test: each new client would wait for discovery again
  // (seconds on a loaded machine). Waits are long enough for a busy machine and always bounded.
  std::shared_ptr<afford::runtime::Client<srvs::ChangeState>> change_client =
      caller->create_client<srvs::ChangeState>("/" + name + "/change_state");
  std::shared_ptr<afford::runtime::Client<srvs::GetState>> get_client =
      caller->create_client<srvs::GetState>("/" + name + "/get_state");
  bool change(uint8_t id, const std::string& label = "") {
    EXPECT_TRUE(change_client->wait_for_service(scaled(10s))) << "no " << change_client->service_name();
    srvs::ChangeState_Request req;
    req.transition().id(id);
    req.transition().label(label);
    auto r = change_client->call(req, 10s);
    EXPECT_TRUE(r.has_value()) << "no reply from " << change_client->service_name();
    return r && r->success();
  }
  uint8_t remote_state() {
    EXPECT_TRUE(get_client->wait_for_service(scaled(10s))) << "no " << get_client->service_name();
    auto r = get_client->call(srvs::GetState_Request(), 10s);
    EXPECT_TRUE(r.has_value()) << "no reply from " << get_client->service_name();
    return r ? r->current_state().id() : 255;
  }
};
}  // namespace

TEST_F(Fixture, ServicesDriveTheStateMachineFromAnotherParticipant) {
  EXPECT_EQ(remote_state(), state::kUnconfigured);
  EXPECT_FALSE(change(transition::kActivate));  // not from Unconfigured
  EXPECT_EQ(remote_state(), state::kUnconfigured);
  EXPECT_TRUE(change(transition::kConfigure));
  EXPECT_EQ(remote_state(), state::kInactive);
  EXPECT_TRUE(change(0, "activate"));  // label wins over id, as in rclcpp
  EXPECT_EQ(remote_state(), state::kActive);
  EXPECT_FALSE(change(0, "no_such_transition"));
  EXPECT_TRUE(change(transition::kDeactivate));
  EXPECT_TRUE(change(0, "shutdown"));
  EXPECT_EQ(remote_state(), state::kFinalized);
  EXPECT_EQ(node->get_current_state().id, state::kFinalized);
}

TEST_F(Fixture, StateAndTransitionQueries) {
  auto states = caller->create_client<srvs::GetAvailableStates>("/" + name + "/get_available_states");
  auto avail = caller->create_client<srvs::GetAvailableTransitions>("/" + name + "/get_available_transitions");
  auto graph = caller->create_client<srvs::GetAvailableTransitions>("/" + name + "/get_transition_graph");
  ASSERT_TRUE(states->wait_for_service(scaled(10s)) && avail->wait_for_service(scaled(10s)) && graph->wait_for_service(scaled(10s)));
  auto s = states->call(srvs::GetAvailableStates_Request(), 10s);
  ASSERT_TRUE(s);
  EXPECT_EQ(s->available_states().size(), 10u);
  auto a = avail->call(srvs::GetAvailableTransitions_Request(), 10s);
  ASSERT_TRUE(a);
  std::set<int> ids;
  for (const auto& t : a->available_transitions()) ids.insert(t.transition().id());
  EXPECT_EQ(ids, (std::set<int>{1, 5}));  // configure, shutdown from Unconfigured
  auto g = graph->call(srvs::GetAvailableTransitions_Request(), 10s);
  ASSERT_TRUE(g);
  EXPECT_EQ(g->available_transitions().size(), 25u);
}

TEST_F(Fixture, TransitionEventReportsEveryStep) {
  std::mutex m;
  std::vector<lifecycle_msgs::msg::TransitionEvent> events;
  auto sub = caller->create_subscription<lifecycle_msgs::msg::TransitionEvent>(
      "/" + name + "/transition_event", afford::runtime::QoS(10),
      [&](const lifecycle_msgs::msg::TransitionEvent& e) {
        std::lock_guard<std::mutex> lock(m);
        events.push_back(e);
      },
      [] { afford::runtime::SubscriptionOptions o; o.on_listener_thread = true; return o; }());
  ASSERT_TRUE(wait_until([&] { return sub->publisher_count() > 0; }));
  EXPECT_TRUE(change(transition::kConfigure));
  ASSERT_TRUE(wait_until([&] { std::lock_guard<std::mutex> lock(m); return events.size() >= 2; }));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(events[0].transition().id(), transition::kConfigure);
  EXPECT_EQ(events[0].start_state().id(), state::kUnconfigured);
  EXPECT_EQ(events[0].goal_state().id(), state::kConfiguring);
  EXPECT_EQ(events[1].transition().id(), transition::kOnConfigureSuccess);
  EXPECT_EQ(events[1].start_state().label(), "configuring");
  EXPECT_EQ(events[1].goal_state().label(), "inactive");
}

TEST_F(Fixture, LifecyclePublisherSendsOnlyWhileActive) {
  std::atomic<int> got{0};
  auto sub = caller->create_subscription<std_msgs::msg::String>(
      "/" + name + "/chatter", afford::runtime::QoS(10),
      [&](const std_msgs::msg::String&) { ++got; },
      [] { afford::runtime::SubscriptionOptions o; o.on_listener_thread = true; return o; }());
  ASSERT_EQ(node->configure().id, state::kInactive);
  ASSERT_TRUE(wait_until([&] { return sub->publisher_count() > 0; }));
  std_msgs::msg::String msg;
  msg.data("hello");
  EXPECT_FALSE(node->pub->is_activated());
  EXPECT_FALSE(node->pub->publish(msg));
  ASSERT_EQ(node->activate().id, state::kActive);
  EXPECT_TRUE(node->pub->is_activated());
  EXPECT_TRUE(node->pub->publish(msg));
  ASSERT_TRUE(wait_until([&] { return got == 1; }));
  ASSERT_EQ(node->deactivate().id, state::kInactive);
  EXPECT_FALSE(node->pub->publish(msg));
  std::this_thread::sleep_for(100ms);
  EXPECT_EQ(got, 1);
}

TEST_F(Fixture, ThrowingCallbackGoesThroughErrorProcessingWithItsCause) {
  node->throw_in_activate = true;
  EXPECT_TRUE(change(transition::kConfigure));
  EXPECT_FALSE(change(transition::kActivate));
  EXPECT_EQ(remote_state(), state::kUnconfigured);  // on_error succeeded
  ASSERT_TRUE(node->last_error.has_value());
  EXPECT_EQ(node->last_error->transition.id, transition::kActivate);
  EXPECT_EQ(node->last_error->failed_in.id, state::kActivating);
  EXPECT_NE(node->last_error->cause.find("camera not found"), std::string::npos);
  EXPECT_FALSE(node->pub->is_activated());
}
