// Publish/subscribe between real participants: every ROS 2 QoS profile, incompatible QoS
// reported on both sides, deadline missed reported, transient-local late joiners, a 640x480
// RGB-D-sized image, parameter QoS overrides, the graph (services' endpoints announced as rmw_fastrtps does).
#include <algorithm>

#include <sensor_msgs/msg/Image.h>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using std_msgs::msg::String;

namespace {

constexpr int kDomain = 62;

struct PubSub : ::testing::TestWithParam<std::string> {};

}  // namespace

TEST_P(PubSub, ProfileDeliversBetweenTwoParticipants) {
  const QoS qos = QoS::from_name(GetParam());
  // Two contexts = two participants, as two processes would have.
  auto ctx_a = make_context(kDomain);
  auto ctx_b = make_context(kDomain);
  auto talker = std::make_shared<Node>(ctx_a, "talker");
  auto listener = std::make_shared<Node>(ctx_b, "listener");
  std::mutex m;
  std::vector<std::string> got;
  auto sub = listener->create_subscription<String>(
      unique_topic(), qos, [&](const String& s) {
        std::lock_guard<std::mutex> lock(m);
        got.push_back(s.data());
      });
  auto pub = talker->create_publisher<String>(unique_topic(), qos);
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == 1 && sub->publisher_count() == 1; }));
  Executor exec(ctx_b);
  exec.add_node(listener);
  // Best effort may lose a sample; keep sending until three arrived.
  int sent = 0;
  auto last = std::chrono::steady_clock::now() - 1s;
  const bool ok = exec.spin_until(
      [&] {
        std::lock_guard<std::mutex> lock(m);
        // One every 5 ms: system_default readers keep only the last sample, so a burst would
        // overwrite itself before the executor takes it.
        if (got.size() < 3 && std::chrono::steady_clock::now() - last > 5ms) {
          pub->publish(text("msg" + std::to_string(sent++)));
          last = std::chrono::steady_clock::now();
        }
        return got.size() >= 3;
      },
      5s);
  ASSERT_TRUE(ok) << "profile " << GetParam();
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(got[0].rfind("msg", 0), 0u);
  EXPECT_EQ(sub->dropped_count(), 0u);
}

INSTANTIATE_TEST_SUITE_P(Profiles, PubSub,
                         ::testing::Values("default", "sensor_data", "services", "parameters",
                                           "parameter_events", "system_default"));

TEST(QoSProfiles, MatchRos2Defaults) {
  EXPECT_EQ(QoS::default_profile().depth, 10u);
  EXPECT_EQ(QoS::default_profile().reliability, Reliability::Reliable);
  EXPECT_EQ(QoS::sensor_data().depth, 5u);
  EXPECT_EQ(QoS::sensor_data().reliability, Reliability::BestEffort);
  EXPECT_EQ(QoS::parameters().depth, 1000u);
  EXPECT_EQ(QoS::services().durability, Durability::Volatile);
  EXPECT_THROW(QoS::from_name("fastest"), std::invalid_argument);
}

TEST(QoSEvents, IncompatibleQoSIsReportedOnBothSides) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "incompatible");
  std::atomic<int> offered{0}, requested{0};
  std::string policy;
  std::mutex m;
  PublisherOptions po;
  po.on_event = [&](const QoSEvent& e) {
    if (e.kind == QoSEvent::Kind::OfferedIncompatibleQoS) {
      std::lock_guard<std::mutex> lock(m);
      policy = e.policy;
      ++offered;
    }
  };
  SubscriptionOptions so;
  so.on_event = [&](const QoSEvent& e) {
    if (e.kind == QoSEvent::Kind::RequestedIncompatibleQoS) ++requested;
  };
  // A best-effort writer cannot serve a reliable reader.
  auto pub = node->create_publisher<String>(unique_topic(), QoS().best_effort(), po);
  auto sub = node->create_subscription<String>(
      unique_topic(), QoS().reliable(), [](const String&) {}, so);
  ASSERT_TRUE(wait_until([&] { return offered > 0 && requested > 0; }));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(policy, "RELIABILITY");
  EXPECT_EQ(pub->subscription_count(), 0u);
}

TEST(QoSEvents, DeadlineMissedIsReported) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "deadline");
  std::atomic<int> missed_sub{0}, missed_pub{0};
  PublisherOptions po;
  po.on_event = [&](const QoSEvent& e) {
    if (e.kind == QoSEvent::Kind::OfferedDeadlineMissed) ++missed_pub;
  };
  SubscriptionOptions so;
  so.on_event = [&](const QoSEvent& e) {
    if (e.kind == QoSEvent::Kind::RequestedDeadlineMissed) ++missed_sub;
  };
  const QoS qos = QoS().set_deadline(std::chrono::milliseconds(50));
  auto pub = node->create_publisher<String>(unique_topic(), qos, po);
  auto sub = node->create_subscription<String>(
      unique_topic(), qos, [](const String&) {}, so);
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == 1; }));
  pub->publish(text("once"));  // then silence: the 50 ms deadline passes
  EXPECT_TRUE(wait_until([&] { return missed_sub > 0 && missed_pub > 0; }, 2000ms));
}

