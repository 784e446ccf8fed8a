// Types are registered by their generated headers (afford_interfaces writes <Name>Traits.h):
// including <pkg>/msg/<Name>.h is enough for Publisher<T>, Subscription<T>, Service<Srv> and
// Client<Srv>, and the service tag type comes with the service's header.
// Node::create_subscription takes any callable of (const T&) or (const T&, const MessageInfo&),
// std::functions of either included.
#include <type_traits>

#include <rcl_interfaces/msg/Log.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/CameraInfoPubSubTypes.h>
#include <std_srvs/srv/Trigger.h>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using std_msgs::msg::String;
using afford::testing::scaled;

namespace {
constexpr int kDomain = 140;
}  // namespace

TEST(Registration, GeneratedTraitsNameTheTypeAsRmwDoes) {
  EXPECT_EQ(type_info<String>().ros_name, "std_msgs/msg/String");
  EXPECT_EQ(type_info<String>().dds_name, "std_msgs::msg::dds_::String_");
  EXPECT_EQ(type_info<rcl_interfaces::msg::Log>().dds_name, "rcl_interfaces::msg::dds_::Log_");
  EXPECT_EQ(type_info<std_srvs::srv::Trigger_Response>().dds_name,
            "std_srvs::srv::dds_::Trigger_Response_");
  static_assert(std::is_same_v<std_srvs::srv::Trigger::Request, std_srvs::srv::Trigger_Request>);
  static_assert(std::is_same_v<std_srvs::srv::Trigger::Response, std_srvs::srv::Trigger_Response>);
  EXPECT_STREQ(std_srvs::srv::Trigger::ros_name, "std_srvs/srv/Trigger");
  // The factory makes the generated PubSubType under rmw's name.
  auto made = type_info<sensor_msgs::msg::CameraInfo>().make();
  ASSERT_TRUE(made);
  EXPECT_EQ(std::string(made->getName()), "sensor_msgs::msg::dds_::CameraInfo_");
}

TEST(Registration, EveryCallableShapeIsASubscriptionCallback) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "shapes");
  const std::string topic = unique_topic();
  std::atomic<int> plain{0}, with_info{0}, function{0}, function_info{0}, generic{0};
  std::atomic<bool> info_filled{false};
  std::vector<std::shared_ptr<SubscriptionBase>> subs;
  subs.push_back(node->create_subscription<String>(topic, QoS(10), [&](const String&) { ++plain; }));
  subs.push_back(node->create_subscription<String>(topic, QoS(10),
                                                   [&](const String&, const MessageInfo& i) {
                                                     if (!i.publisher_gid.empty()) info_filled = true;
                                                     ++with_info;
                                                   }));
  std::function<void(const String&)> f = [&](const String&) { ++function; };
  subs.push_back(node->create_subscription<String>(topic, QoS(10), f));
  std::function<void(const String&, const MessageInfo&)> fi = [&](const String&, const MessageInfo&) {
    ++function_info;
  };
  subs.push_back(node->create_subscription<String>(topic, QoS(10), std::move(fi)));
  // A mutable lambda with state of its own.
  subs.push_back(node->create_subscription<String>(topic, QoS(10),
                                                   [&, seen = 0](const String&) mutable { generic = ++seen; }));
  auto pub = node->create_publisher<String>(topic, QoS(10));
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == subs.size(); }));
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  pub->publish(text("a"));
  pub->publish(text("b"));
  ASSERT_TRUE(exec.spin_until(
      [&] { return plain == 2 && with_info == 2 && function == 2 && function_info == 2 && generic == 2; },
      10s))
      << plain << " " << with_info << " " << function << " " << function_info << " " << generic;
  EXPECT_TRUE(info_filled);
}

TEST(Registration, ServiceTagFromTheGeneratedHeaderServesAndCalls) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "trigger_server");
  auto srv = node->create_service<std_srvs::srv::Trigger>(
      "~/poke", [](const std_srvs::srv::Trigger::Request&, std_srvs::srv::Trigger::Response& r) {
        r.success(true);
        r.message("poked");
      });
  auto client = node->create_client<std_srvs::srv::Trigger>("~/poke");
  ASSERT_TRUE(client->wait_for_service(scaled(10s)));
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  auto future = client->async_send_request(std_srvs::srv::Trigger::Request());
  ASSERT_TRUE(exec.spin_until_future_complete(future, 10s));
  const auto reply = future.get();
  EXPECT_TRUE(reply.success());
  EXPECT_EQ(reply.message(), "poked");
}
