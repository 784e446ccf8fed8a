// A Cyclone DDS participant (Debian cyclonedds 0.10, types from idlc on Cyclone-flavoured copies
// of our IDL) and an afford_runtime node exchange ROS 2-named topics in both directions: the wire
// names (rt/..., pkg::msg::dds_::T_) and the CDR layout agree across vendors.
#include <gtest/gtest.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdlib>
#include <string>
#include <thread>

#include <dds/dds.h>

#include <std_msgs/msg/Header.h>
#include <std_msgs/msg/String.h>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"

// Cyclone's generated C types (idlc names them after the IDL scope, joined by '_').
extern "C" {
#include "cyclone/std_msgs/msg/Header.h"
#include "cyclone/std_msgs/msg/String.h"
#include "afford_test_support/wait_until.hpp"
}

using namespace std::chrono_literals;
using namespace afford::runtime;

namespace {

constexpr int kDomain = 67;

using afford::testing::wait_until;

std::string topic_name(const char* what) {
  return std::string("/interop_") + what + "_" + std::to_string(getpid());
}

// Cyclone on loopback only, unicast discovery towards this host (our default Fast DDS
// participant listens on 127.0.0.1; Cyclone finds it by its well-known unicast ports).
struct Cyclone {
  dds_entity_t participant;
  Cyclone() {
    setenv("CYCLONEDDS_URI",
           "<CycloneDDS><Domain id=\"any\"><General><Interfaces><NetworkInterface name=\"lo\"/>"
           "</Interfaces><AllowMulticast>false</AllowMulticast></General><Discovery>"
           "<ParticipantIndex>auto</ParticipantIndex><MaxAutoParticipantIndex>40</MaxAutoParticipantIndex>"
           "<Peers><Peer address=\"127.0.0.1\"/></Peers></Discovery></Domain></CycloneDDS>",
           1);
    participant = dds_create_participant(kDomain, nullptr, nullptr);
  }
  ~Cyclone() { dds_delete(participant); }
  dds_qos_t* reliable() {
    dds_qos_t* q = dds_create_qos();
    dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
    dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
    return q;
  }
};

}  // namespace

TEST(CycloneInterop, StringBothWays) {
  Cyclone cyc;
  ASSERT_GT(cyc.participant, 0) << dds_strretcode(cyc.participant);
  Context::Options o;
  o.domain_id = kDomain;
  auto ctx = Context::create(o);
  auto node = std::make_shared<Node>(ctx, "interop");

  // afford -> Cyclone on rt/<to_cyclone>
  const std::string to_cyc = topic_name("to_cyclone");
  dds_qos_t* q = cyc.reliable();
  dds_entity_t t1 = dds_create_topic(cyc.participant, &std_msgs_msg_dds__String__desc,
                                     ("rt" + to_cyc).c_str(), nullptr, nullptr);
  ASSERT_GT(t1, 0) << dds_strretcode(t1);
  dds_entity_t reader = dds_create_reader(cyc.participant, t1, q, nullptr);
  ASSERT_GT(reader, 0);
  auto pub = node->create_publisher<std_msgs::msg::String>(to_cyc, QoS());

  // Cyclone -> afford on rt/<from_cyclone>
  const std::string from_cyc = topic_name("from_cyclone");
  dds_entity_t t2 = dds_create_topic(cyc.participant, &std_msgs_msg_dds__String__desc,
                                     ("rt" + from_cyc).c_str(), nullptr, nullptr);
  ASSERT_GT(t2, 0);
  dds_entity_t writer = dds_create_writer(cyc.participant, t2, q, nullptr);
  ASSERT_GT(writer, 0);
  dds_delete_qos(q);
  std::atomic<int> got{0};
  std::string received;
  std::mutex m;
  auto sub = node->create_subscription<std_msgs::msg::String>(
      from_cyc, QoS(), [&](const std_msgs::msg::String& s) {
        std::lock_guard<std::mutex> lock(m);
        received = s.data();
        ++got;
      });

  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == 1; }))
      << "the Cyclone reader never matched our writer (discovery across vendors failed)";
  ASSERT_TRUE(wait_until([&] {
    dds_publication_matched_status_t st;
    dds_get_publication_matched_status(writer, &st);
    return st.current_count == 1 && sub->publisher_count() == 1;
  })) << "our reader never matched the Cyclone writer";

  // afford -> Cyclone
  std_msgs::msg::String hello;
  hello.data("from afford");
  std::string at_cyclone;
  // Matching is not symmetric: our writer may match the Cyclone reader before that reader has
  // matched our writer, and a volatile reader drops what came before its match (one in four
  // runs on a loaded machine). So publish until a copy arrives.
  auto next_send = std::chrono::steady_clock::now();
  ASSERT_TRUE(wait_until([&] {
    if (std::chrono::steady_clock::now() >= next_send) {
      EXPECT_TRUE(pub->publish(hello));
      next_send = std::chrono::steady_clock::now() + 200ms;
    }
    void* samples[1] = {nullptr};
    dds_sample_info_t info;
    const int n = dds_take(reader, samples, &info, 1, 1);
    if (n > 0 && info.valid_data) at_cyclone = static_cast<std_msgs_msg_dds__String_*>(samples[0])->data;
    if (n > 0) dds_return_loan(reader, samples, n);
    return !at_cyclone.empty();
  }));
  EXPECT_EQ(at_cyclone, "from afford");

  // Cyclone -> afford
  std_msgs_msg_dds__String_ reply;
  reply.data = const_cast<char*>("from cyclone");
  ASSERT_EQ(dds_write(writer, &reply), DDS_RETCODE_OK);
  Executor exec(ctx);
  exec.add_node(node);
  ASSERT_TRUE(exec.spin_until([&] { return got > 0; }, 5s));
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(received, "from cyclone");
  EXPECT_EQ(sub->dropped_count(), 0u);
}

TEST(CycloneInterop, NestedHeaderFromCycloneArrivesIntact) {
  Cyclone cyc;
  ASSERT_GT(cyc.participant, 0);
  Context::Options o;
  o.domain_id = kDomain;
  auto ctx = Context::create(o);
  auto node = std::make_shared<Node>(ctx, "interop_header");
  const std::string name = topic_name("header");
  dds_qos_t* q = cyc.reliable();
  dds_entity_t t = dds_create_topic(cyc.participant, &std_msgs_msg_dds__Header__desc,
                                    ("rt" + name).c_str(), nullptr, nullptr);
  ASSERT_GT(t, 0) << dds_strretcode(t);
  dds_entity_t writer = dds_create_writer(cyc.participant, t, q, nullptr);
  dds_delete_qos(q);
  std::atomic<bool> ok{false};
  auto sub = node->create_subscription<std_msgs::msg::Header>(
      name, QoS(), [&](const std_msgs::msg::Header& h) {
        ok = h.stamp().sec() == 1700000000 && h.stamp().nanosec() == 123u && h.frame_id() == "camera_link";
      });
  ASSERT_TRUE(wait_until([&] {
    dds_publication_matched_status_t st;
    dds_get_publication_matched_status(writer, &st);
    return st.current_count == 1 && sub->publisher_count() == 1;  // matched both ways
  }));
  std_msgs_msg_dds__Header_ h;
  h.stamp.sec = 1700000000;
  h.stamp.nanosec = 123;
  h.frame_id = const_cast<char*>("camera_link");
  ASSERT_EQ(dds_write(writer, &h), DDS_RETCODE_OK);
  Executor exec(ctx);
  exec.add_node(node);
  EXPECT_TRUE(exec.spin_until([&] { return ok.load(); }, 5s));
}