TEST(QoSEvents, TransientLocalReachesALateJoiner) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "latched");
  const QoS qos = QoS(1).transient_local();
  auto pub = node->create_publisher<String>(unique_topic(), qos);
  pub->publish(text("latched"));
  std::atomic<int> got{0};
  auto ctx2 = make_context(kDomain);
  auto late = std::make_shared<Node>(ctx2, "late");
  auto sub = late->create_subscription<String>(
      unique_topic(), qos, [&](const String& s) {
        if (s.data() == "latched") ++got;
      });
  Executor exec(ctx2);
  exec.add_node(late);
  EXPECT_TRUE(exec.spin_until([&] { return got > 0; }, 3s));
}

TEST(LargeMessages, RgbdSizedImageArrivesIntact) {
  auto ctx_a = make_context(kDomain);
  auto ctx_b = make_context(kDomain);
  auto a = std::make_shared<Node>(ctx_a, "camera");
  auto b = std::make_shared<Node>(ctx_b, "viewer");
  sensor_msgs::msg::Image img;
  img.width(640);
  img.height(480);
  img.encoding("rgb8");
  img.step(640 * 3);
  img.data().resize(640 * 480 * 3 + 640 * 480 * 2);  // RGB plus 16-bit depth
  for (size_t i = 0; i < img.data().size(); ++i) img.data()[i] = static_cast<uint8_t>(i * 31);
  std::atomic<bool> same{false};
  auto sub = b->create_subscription<sensor_msgs::msg::Image>(
      unique_topic(), QoS(2), [&](const sensor_msgs::msg::Image& m) { same = m.data() == img.data(); });
  auto pub = a->create_publisher<sensor_msgs::msg::Image>(unique_topic(), QoS(2));
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == 1; }));
  ASSERT_TRUE(pub->publish(img));
  Executor exec(ctx_b);
  exec.add_node(b);
  EXPECT_TRUE(exec.spin_until([&] { return same.load(); }, 3s));
}

TEST(QoSOverrides, ParameterOverridesThePublisherReliability) {
  const std::string topic = unique_topic();
  auto ctx = make_context(kDomain, {"--ros-args", "-p",
                                    "qos_overrides." + topic + ".publisher.reliability:=best_effort"});
  auto node = std::make_shared<Node>(ctx, "overridden");
  std::atomic<int> incompatible{0};
  SubscriptionOptions so;
  so.on_event = [&](const QoSEvent& e) {
    if (e.kind == QoSEvent::Kind::RequestedIncompatibleQoS) ++incompatible;
  };
  // The code asks for reliable, the override makes the writer best effort: a reliable reader
  // then reports incompatibility, which proves the override took effect.
  auto pub = node->create_publisher<String>(topic, QoS().reliable());
  auto sub = node->create_subscription<String>(
      topic, QoS().reliable(), [](const String&) {}, so);
  EXPECT_TRUE(wait_until([&] { return incompatible > 0; }));
  EXPECT_EQ(node->get_parameter("qos_overrides." + topic + ".publisher.reliability"),
            ParameterValue(std::string("best_effort")));
  EXPECT_TRUE(node->parameters().describe("qos_overrides." + topic + ".publisher.reliability").read_only);
}

TEST(Graph, SeesRemoteTopicsTypesAndNodes) {
  auto ctx_a = make_context(kDomain);
  auto ctx_b = make_context(kDomain);
  auto a = std::make_shared<Node>(ctx_a, "graph_talker", in_namespace("/gr"));
  auto pub = a->create_publisher<String>(unique_topic(), QoS());
  // Node names come from ros_discovery_info, which a context reads once it has a node.
  auto observer = std::make_shared<Node>(ctx_b, "observer");
  ASSERT_TRUE(wait_until([&] {
    auto t = ctx_b->graph().topic_names_and_types();
    return t.count(unique_topic()) && t[unique_topic()] == std::vector<std::string>{"std_msgs/msg/String"};
  }));
  ASSERT_TRUE(wait_until([&] {
    for (const auto& n : ctx_b->graph().nodes()) {
      if (n.fully_qualified_name() == "/gr/graph_talker" && !n.writer_gids.empty()) return true;
    }
    return false;
  }));
  // The writer is attributed to its node, and services show up as services.
  ASSERT_TRUE(wait_until([&] {
    for (const auto& e : ctx_b->graph().endpoints_of("rt" + unique_topic())) {
      if (e.node_name == "graph_talker" && e.node_namespace == "/gr") return true;
    }
    return false;
  }));
  ASSERT_TRUE(wait_until([&] {
    auto s = ctx_b->graph().service_names_and_types();
    return s.count("/gr/graph_talker/get_parameters") &&
           s["/gr/graph_talker/get_parameters"][0] == "rcl_interfaces/srv/GetParameters";
  }));
  // As rmw_fastrtps announces them: a service's request reader and reply writer are among its
  // node's readers and writers in ros_discovery_info.
  auto announced = [&](const std::string& dds_topic, bool writer) {
    for (const auto& n : ctx_b->graph().nodes()) {
      if (n.fully_qualified_name() != "/gr/graph_talker") continue;
      const auto& gids = writer ? n.writer_gids : n.reader_gids;
      for (const auto& e : ctx_b->graph().endpoints_of(dds_topic)) {
        if (e.is_writer == writer && std::find(gids.begin(), gids.end(), e.gid) != gids.end()) return true;
      }
    }
    return false;
  };
  EXPECT_TRUE(wait_until([&] { return announced("rq/gr/graph_talker/get_parametersRequest", false); }));
  EXPECT_TRUE(wait_until([&] { return announced("rr/gr/graph_talker/get_parametersReply", true); }));
}
