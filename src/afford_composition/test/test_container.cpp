// A running container, driven over DDS from another participant: load two components from two
// shared libraries with a name, a remap and a parameter, list them, bring them to Active through
// their lifecycle services and see messages flow, unload one, and survive a component whose
// constructor throws and a class that is not in the index.
#include <composition_interfaces/srv/ListNodes.h>
#include <composition_interfaces/srv/LoadNode.h>
#include <composition_interfaces/srv/UnloadNode.h>
#include <gtest/gtest.h>
#include <std_msgs/msg/String.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <thread>

#include "afford_composition/component_index.hpp"
#include "afford_composition/component_manager.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/ros_types.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace std::chrono_literals;
using namespace afford;
namespace ci = composition_interfaces::srv;

namespace {
constexpr int kDomain = 72;
constexpr int kManagerDomain = 142;  // LifecycleManagerComponent
std::shared_ptr<runtime::Context> make_context(int domain = kDomain) {
  runtime::Context::Options o;
  o.domain_id = domain;
  return runtime::Context::create(std::move(o));
}
using afford::testing::wait_until;
using afford::testing::scaled;

struct Container {
  std::shared_ptr<runtime::Context> ctx;
  std::shared_ptr<composition::ComponentManager> manager;
  std::thread spinner;
  Container(composition::ExecutorKind kind, const std::string& name, int domain = kDomain)
      : ctx(make_context(domain)) {
    runtime::NodeOptions o;
    manager = std::make_shared<composition::ComponentManager>(ctx, kind, 2, name, o);
    spinner = std::thread([this] { manager->spin(); });
  }
  ~Container() {
    ctx->shutdown("test over");
    spinner.join();
  }
};

class ContainerTest : public ::testing::TestWithParam<composition::ExecutorKind> {
 protected:
  void SetUp() override { setenv("AFFORD_COMPONENT_PATH", AFFORD_COMPONENT_PREFIX, 1); }
};
}  // namespace

TEST(ComponentIndex, ListsTheExampleComponentsWithTheirLibraries) {
  setenv("AFFORD_COMPONENT_PATH", AFFORD_COMPONENT_PREFIX, 1);
  const auto all = composition::list_components("afford_composition");
  ASSERT_EQ(all.size(), 5u);  // Talker, Listener, Throwing, ImageRelay, LifecycleManager
  auto talker = composition::find_component("afford_composition", "afford_composition::Talker");
  ASSERT_TRUE(talker.has_value());
  EXPECT_NE(talker->library_path.find("libafford_example_talker.so"), std::string::npos);
  EXPECT_EQ(access(talker->library_path.c_str(), R_OK), 0) << talker->library_path;
  EXPECT_FALSE(composition::find_component("afford_composition", "nope::Nope").has_value());
  auto manager = composition::find_component("afford_composition", "afford::lifecycle::LifecycleManager");
  ASSERT_TRUE(manager.has_value());
  EXPECT_NE(manager->library_path.find("libafford_lifecycle_manager_component.so"), std::string::npos);
}

