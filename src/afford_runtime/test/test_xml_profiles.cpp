// The Fast DDS XML profiles in config/: both load, the network one names the participant
// profile the runtime picks up, and nodes on it still talk; a named data_writer profile is used.
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
namespace fdds = eprosima::fastdds::dds;

TEST(XmlProfiles, LocalhostAndNetworkProfilesLoadAndDeliver) {
  auto* f = fdds::DomainParticipantFactory::get_instance();
  ASSERT_EQ(f->load_XML_profiles_file(std::string(AFFORD_CONFIG_DIR) + "/fastdds_localhost.xml"),
            ReturnCode_t::RETCODE_OK);
  ASSERT_EQ(f->load_XML_profiles_file(std::string(AFFORD_CONFIG_DIR) + "/fastdds_network.xml"),
            ReturnCode_t::RETCODE_OK);
  fdds::DomainParticipantQos q;
  ASSERT_EQ(f->get_participant_qos_from_profile("afford_participant", q), ReturnCode_t::RETCODE_OK);
  EXPECT_FALSE(q.transport().use_builtin_transports);

  auto ctx = make_context(66);
  auto node = std::make_shared<Node>(ctx, "xml_node");
  QoS wq;
  wq.fastdds_profile = "afford_reliable_writer";
  QoS rq;
  rq.fastdds_profile = "afford_reliable_reader";
  std::atomic<int> got{0};
  auto sub = node->create_subscription<std_msgs::msg::String>(
      unique_topic(), rq, [&](const std_msgs::msg::String&) { ++got; });
  auto pub = node->create_publisher<std_msgs::msg::String>(unique_topic(), wq);
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == 1; }));
  pub->publish(text("over xml"));
  Executor exec(ctx);
  exec.add_node(node);
  EXPECT_TRUE(exec.spin_until([&] { return got > 0; }, 2s));
  QoS missing;
  missing.fastdds_profile = "no_such_profile";
  EXPECT_THROW(node->create_publisher<std_msgs::msg::String>(unique_topic("x"), missing), std::runtime_error);
}
