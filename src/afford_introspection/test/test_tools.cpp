// The back end of `afford topic|service|param|node` against a live node in another participant:
// graph listings, raw echo with YAML formatting, publishing from YAML, Trigger calls, and the
// parameter list/get/set/dump round trip including a rejected value, and echo/pub/call of
// types the CLI has no code for (the IDL-driven codec).
#include <optional>

#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <std_srvs/srv/Trigger.h>

#include "afford_introspection/tools.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
namespace tools = afford::introspection;

namespace {
constexpr int kDomain = 68;
// The CLI finds IDL files through the environment; here, the source tree's interfaces/.
const bool kIdlPath = [] { return setenv("AFFORD_IDL_PATH", AFFORD_INTERFACES_DIR, 1) == 0; }();

struct Target {
  std::shared_ptr<Context> ctx = make_context(kDomain);
  std::shared_ptr<Node> node;
  std::shared_ptr<Publisher<std_msgs::msg::String>> pub;
  std::shared_ptr<Subscription<std_msgs::msg::String>> sub;
  std::shared_ptr<Service<std_srvs::srv::Trigger>> srv;
  std::shared_ptr<Timer> timer;
  std::atomic<int> received{0};
  Executor exec{ctx};
  std::thread spinner;
  Target() {
    node = std::make_shared<Node>(ctx, "tool_target", in_namespace(unique_topic()));
    ParameterDescriptor range;
    range.integer_range = IntegerRange{1, 10, 1};
    node->declare_parameter<int64_t>("level", 3, range);
    node->declare_parameter<std::string>("camera.frame", "cam");
    pub = node->create_publisher<std_msgs::msg::String>("~/out", QoS());
    sub = node->create_subscription<std_msgs::msg::String>(
        "~/in", QoS(), [this](const std_msgs::msg::String&) { ++received; });
    srv = node->create_service<std_srvs::srv::Trigger>(
        "~/reset", [](const std_srvs::srv::Trigger::Request&, std_srvs::srv::Trigger::Response& r) {
          r.success(true);
          r.message("reset done");
        });
    timer = node->create_wall_timer(20ms, [this] { pub->publish(text("tick")); });
    exec.add_node(node);
    spinner = std::thread([this] { exec.spin(); });
  }
  ~Target() {
    exec.cancel();
    spinner.join();
  }
};
}  // namespace

TEST(Tools, GraphParametersEchoPublishAndCall) {
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  Target t;
  const std::string fqn = t.node->get_fully_qualified_name();
  auto s = tools::open_session(std::chrono::milliseconds(800));

  ASSERT_TRUE(wait_until([&] {
    for (const auto& n : tools::nodes(s)) if (n.fully_qualified_name() == fqn) return true;
    return false;
  }));
  ASSERT_TRUE(wait_until([&] {
    try {
      auto info = tools::topic(s, fqn + "/out");
      return info.publishers == 1 && info.types == std::vector<std::string>{"std_msgs/msg/String"};
    } catch (const std::runtime_error&) {
      return false;
    }
  }));
  EXPECT_THROW(tools::topic(s, "/no/such/topic"), std::runtime_error);
  ASSERT_TRUE(wait_until([&] { return tools::services(s).count(fqn + "/reset") == 1; }));
  EXPECT_EQ(tools::services(s).at(fqn + "/reset"), std::vector<std::string>{"std_srvs/srv/Trigger"});
  const auto details = tools::node_info(s, fqn);
  bool has_out = false;
  for (const auto& [name, type] : details.publishers) has_out = has_out || (name == fqn + "/out" && type == "std_msgs/msg/String");
  EXPECT_TRUE(has_out);

  // echo: raw bytes of an unknown-at-compile-time type, formatted as YAML.
  std::mutex m;
  std::string echoed;
  {
    tools::RawSubscription raw(s, fqn + "/out", [&](const std::vector<uint8_t>& cdr) {
      std::lock_guard<std::mutex> lock(m);
      echoed = tools::format_sample("std_msgs/msg/String", cdr);
    });
    EXPECT_EQ(raw.type(), "std_msgs/msg/String");
    ASSERT_TRUE(wait_until([&] {
      std::lock_guard<std::mutex> lock(m);
      return !echoed.empty();
    }));
  }
  EXPECT_EQ(echoed, "data: 'tick'\n");
  EXPECT_NE(tools::format_sample("pkg/msg/Unknown", {0, 1, 0, 0, 7}).find("5 bytes"), std::string::npos);

  EXPECT_EQ(tools::publish(s, fqn + "/in", "std_msgs/msg/String", "{data: hello}", 3, 50), 3);
  EXPECT_TRUE(wait_until([&] { return t.received >= 1; }));
  EXPECT_THROW(tools::publish(s, fqn + "/in", "pkg/msg/Unknown", "{}", 1, 1), std::runtime_error);
  EXPECT_THROW(tools::publish(s, fqn + "/in", "std_msgs/msg/String", "{data: [", 1, 1), std::runtime_error);

  EXPECT_EQ(tools::call_trigger(s, fqn + "/reset", 2000ms), "success: true\nmessage: 'reset done'\n");

  EXPECT_EQ(tools::list_parameters(s, fqn), (std::vector<std::string>{"camera.frame", "level"}));
  EXPECT_EQ(tools::get_parameters(s, fqn, {"level"}).at("level"), ParameterValue(int64_t{3}));
  EXPECT_TRUE(tools::set_parameter(s, fqn, {"level", parse_parameter_value("7")}).successful);
  const auto bad = tools::set_parameter(s, fqn, {"level", parse_parameter_value("70")});
  EXPECT_FALSE(bad.successful);
  EXPECT_NE(bad.reason.find("outside"), std::string::npos);
  EXPECT_EQ(tools::dump_parameters(s, fqn),
            fqn + ":\n  ros__parameters:\n    camera:\n      frame: 'cam'\n    level: 7\n");
  EXPECT_THROW(tools::list_parameters(s, "/no_such_node"), std::runtime_error);
}

