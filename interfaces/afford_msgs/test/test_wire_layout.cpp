// The bytes on the wire: the DDS type name of every generated type follows ROS 2's convention,
// and the CDR of a few messages equals what ROS 2 (rmw_fastrtps, plain little-endian CDR with
// 4-byte encapsulation header, strings with their NUL and a length that counts it) sends,
// written out here by hand from the .msg definitions.
#include "all_types.hpp"

#include <afford_msgs/ros_names.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <set>
#include <string>
#include <vector>

namespace am = afford::msgs;
using afford::msgs::test::for_each_interface_type;

namespace {

template <class PubSubType>
std::vector<std::uint8_t> serialize(typename PubSubType::type sample) {
  PubSubType type;
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(&sample)());
  EXPECT_TRUE(type.serialize(&sample, &payload));
  return {payload.data, payload.data + payload.length};
}

const std::vector<std::uint8_t> kLittleEndianCdr = {0x00, 0x01, 0x00, 0x00};

std::vector<std::uint8_t> with_encapsulation(const std::vector<std::uint8_t>& body) {
  std::vector<std::uint8_t> all = kLittleEndianCdr;
  all.insert(all.end(), body.begin(), body.end());
  return all;
}

}  // namespace

TEST(WireLayout, EveryTypeHasTheRos2DdsTypeName) {
  std::set<std::string> names;
  int count = 0;
  for_each_interface_type([&](auto tag, const char* ros_type) {
    typename decltype(tag)::type type;
    EXPECT_EQ(type.getName(), am::dds_type_name(ros_type)) << ros_type;
    EXPECT_EQ(am::ros_type_name(type.getName()).value_or(""), ros_type);
    names.insert(type.getName());
    ++count;
  });
  EXPECT_EQ(count, afford::msgs::test::kNumInterfaceTypes);
  EXPECT_EQ(names.size(), static_cast<std::size_t>(count)) << "two types share a DDS name";
  EXPECT_EQ(names.count("sensor_msgs::msg::dds_::Image_"), 1u);
  EXPECT_EQ(names.count("afford_msgs::msg::dds_::Skeleton_"), 1u);
  EXPECT_EQ(names.count("rcl_interfaces::srv::dds_::GetParameters_Request_"), 1u);
  EXPECT_EQ(names.count("rmw_dds_common::msg::dds_::ParticipantEntitiesInfo_"), 1u);
  // Escaped IDL keywords/identifiers keep their ROS names.
  EXPECT_EQ(names.count("std_msgs::msg::dds_::String_"), 1u);
}

TEST(WireLayout, HeaderBytes) {
  std_msgs::msg::Header h;
  h.stamp().sec(1);
  h.stamp().nanosec(2);
  h.frame_id("ab");
  EXPECT_EQ(serialize<std_msgs::msg::HeaderPubSubType>(h),
            with_encapsulation({1, 0, 0, 0, 2, 0, 0, 0, 3, 0, 0, 0, 'a', 'b', 0}));
}

TEST(WireLayout, ImageBytes) {
  sensor_msgs::msg::Image im;
  im.header().stamp().sec(1);
  im.header().stamp().nanosec(2);
  im.header().frame_id("f");
  im.height(2);
  im.width(1);
  im.encoding("mono8");
  im.is_bigendian(0);
  im.step(1);
  im.data({0xaa, 0xbb});
  EXPECT_EQ(serialize<sensor_msgs::msg::ImagePubSubType>(im),
            with_encapsulation({1, 0, 0, 0, 2, 0, 0, 0,            // stamp
                                2, 0, 0, 0, 'f', 0, 0, 0,          // frame_id + 2 pad
                                2, 0, 0, 0, 1, 0, 0, 0,            // height, width
                                6, 0, 0, 0, 'm', 'o', 'n', 'o', '8', 0,  // encoding
                                0, 0,                              // is_bigendian + 1 pad
                                1, 0, 0, 0,                        // step
                                2, 0, 0, 0, 0xaa, 0xbb}));         // data
}

TEST(WireLayout, EmptyRequestIsOneByte) {
  // rmw_fastrtps serializes an empty message as its one dummy uint8.
  EXPECT_EQ(serialize<std_srvs::srv::Trigger_RequestPubSubType>({}), with_encapsulation({0}));
  EXPECT_EQ(serialize<lifecycle_msgs::srv::GetState_RequestPubSubType>({}), with_encapsulation({0}));
}

