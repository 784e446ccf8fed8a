// Malformed samples from a raw DDS writer that claims our type: truncated, an oversized string
// length, an oversized sequence length, a bad encapsulation id and random garbage are dropped
// and counted per subscription, and the node goes on receiving good samples.
#include <random>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <sensor_msgs/msg/Image.h>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/raw_bytes_type.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
namespace fdds = eprosima::fastdds::dds;

namespace {
constexpr int kDomain = 65;

// A second participant with a raw writer on `topic`.
struct RawWriter {
  fdds::DomainParticipant* participant = nullptr;
  fdds::DataWriter* writer = nullptr;
  RawWriter(const std::string& topic, const std::string& type) {
    auto* f = fdds::DomainParticipantFactory::get_instance();
    participant = f->create_participant(kDomain, fdds::PARTICIPANT_QOS_DEFAULT);
    fdds::TypeSupport ts(new RawBytesType(type));
    ts.register_type(participant, type);
    auto* t = participant->create_topic(topic, type, fdds::TOPIC_QOS_DEFAULT);
    auto* pub = participant->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
    fdds::DataWriterQos q = fdds::DATAWRITER_QOS_DEFAULT;
    q.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
    q.history().depth = 50;
    q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
    writer = pub->create_datawriter(t, q);
  }
  ~RawWriter() {
    participant->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant);
  }
  bool matched() const {
    fdds::PublicationMatchedStatus st;
    writer->get_publication_matched_status(st);
    return st.current_count > 0;
  }
  void send(Bytes b) { ASSERT_TRUE(writer->write(&b)) << "raw write failed"; }
};

const Bytes kHeader{0x00, 0x01, 0x00, 0x00};  // CDR little endian

Bytes le32(uint32_t v) { return {uint8_t(v), uint8_t(v >> 8), uint8_t(v >> 16), uint8_t(v >> 24)}; }
Bytes cat(std::initializer_list<Bytes> parts) {
  Bytes out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}
// std_msgs/String "hi" exactly as CDR would carry it.
Bytes good_string() { return cat({kHeader, le32(3), {'h', 'i', 0}}); }

}  // namespace

TEST(Malformed, StringSamplesAreDroppedCountedAndTheNodeKeepsWorking) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "victim");
  std::atomic<int> good{0};
  auto sub = node->create_subscription<std_msgs::msg::String>(
      unique_topic(), QoS(50), [&](const std_msgs::msg::String& s) { good += s.data() == "hi"; });
  RawWriter raw("rt" + unique_topic(), "std_msgs::msg::dds_::String_");
  ASSERT_TRUE(wait_until([&] { return sub->publisher_count() == 1 && raw.matched(); }));

  raw.send(good_string());
  raw.send(Bytes{0x00, 0x01});                                   // shorter than the header
  raw.send(cat({kHeader, le32(100), {'h', 'i'}}));               // truncated: 100 announced, 2 sent
  raw.send(cat({kHeader, le32(0xfffffff0u), {'x', 0}}));         // length field near 4 GiB
  raw.send(cat({{0x7f, 0x7f, 0, 0}, le32(3), {'h', 'i', 0}}));  // unknown encapsulation
  std::mt19937 rng(7);
  Bytes garbage(512);
  for (auto& b : garbage) b = static_cast<uint8_t>(rng());
  garbage[0] = 0x00; garbage[1] = 0x01; garbage[2] = 0; garbage[3] = 0;
  garbage[4] = 0xff; garbage[7] = 0x7f;  // a length field no payload can satisfy
  raw.send(garbage);
  raw.send(good_string());

  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  ASSERT_TRUE(exec.spin_until([&] { return good >= 2 && sub->dropped_count() >= 5; }, 3s))
      << "good=" << good << " dropped=" << sub->dropped_count();
  EXPECT_EQ(good.load(), 2);
  EXPECT_EQ(sub->dropped_count(), 5u);
  EXPECT_NE(sub->last_drop_reason().find("std_msgs::msg::dds_::String_"), std::string::npos);
}

TEST(Malformed, OversizedSequenceLengthInAnImageIsDropped) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "image_victim");
  std::atomic<int> good{0};
  auto sub = node->create_subscription<sensor_msgs::msg::Image>(
      unique_topic(), QoS(10), [&](const sensor_msgs::msg::Image& m) { good += m.width() == 2; });
  RawWriter raw("rt" + unique_topic(), "sensor_msgs::msg::dds_::Image_");
  ASSERT_TRUE(wait_until([&] { return sub->publisher_count() == 1 && raw.matched(); }));
  // Header{stamp{sec,nanosec}, frame_id ""} height width encoding "" is_bigendian step data[]
  auto image = [](uint32_t data_len, Bytes data) {
    return cat({kHeader, le32(0), le32(0), le32(1), {0, 0, 0, 0}, le32(1), le32(2), le32(1),
                {0, 0, 0, 0}, le32(6), le32(data_len), data});
  };
  raw.send(image(6, {1, 2, 3, 4, 5, 6}));             // well formed: 1x2 rgb8
  raw.send(image(0x7fffffffu, {1, 2, 3, 4, 5, 6}));   // 2 GiB announced, 6 bytes present
  raw.send(image(6, {1, 2, 3, 4, 5, 6}));
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  ASSERT_TRUE(exec.spin_until([&] { return good >= 2 && sub->dropped_count() >= 1; }, 3s))
      << "good=" << good << " dropped=" << sub->dropped_count();
  EXPECT_EQ(sub->dropped_count(), 1u);
}
