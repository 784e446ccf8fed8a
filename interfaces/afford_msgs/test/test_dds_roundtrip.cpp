// Two real Fast DDS DomainParticipants (plain DDS API, no framework) in this process: a
// DataWriter in one and a DataReader in the other, talking over UDP on loopback only, on a domain
// id and topic names derived from the process id so that tests running in parallel never meet.
// For sensor_msgs/Image, afford_msgs/Skeleton and rcl_interfaces/srv/GetParameters_Request it
// checks what the remote participant discovers (the DDS type name and ROS 2 topic name), and a
// round trip with every field compared; plus a 1 MiB Image delivered intact.
#include "test_fill.hpp"

#include <afford_msgs/msg/SkeletonPubSubTypes.h>
#include <afford_msgs/ros_names.hpp>
#include <rcl_interfaces/srv/GetParametersPubSubTypes.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastrtps/utils/IPLocator.h>
#include <fastrtps/xmlparser/XMLProfileManager.h>

#include <gtest/gtest.h>

#include <unistd.h>

#include <chrono>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

namespace fdds = eprosima::fastdds::dds;
namespace rtps = eprosima::fastrtps::rtps;
namespace am = afford::msgs;
namespace amt = afford::msgs::test;

namespace {

constexpr auto kTimeout = std::chrono::seconds(15);

// Domain ids 100..199 (UDP ports for ids up to 232 are valid), away from ROS 2's default 0.
fdds::DomainId_t test_domain() { return 100 + static_cast<fdds::DomainId_t>(getpid() % 100); }

std::string test_namespace() { return "/afford_msgs_test_" + std::to_string(getpid()); }

// Remembers the topic and type name of every remote DataWriter this participant discovers.
class DiscoveryLog : public fdds::DomainParticipantListener {
 public:
  void on_publisher_discovery(fdds::DomainParticipant*, rtps::WriterDiscoveryInfo&& info) override {
    if (info.status != rtps::WriterDiscoveryInfo::DISCOVERED_WRITER) return;
    std::lock_guard<std::mutex> lock(mutex_);
    writers_[info.info.topicName().to_string()] = info.info.typeName().to_string();
  }
  // The type name a remote writer on `topic` announced, or "" if none was discovered.
  std::string writer_type(const std::string& topic) const {
    std::lock_guard<std::mutex> lock(mutex_);
    const auto it = writers_.find(topic);
    return it == writers_.end() ? std::string() : it->second;
  }

 private:
  mutable std::mutex mutex_;
  std::map<std::string, std::string> writers_;
};

// A participant that talks UDPv4 on 127.0.0.1 only and finds its peers there by unicast, so the
// test needs no multicast and never leaves the host. Deletes everything it created.
class Participant {
 public:
  explicit Participant(const std::string& name, fdds::DomainParticipantListener* listener = nullptr) {
    fdds::DomainParticipantQos qos;
    qos.name(name);
    qos.transport().use_builtin_transports = false;
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    // Participant ids grow within a process (each test makes a new pair); an initial peer is
    // tried on the ports of ids 0..maxInitialPeersRange-1 (default 4), so widen that range.
    udp->maxInitialPeersRange = 32;
    qos.transport().user_transports.push_back(udp);
    rtps::Locator_t peer;
    peer.kind = LOCATOR_KIND_UDPv4;
    eprosima::fastrtps::rtps::IPLocator::setIPv4(peer, 127, 0, 0, 1);
    qos.wire_protocol().builtin.initialPeersList.push_back(peer);
    participant_ = fdds::DomainParticipantFactory::get_instance()->create_participant(
        test_domain(), qos, listener, fdds::StatusMask::none());
  }
  ~Participant() {
    if (participant_ == nullptr) return;
    participant_->delete_contained_entities();
    fdds::DomainParticipantFactory::get_instance()->delete_participant(participant_);
  }
  Participant(const Participant&) = delete;
  Participant& operator=(const Participant&) = delete;
  fdds::DomainParticipant* get() const { return participant_; }