TEST(WireLayout, HumbleGidIs24Bytes) {
  rmw_dds_common::msg::Gid gid;
  for (std::size_t i = 0; i < gid.data().size(); ++i) gid.data()[i] = static_cast<std::uint8_t>(i);
  const auto bytes = serialize<rmw_dds_common::msg::GidPubSubType>(gid);
  ASSERT_EQ(bytes.size(), 4u + 24u);
  for (std::size_t i = 0; i < 24; ++i) EXPECT_EQ(bytes[4 + i], i);
}

TEST(WireLayout, SkeletonSize) {
  // header 13 -> pad 16, video_id "" 5 -> 21, pad 24, frame 28, pad 32 (doubles align to 8),
  // 15 points x 24 = 360, 15 confidences x 8 = 120, 11 x 9 orientation x 8 = 792, 11 x 8 = 88.
  const auto bytes = serialize<afford_msgs::msg::SkeletonPubSubType>({});
  EXPECT_EQ(bytes.size(), 4u + 32u + 360u + 120u + 792u + 88u);
}

TEST(WireLayout, Detection3DLayout) {
  // vision_msgs 4.x: header (13) | results: length at 16 | bbox: Pose at 24 (doubles align to 8),
  // Vector3 at 80 | id at 104. One ObjectHypothesisWithPose after the length at 16: class_id at
  // 20, score at 32, pose at 40, covariance (36 doubles) at 96, so the bbox moves to 384.
  vision_msgs::msg::Detection3D d;
  d.id("7");
  EXPECT_EQ(serialize<vision_msgs::msg::Detection3DPubSubType>(d).size(), 4u + 104u + 4u + 2u);
  vision_msgs::msg::ObjectHypothesisWithPose h;
  h.hypothesis().score(0.5);
  h.pose().covariance()[35] = 2.0;
  d.results().push_back(h);
  d.bbox().size().z(4.0);
  const auto bytes = serialize<vision_msgs::msg::Detection3DPubSubType>(d);
  ASSERT_EQ(bytes.size(), 4u + 384u + 104u - 24u + 4u + 2u);
  const auto f64 = [&](std::size_t at) {
    double v;
    std::memcpy(&v, bytes.data() + 4 + at, sizeof v);
    return v;
  };
  EXPECT_EQ(bytes[4 + 16], 1u);                    // one result
  EXPECT_EQ(f64(32), 0.5);                         // hypothesis.score
  EXPECT_EQ(f64(64 + 24), 1.0);                    // pose.pose.orientation.w (ROS default)
  EXPECT_EQ(f64(96 + 35 * 8), 2.0);                // pose.covariance[35]
  EXPECT_EQ(f64(384 + 56 + 16), 4.0);              // bbox.size.z
  EXPECT_EQ(bytes[4 + 384 + 80], 2u);              // id: length 2 ("7" and its NUL)
  EXPECT_EQ(bytes[4 + 384 + 84], '7');
}

TEST(WireLayout, Ros2DefaultsApply) {
  EXPECT_EQ(geometry_msgs::msg::Quaternion().w(), 1.0);
  EXPECT_EQ(geometry_msgs::msg::Quaternion().x(), 0.0);
  EXPECT_FALSE(rcl_interfaces::msg::ParameterDescriptor().read_only());
  EXPECT_FALSE(rcl_interfaces::msg::ParameterDescriptor().dynamic_typing());
}

TEST(WireLayout, Ros2Constants) {
  EXPECT_EQ(lifecycle_msgs::msg::State_Constants::PRIMARY_STATE_ACTIVE, 3);
  EXPECT_EQ(lifecycle_msgs::msg::State_Constants::TRANSITION_STATE_ERRORPROCESSING, 15);
  EXPECT_EQ(lifecycle_msgs::msg::Transition_Constants::TRANSITION_ACTIVE_SHUTDOWN, 7);
  EXPECT_EQ(lifecycle_msgs::msg::Transition_Constants::TRANSITION_DESTROY, 8);
  EXPECT_EQ(lifecycle_msgs::msg::Transition_Constants::TRANSITION_ON_SHUTDOWN_SUCCESS, 50);
  EXPECT_EQ(lifecycle_msgs::msg::Transition_Constants::TRANSITION_CALLBACK_ERROR, 99);
  EXPECT_EQ(nav2_msgs::srv::ManageLifecycleNodes_Request_Constants::CLEANUP, 6);
  EXPECT_EQ(rcl_interfaces::msg::ParameterType_Constants::PARAMETER_STRING_ARRAY, 9);
  EXPECT_EQ(rcl_interfaces::msg::Log_Constants::FATAL, 50);
  EXPECT_EQ(rcl_interfaces::srv::ListParameters_Request_Constants::DEPTH_RECURSIVE, 0u);
  EXPECT_EQ(sensor_msgs::msg::PointField_Constants::FLOAT64, 8);
}
