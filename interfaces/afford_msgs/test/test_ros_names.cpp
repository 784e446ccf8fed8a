// The ROS 2 name mapping of afford_msgs/ros_names.hpp against the examples in its header (from
// rmw_fastrtps namespace_prefix.cpp, rmw_service.cpp, type_support_common.hpp).
#include <afford_msgs/ros_names.hpp>

#include <gtest/gtest.h>

#include <stdexcept>
#include <string>

namespace am = afford::msgs;

TEST(RosNames, TopicGetsRtPrefixWithoutLeadingSlash) {
  EXPECT_EQ(am::dds_topic_name("/robot1/cam/image"), "rt/robot1/cam/image");
  EXPECT_EQ(am::dds_topic_name("robot1/cam/image"), "rt/robot1/cam/image");
  EXPECT_EQ(am::dds_topic_name("/tf"), "rt/tf");
  EXPECT_EQ(am::dds_topic_name("/parameter_events"), "rt/parameter_events");
}

TEST(RosNames, ServiceGetsRequestAndReplyTopics) {
  EXPECT_EQ(am::dds_request_topic_name("/labeling/get_parameters"),
            "rq/labeling/get_parametersRequest");
  EXPECT_EQ(am::dds_reply_topic_name("/labeling/get_parameters"), "rr/labeling/get_parametersReply");
  EXPECT_EQ(am::dds_request_topic_name("/lifecycle_manager/manage_nodes"),
            "rq/lifecycle_manager/manage_nodesRequest");
}

TEST(RosNames, RejectsEmptyAndTooLongNames) {
  EXPECT_THROW(am::dds_topic_name(""), std::invalid_argument);
  EXPECT_THROW(am::dds_topic_name("/"), std::invalid_argument);
  // 256 characters in all is the DDS limit: "rt/" + 253 fits, "rt/" + 254 does not.
  EXPECT_EQ(am::dds_topic_name("/" + std::string(253, 'a')).size(), 256u);
  EXPECT_THROW(am::dds_topic_name("/" + std::string(254, 'a')), std::invalid_argument);
  // The service suffix counts too: "rq/" + 246 + "Request" = 256.
  EXPECT_NO_THROW(am::dds_request_topic_name(std::string(246, 's')));
  EXPECT_THROW(am::dds_request_topic_name(std::string(247, 's')), std::invalid_argument);
}

TEST(RosNames, TopicBackToRos) {
  EXPECT_EQ(am::ros_topic_name("rt/robot1/cam/image").value(), "/robot1/cam/image");
  EXPECT_FALSE(am::ros_topic_name("ros_discovery_info").has_value());
  EXPECT_FALSE(am::ros_topic_name("rq/x/get_parametersRequest").has_value());
  EXPECT_FALSE(am::ros_topic_name("rt/").has_value());
}

TEST(RosNames, TypeNames) {
  EXPECT_EQ(am::dds_type_name("sensor_msgs", "msg", "Image"), "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(am::dds_type_name("sensor_msgs/msg/Image"), "sensor_msgs::msg::dds_::Image_");
  EXPECT_EQ(am::dds_type_name("rcl_interfaces/srv/GetParameters_Request"),
            "rcl_interfaces::srv::dds_::GetParameters_Request_");
  EXPECT_THROW(am::dds_type_name("sensor_msgs/Image"), std::invalid_argument);
  EXPECT_THROW(am::dds_type_name("/msg/Image"), std::invalid_argument);
  EXPECT_THROW(am::dds_type_name("a/b/c/d"), std::invalid_argument);
  EXPECT_THROW(am::dds_type_name("a//c"), std::invalid_argument);
  EXPECT_THROW(am::dds_type_name("a/b/"), std::invalid_argument);
}

TEST(RosNames, TypeNameBackToRos) {
  EXPECT_EQ(am::ros_type_name("sensor_msgs::msg::dds_::Image_").value(), "sensor_msgs/msg/Image");
  EXPECT_EQ(am::ros_type_name("std_srvs::srv::dds_::Trigger_Request_").value(),
            "std_srvs/srv/Trigger_Request");
  EXPECT_FALSE(am::ros_type_name("sensor_msgs::msg::Image").has_value());
  EXPECT_FALSE(am::ros_type_name("Image_").has_value());
  EXPECT_FALSE(am::ros_type_name("a::b::c::dds_::T_").has_value());
  EXPECT_FALSE(am::ros_type_name("sensor_msgs::msg::dds_::Image").has_value());
}