// The lifecycle manager is a component too: loaded with autostart into a multi-threaded
// container beside a Talker, it brings the Talker to Active from the container's executor (its
// autostart and supervision timers run there) and reports itself active on ~/is_active.
TEST(LifecycleManagerComponent, LoadedIntoAContainerItBringsUpItsNodes) {
  setenv("AFFORD_COMPONENT_PATH", AFFORD_COMPONENT_PREFIX, 1);
  const std::string tag = std::to_string(getpid());
  const std::string cname = "lm_container_" + tag, talker = "lm_talker_" + tag, mname = "lm_" + tag;
  Container container(composition::ExecutorKind::Multi, cname, kManagerDomain);
  auto cctx = make_context(kManagerDomain);
  auto caller = std::make_shared<runtime::Node>(cctx, "lm_caller");
  auto load = caller->create_client<ci::LoadNode>("/" + cname + "/_container/load_node");
  ASSERT_TRUE(load->wait_for_service(scaled(5s)));
  auto parameter = [](const std::string& name, const runtime::ParameterValue& v) {
    rcl_interfaces::msg::Parameter p;
    p.name(name);
    p.value(runtime::to_msg(v));
    return p;
  };
  auto load_one = [&](const std::string& plugin, const std::string& name,
                      std::vector<rcl_interfaces::msg::Parameter> params) {
    ci::LoadNode_Request req;
    req.package_name("afford_composition");
    req.plugin_name(plugin);
    req.node_name(name);
    req.parameters(std::move(params));
    auto r = load->call(req, 20s);
    EXPECT_TRUE(r.has_value());
    return r.value_or(ci::LoadNode_Response());
  };
  const auto t = load_one("afford_composition::Talker", talker, {});
  ASSERT_TRUE(t.success()) << t.error_message();
  const auto m = load_one("afford::lifecycle::LifecycleManager", mname,
                          {parameter("node_names", runtime::ParameterValue(std::vector<std::string>{talker})),
                           parameter("autostart", runtime::ParameterValue(true)),
                           parameter("bond_timeout", runtime::ParameterValue(2.0))});
  ASSERT_TRUE(m.success()) << m.error_message();
  EXPECT_EQ(m.full_node_name(), "/" + mname);

  auto is_active = caller->create_client<std_srvs::srv::Trigger>("/" + mname + "/is_active");
  ASSERT_TRUE(is_active->wait_for_service(scaled(5s)));
  ASSERT_TRUE(wait_until([&] {
    auto r = is_active->call(std_srvs::srv::Trigger_Request(), 2s);
    return r && r->success();
  }, 20000ms));
  auto get_state = caller->create_client<lifecycle_msgs::srv::GetState>("/" + talker + "/get_state");
  ASSERT_TRUE(get_state->wait_for_service(scaled(5s)));
  auto s = get_state->call(lifecycle_msgs::srv::GetState_Request(), 5s);
  ASSERT_TRUE(s.has_value());
  EXPECT_EQ(s->current_state().id(), lifecycle::state::kActive);
}

TEST_P(ContainerTest, LoadListUnloadTwoComponentsAndSurviveAThrowingOne) {
  const std::string cname = "container_" + std::to_string(getpid()) + "_" +
                            std::to_string(static_cast<int>(GetParam()));
  const std::string ns = "/" + cname + "_ns";
  Container container(GetParam(), cname);
  auto cctx = make_context();
  auto caller = std::make_shared<runtime::Node>(cctx, "caller");
  auto load = caller->create_client<ci::LoadNode>("/" + cname + "/_container/load_node");
  auto unload = caller->create_client<ci::UnloadNode>("/" + cname + "/_container/unload_node");
  auto list = caller->create_client<ci::ListNodes>("/" + cname + "/_container/list_nodes");
  ASSERT_TRUE(load->wait_for_service(scaled(5s)) && unload->wait_for_service(scaled(5s)) && list->wait_for_service(scaled(5s)));

  auto load_one = [&](const std::string& plugin, const std::string& name) {
    ci::LoadNode_Request req;
    req.package_name("afford_composition");
    req.plugin_name(plugin);
    req.node_name(name);
    req.node_namespace(ns);
    req.remap_rules({"chatter:=words"});
    rcl_interfaces::msg::Parameter p;
    p.name("period_ms");
    p.value(runtime::to_msg(runtime::ParameterValue(int64_t{20})));
    req.parameters({p});
    auto r = load->call(req, 20s);
    EXPECT_TRUE(r.has_value());
    return r.value_or(ci::LoadNode_Response());
  };
  const auto t = load_one("afford_composition::Talker", "my_talker");
  ASSERT_TRUE(t.success()) << t.error_message();
  EXPECT_EQ(t.full_node_name(), ns + "/my_talker");
  const auto l = load_one("afford_composition::Listener", "my_listener");
  ASSERT_TRUE(l.success()) << l.error_message();
  EXPECT_NE(t.unique_id(), l.unique_id());

  auto names = list->call(ci::ListNodes_Request(), 5s);
  ASSERT_TRUE(names);
  EXPECT_EQ(names->full_node_names(), (std::vector<std::string>{ns + "/my_talker", ns + "/my_listener"}));
  EXPECT_EQ(names->unique_ids(), (std::vector<uint64_t>{t.unique_id(), l.unique_id()}));

  // The remap moved `chatter` to `words`; the parameter set the period.
  std::atomic<int> got{0};
  runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto sub = caller->create_subscription<std_msgs::msg::String>(
      ns + "/words", runtime::QoS(10),
      [&](const std_msgs::msg::String&) { ++got; }, so);
  auto change = [&](const std::string& node, uint8_t id) {
    auto c = caller->create_client<lifecycle_msgs::srv::ChangeState>(node + "/change_state");
    EXPECT_TRUE(c->wait_for_service(scaled(5s)));
    lifecycle_msgs::srv::ChangeState_Request req;
    req.transition().id(id);
    auto r = c->call(req, 5s);
    return r && r->success();
  };
  ASSERT_TRUE(change(ns + "/my_talker", lifecycle::transition::kConfigure));
  ASSERT_TRUE(change(ns + "/my_talker", lifecycle::transition::kActivate));
  ASSERT_TRUE(wait_until([&] { return got >= 3; })) << got;

  ci::UnloadNode_Request ur;
  ur.unique_id(t.unique_id());
  auto u = unload->call(ur, 5s);
  ASSERT_TRUE(u);
  EXPECT_TRUE(u->success()) << u->error_message();
  u = unload->call(ur, 5s);  // twice: no such node any more
  ASSERT_TRUE(u);
  EXPECT_FALSE(u->success());
  EXPECT_NE(u->error_message().find("No node found"), std::string::npos);
  names = list->call(ci::ListNodes_Request(), 5s);
  ASSERT_TRUE(names);
  EXPECT_EQ(names->full_node_names(), (std::vector<std::string>{ns + "/my_listener"}));

  const auto bad = load_one("afford_composition::Throwing", "boom");
  EXPECT_FALSE(bad.success());
  EXPECT_NE(bad.error_message().find("constructor failed on purpose"), std::string::npos) << bad.error_message();
  const auto missing = load_one("afford_composition::NoSuchClass", "ghost");
  EXPECT_FALSE(missing.success());
  EXPECT_NE(missing.error_message().find("NoSuchClass"), std::string::npos);
  // Still serving.
  names = list->call(ci::ListNodes_Request(), 5s);
  ASSERT_TRUE(names);
  EXPECT_EQ(names->full_node_names().size(), 1u);
}

