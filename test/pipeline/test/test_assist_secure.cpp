// The assistive pipeline with DDS Security on: a keystore made by tools/security/create_keystore.sh
// (enclave /afford, everything allowed, domain 161), and `afford launch bringup/assist.yaml` on one
// real CAD-120 video with ROS_SECURITY_ENABLE=true, ROS_SECURITY_STRATEGY=Enforce and
// ROS_SECURITY_ENCLAVE_OVERRIDE=/afford (one enclave for the launcher, the container and the
// report). It must end by itself with status 0 and the video's summary, every participant secured;
// a plain Fast DDS participant without credentials, there all along, never matches the pipeline's
// activity and assist writers and reads none of their samples.
#include <afford_msgs/msg/ActivityEstimate.h>
#include <afford_msgs/msg/ActivityEstimatePubSubTypes.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <afford_msgs/msg/AssistiveTaskPubSubTypes.h>

#include "afford_test_support/run_command.hpp"
#include "afford_test_support/temp_dir.hpp"
#include "pipeline_support.hpp"

using namespace afford;
using namespace afford::pipeline_testing;

namespace {
constexpr int kDomain = 161;

int samples_in(fdds::DataReader* r) {
  int n = 0;
  afford_msgs::msg::ActivityEstimate a;
  afford_msgs::msg::AssistiveTask t;
  fdds::SampleInfo info;
  const bool activity = r->get_topicdescription()->get_type_name() == "afford_msgs::msg::dds_::ActivityEstimate_";
  while (r->take_next_sample(activity ? static_cast<void*>(&a) : static_cast<void*>(&t), &info) ==
         eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
    n += info.valid_data ? 1 : 0;
  }
  return n;
}

int matched(fdds::DataReader* r) {
  fdds::SubscriptionMatchedStatus s;
  r->get_subscription_matched_status(s);
  return s.total_count;
}
}  // namespace

TEST(AssistSecure, OneRealVideoEndsByItselfWithEveryParticipantSecured) {
  AFFORD_REQUIRE_CAD120(mat, "features/groundtruth/CAD120.mat");
  const fs::path model = cheap_model();
  ASSERT_TRUE(fs::exists(model));
  afford::testing::TempDir tmp("afford_assist_secure");
  const fs::path ks = tmp / "keystore";
  const auto made = afford::testing::run_command(std::string("'") + AFFORD_CREATE_KEYSTORE + "' --domain " +
                                                 std::to_string(kDomain) + " '" + ks.string() + "' /afford");
  ASSERT_EQ(made.code, 0) << made.out;

  RawParticipant raw(kDomain);  // no credentials
  auto* activity = raw.reader("rt/assist_secure/activity",
                              fdds::TypeSupport(new afford_msgs::msg::ActivityEstimatePubSubType()),
                              "afford_msgs::msg::dds_::ActivityEstimate_");
  auto* assist = raw.reader("rt/assist_secure/assist",
                            fdds::TypeSupport(new afford_msgs::msg::AssistiveTaskPubSubType()),
                            "afford_msgs::msg::dds_::AssistiveTask_");
  ASSERT_NE(activity, nullptr);
  ASSERT_NE(assist, nullptr);

  // Every process of the launch inherits these (the test process itself has no afford context).
  setenv("ROS_SECURITY_ENABLE", "true", 1);
  setenv("ROS_SECURITY_STRATEGY", "Enforce", 1);
  setenv("ROS_SECURITY_KEYSTORE", ks.c_str(), 1);
  setenv("ROS_SECURITY_ENCLAVE_OVERRIDE", "/afford", 1);
  LaunchRun launch(std::string(AFFORD_BRINGUP_DIR) + "/assist.yaml",
                   {"model:=" + model.string(), "subject:=1", "videos:=['0510175829']",
                    "namespace:=/assist_secure", "timeout:=240",
                    "data:=" + fs::absolute(afford::testing::cad120_dir()).string()},
                   kDomain);
  int leaked = 0;
  const bool ended = wait_until([&] {
    leaked += samples_in(activity) + samples_in(assist);
    return launch.wait(0ms);
  }, 300s);
  const std::string out = launch.output();
  ASSERT_TRUE(ended) << "the launch did not end by itself\n" << out;
  EXPECT_EQ(launch.status(), 0) << out;
  EXPECT_NE(out.find("videos: 1 (stream ended)"), std::string::npos) << out;
  EXPECT_EQ(out.find("incomplete ("), std::string::npos) << out;
  // Launcher, container and report each said so at start-up; none ran unsecured.
  size_t secured = 0;
  for (size_t at = out.find("security on: enclave /afford"); at != std::string::npos;
       at = out.find("security on: enclave /afford", at + 1)) {
    ++secured;
  }
  EXPECT_GE(secured, 2u) << out;
  EXPECT_EQ(out.find("security off"), std::string::npos) << out;
  leaked += samples_in(activity) + samples_in(assist);
  EXPECT_EQ(leaked, 0);
  EXPECT_EQ(matched(activity), 0);
  EXPECT_EQ(matched(assist), 0);
}