TEST(Tools, AnyInterfaceTypeEchoPublishAndCall) {
  ASSERT_TRUE(kIdlPath);
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  Target t;
  const std::string fqn = t.node->get_fully_qualified_name();
  std::mutex m;
  std::optional<sensor_msgs::msg::CameraInfo> info;
  auto info_sub = t.node->create_subscription<sensor_msgs::msg::CameraInfo>(
      "~/camera_info", QoS(), [&](const sensor_msgs::msg::CameraInfo& c) {
        std::lock_guard<std::mutex> lock(m);
        info = c;
      });
  auto image_pub = t.node->create_publisher<sensor_msgs::msg::Image>("~/image", QoS());
  sensor_msgs::msg::Image img;
  img.width(4);
  img.height(2);
  img.encoding("rgb8");
  for (uint8_t i = 0; i < 24; ++i) img.data().push_back(i);
  auto image_timer = t.node->create_wall_timer(20ms, [&] { image_pub->publish(img); });
  auto s = tools::open_session(std::chrono::milliseconds(800));

  // pub: YAML -> a typed subscriber of another participant gets exactly those values.
  ASSERT_EQ(tools::publish(s, fqn + "/camera_info", "sensor_msgs/msg/CameraInfo",
                           "{header: {frame_id: cam}, width: 640, d: [0.5], k: [1, 0, 0, 0, 2, 0, 0, 0, 1]}", 3, 20),
            3);
  ASSERT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    return info.has_value();
  }));
  {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_EQ(info->header().frame_id(), "cam");
    EXPECT_EQ(info->width(), 640u);
    EXPECT_EQ(info->d(), std::vector<double>{0.5});
    EXPECT_EQ(info->k()[4], 2.0);
  }
  try {
    tools::publish(s, fqn + "/camera_info", "sensor_msgs/msg/CameraInfo", "{widht: 640}", 1, 1);
    ADD_FAILURE() << "a misspelt field was accepted";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("field 'widht' is not a field"), std::string::npos) << e.what();
  }
  EXPECT_THROW(tools::publish(s, fqn + "/camera_info", "sensor_msgs/CameraInfo", "{}", 1, 1), std::runtime_error);

  // echo: a typed publisher's Image, printed field by field.
  std::string echoed;
  {
    tools::RawSubscription raw(s, fqn + "/image", [&](const std::vector<uint8_t>& cdr) {
      std::lock_guard<std::mutex> lock(m);
      echoed = tools::format_sample("sensor_msgs/msg/Image", cdr);
    });
    ASSERT_TRUE(wait_until([&] {
      std::lock_guard<std::mutex> lock(m);
      return !echoed.empty();
    }));
  }
  EXPECT_NE(echoed.find("height: 2\nwidth: 4\nencoding: 'rgb8'\n"), std::string::npos) << echoed;
  EXPECT_NE(echoed.find("data:\n- 0\n- 1\n- 2\n"), std::string::npos) << echoed;

  // call: an rcl_interfaces service with a YAML request, the reply as YAML.
  const std::string reply = tools::call_service(s, fqn + "/get_parameters", "rcl_interfaces/srv/GetParameters",
                                                "{names: [level]}", 3000ms);
  EXPECT_NE(reply.find("values:\n- type: 2\n"), std::string::npos) << reply;
  EXPECT_NE(reply.find("  integer_value: 3\n"), std::string::npos) << reply;
  EXPECT_THROW(tools::call_service(s, fqn + "/get_parameters", "rcl_interfaces/srv/GetParameters", "{name: x}", 1000ms),
               std::runtime_error);
}

// The typed call the lifecycle and component verbs use: a reply from a live server, and a
// missing service reported as ServiceNotFound naming it, after the discovery wait.
TEST(Tools, TypedCallAnswersAndNamesAMissingService) {
  constexpr int kCallDomain = 143;
  setenv("ROS_DOMAIN_ID", std::to_string(kCallDomain).c_str(), 1);
  auto ctx = make_context(kCallDomain);
  auto node = std::make_shared<Node>(ctx, "typed_call_target", in_namespace(unique_topic()));
  auto srv = node->create_service<std_srvs::srv::Trigger>(
      "~/poke", [](const std_srvs::srv::Trigger::Request&, std_srvs::srv::Trigger::Response& r) {
        r.success(true);
        r.message("poked");
      });
  Executor exec(ctx);
  exec.add_node(node);
  SpinningThread spinner(exec);
  auto s = tools::open_session(std::chrono::milliseconds(0));
  const auto reply = tools::call<std_srvs::srv::Trigger>(s, node->get_fully_qualified_name() + "/poke",
                                                         std_srvs::srv::Trigger::Request(), 10s, 10s);
  EXPECT_TRUE(reply.success());
  EXPECT_EQ(reply.message(), "poked");
  try {
    tools::call<std_srvs::srv::Trigger>(s, "/no_such_node/poke", std_srvs::srv::Trigger::Request(), 300ms, 1s);
    ADD_FAILURE() << "no ServiceNotFound";
  } catch (const tools::ServiceNotFound& e) {
    EXPECT_NE(std::string(e.what()).find("/no_such_node/poke"), std::string::npos) << e.what();
  }
  EXPECT_EQ(tools::absolute_name("talker"), "/talker");
  EXPECT_EQ(tools::absolute_name("/ns/talker"), "/ns/talker");
  spinner.join();
}