 private:
  fdds::DomainParticipant* participant_ = nullptr;
};

template <class Predicate>
bool wait_until(Predicate done) {
  const auto deadline = std::chrono::steady_clock::now() + kTimeout;
  while (!done()) {
    if (std::chrono::steady_clock::now() > deadline) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return true;
}

struct Received {
  bool ok = false;
  std::string discovered_type;  // the type name participant B discovered for A's writer
};

// Publishes `sample` from participant A on `dds_topic` and takes it in participant B.
template <class PubSubType>
Received send(const std::string& dds_topic, const typename PubSubType::type& sample,
              typename PubSubType::type& out) {
  DiscoveryLog log;
  Participant a("afford_msgs_test_writer");
  Participant b("afford_msgs_test_reader", &log);
  Received result;
  if (a.get() == nullptr || b.get() == nullptr) {
    ADD_FAILURE() << "could not create the participants on domain " << test_domain();
    return result;
  }
  fdds::TypeSupport type_a(new PubSubType());
  fdds::TypeSupport type_b(new PubSubType());
  EXPECT_EQ(type_a.register_type(a.get()), ReturnCode_t::RETCODE_OK);
  EXPECT_EQ(type_b.register_type(b.get()), ReturnCode_t::RETCODE_OK);
  fdds::Topic* topic_a = a.get()->create_topic(dds_topic, type_a.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Topic* topic_b = b.get()->create_topic(dds_topic, type_b.get_type_name(), fdds::TOPIC_QOS_DEFAULT);
  fdds::Publisher* publisher = a.get()->create_publisher(fdds::PUBLISHER_QOS_DEFAULT);
  fdds::Subscriber* subscriber = b.get()->create_subscriber(fdds::SUBSCRIBER_QOS_DEFAULT);
  if (!topic_a || !topic_b || !publisher || !subscriber) {
    ADD_FAILURE() << "could not create topics, publisher or subscriber for " << dds_topic;
    return result;
  }
  // ROS 2's default profile: reliable, volatile, keep last (depth 10; 1 is enough here).
  fdds::DataWriterQos wqos = fdds::DATAWRITER_QOS_DEFAULT;
  wqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  wqos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  wqos.history().depth = 1;
  fdds::DataReaderQos rqos = fdds::DATAREADER_QOS_DEFAULT;
  rqos.reliability().kind = fdds::RELIABLE_RELIABILITY_QOS;
  rqos.history().kind = fdds::KEEP_LAST_HISTORY_QOS;
  rqos.history().depth = 1;
  fdds::DataWriter* writer = publisher->create_datawriter(topic_a, wqos);
  fdds::DataReader* reader = subscriber->create_datareader(topic_b, rqos);
  if (!writer || !reader) {
    ADD_FAILURE() << "could not create the DataWriter or DataReader for " << dds_topic;
    return result;
  }
  const bool matched = wait_until([&] {
    fdds::PublicationMatchedStatus pub;
    fdds::SubscriptionMatchedStatus sub;
    writer->get_publication_matched_status(pub);
    reader->get_subscription_matched_status(sub);
    return pub.current_count >= 1 && sub.current_count >= 1;
  });
  if (!matched) {
    ADD_FAILURE() << "writer and reader on " << dds_topic << " did not match within "
                  << kTimeout.count() << " s";
    return result;
  }
  wait_until([&] { return !log.writer_type(dds_topic).empty(); });
  result.discovered_type = log.writer_type(dds_topic);

  auto copy = sample;  // write() takes a non-const pointer
  if (!writer->write(&copy)) {
    ADD_FAILURE() << "write failed on " << dds_topic;
    return result;
  }
  if (!reader->wait_for_unread_message(eprosima::fastrtps::Duration_t(kTimeout.count(), 0))) {
    ADD_FAILURE() << "no sample arrived on " << dds_topic << " within " << kTimeout.count() << " s";
    return result;
  }
  fdds::SampleInfo info;
  result.ok = reader->take_next_sample(&out, &info) == ReturnCode_t::RETCODE_OK && info.valid_data;
  EXPECT_TRUE(result.ok) << "take_next_sample on " << dds_topic;
  return result;
}

}  // namespace

TEST(DdsRoundTrip, ImageNameTypeAndEveryField) {
  const std::string ros_topic = test_namespace() + "/camera/rgb/image_raw";
  const std::string dds_topic = am::dds_topic_name(ros_topic);
  EXPECT_EQ(dds_topic, "rt" + ros_topic);
  const auto sent = amt::filled_image(3 * 640);  // a small image: one row of 640 rgb pixels x 256
  sensor_msgs::msg::Image got;
  const Received r = send<sensor_msgs::msg::ImagePubSubType>(dds_topic, sent, got);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.discovered_type, "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(got.header().stamp().sec(), sent.header().stamp().sec());
  EXPECT_EQ(got.header().stamp().nanosec(), sent.header().stamp().nanosec());
  EXPECT_EQ(got.header().frame_id(), sent.header().frame_id());
  EXPECT_EQ(got.height(), sent.height());
  EXPECT_EQ(got.width(), sent.width());
  EXPECT_EQ(got.encoding(), sent.encoding());
  EXPECT_EQ(got.is_bigendian(), sent.is_bigendian());
  EXPECT_EQ(got.step(), sent.step());
  EXPECT_EQ(got.data(), sent.data());
  EXPECT_TRUE(got == sent);  // the generated operator== compares every member
}

TEST(DdsRoundTrip, OneMebibyteImageArrivesIntact) {
  const std::string dds_topic = am::dds_topic_name(test_namespace() + "/camera/depth/image_raw");
  const auto sent = amt::filled_image(std::size_t{1} << 20);
  ASSERT_EQ(sent.data().size(), std::size_t{1} << 20);
  sensor_msgs::msg::Image got;
  const Received r = send<sensor_msgs::msg::ImagePubSubType>(dds_topic, sent, got);
  ASSERT_TRUE(r.ok);
  ASSERT_EQ(got.data().size(), sent.data().size());
  std::size_t first_difference = got.data().size();
  for (std::size_t i = 0; i < got.data().size(); ++i) {
    if (got.data()[i] != sent.data()[i]) {
      first_difference = i;
      break;
    }
  }
  EXPECT_EQ(first_difference, got.data().size()) << "payload differs from byte " << first_difference;
  EXPECT_TRUE(got == sent);
}

TEST(DdsRoundTrip, SkeletonNameTypeAndEveryField) {
  const std::string ros_topic = test_namespace() + "/skeleton";
  const std::string dds_topic = am::dds_topic_name(ros_topic);
  EXPECT_EQ(dds_topic, "rt" + ros_topic);
  const auto sent = amt::filled_skeleton();
  afford_msgs::msg::Skeleton got;
  const Received r = send<afford_msgs::msg::SkeletonPubSubType>(dds_topic, sent, got);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.discovered_type, "afford_msgs::msg::dds_::Skeleton_");
  EXPECT_EQ(got.header().stamp().sec(), sent.header().stamp().sec());
  EXPECT_EQ(got.header().stamp().nanosec(), sent.header().stamp().nanosec());
  EXPECT_EQ(got.header().frame_id(), sent.header().frame_id());
  EXPECT_EQ(got.video_id(), sent.video_id());
  EXPECT_EQ(got.frame(), sent.frame());
  for (std::size_t j = 0; j < sent.position().size(); ++j) {
    EXPECT_EQ(got.position()[j].x(), sent.position()[j].x()) << "joint " << j;
    EXPECT_EQ(got.position()[j].y(), sent.position()[j].y()) << "joint " << j;
    EXPECT_EQ(got.position()[j].z(), sent.position()[j].z()) << "joint " << j;
    EXPECT_EQ(got.position_confidence()[j], sent.position_confidence()[j]) << "joint " << j;
  }
  for (std::size_t j = 0; j < sent.orientation().size(); ++j) {
    EXPECT_EQ(got.orientation()[j], sent.orientation()[j]) << "joint " << j;
    EXPECT_EQ(got.orientation_confidence()[j], sent.orientation_confidence()[j]) << "joint " << j;
  }
  EXPECT_TRUE(got == sent);
}

TEST(DdsRoundTrip, GetParametersRequestNameTypeAndEveryField) {
  const std::string ros_service = test_namespace() + "/labeling/get_parameters";
  const std::string dds_topic = am::dds_request_topic_name(ros_service);
  EXPECT_EQ(dds_topic, "rq" + ros_service + "Request");
  EXPECT_EQ(am::dds_reply_topic_name(ros_service), "rr" + ros_service + "Reply");
  const auto sent = amt::filled_get_parameters_request();
  rcl_interfaces::srv::GetParameters_Request got;
  const Received r = send<rcl_interfaces::srv::GetParameters_RequestPubSubType>(dds_topic, sent, got);
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.discovered_type, "rcl_interfaces::srv::dds_::GetParameters_Request_");
  EXPECT_EQ(got.names(), sent.names());
  EXPECT_TRUE(got == sent);
}