// An isolated component's executor is cancelled by unload; one unloaded before its thread had
// begun to spin must still stop (spin() clears an earlier cancel(), so a single cancel() could
// be lost and unload() wait for the thread forever). Loaded and unloaded at once, many times;
// a hang is reported (and the process ended) by the watchdog.
class IsolatedUnloadTest : public ::testing::Test {
 protected:
  void SetUp() override { setenv("AFFORD_COMPONENT_PATH", AFFORD_COMPONENT_PREFIX, 1); }
};
TEST_F(IsolatedUnloadTest, AComponentUnloadedAtOnceStops) {
  constexpr int kRaceDomain = 90;
  auto ctx = make_context(kRaceDomain);
  composition::ComponentManager manager(ctx, composition::ExecutorKind::Isolated, 1,
                                        "race_container_" + std::to_string(getpid()));
  auto done = std::make_shared<std::atomic<int>>(0);
  constexpr int kRounds = 20;
  std::thread rounds([&manager, done] {
    for (int i = 0; i < kRounds; ++i) {
      composition::LoadRequest req;
      req.package_name = "afford_composition";
      req.plugin_name = "afford_composition::Talker";
      req.node_name = "quick_" + std::to_string(i);
      const auto r = manager.load(req);
      if (!r.success) {
        ADD_FAILURE() << r.error_message;
        break;
      }
      std::string error;
      EXPECT_TRUE(manager.unload(r.unique_id, &error)) << error;
      ++*done;
    }
  });
  if (!wait_until([&] { return done->load() == kRounds; }, 30000ms)) {
    ADD_FAILURE() << "unload() of an isolated component did not return (" << done->load() << " of "
                  << kRounds << " rounds done)";
    std::_Exit(1);  // the thread is stuck in join(): no clean way out
  }
  rounds.join();
}

INSTANTIATE_TEST_SUITE_P(Executors, ContainerTest,
                         ::testing::Values(composition::ExecutorKind::Single,
                                           composition::ExecutorKind::Multi,
                                           composition::ExecutorKind::Isolated));
