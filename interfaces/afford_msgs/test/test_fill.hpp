// Filled samples for the tests: every field set to a value that differs from its default, so a
// round trip that drops or swaps a field shows.
#pragma once

#include <cstddef>

#include <afford_msgs/msg/Skeleton.h>
#include <rcl_interfaces/srv/GetParameters.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfo.h>
#include <rcl_interfaces/msg/ParameterEvent.h>
#include <afford_msgs/msg/SegmentLabels.h>
#include <afford_msgs/msg/AssistiveTask.h>
#include <sensor_msgs/msg/Image.h>
#include <tf2_msgs/msg/TFMessage.h>

namespace afford::msgs::test {

// An rgb8 image of `data_bytes` bytes (width = data_bytes / 3 / height rounded) with a pattern
// that makes every byte depend on its position.
sensor_msgs::msg::Image filled_image(std::size_t data_bytes);
afford_msgs::msg::Skeleton filled_skeleton();
rcl_interfaces::srv::GetParameters_Request filled_get_parameters_request();
rcl_interfaces::msg::ParameterEvent filled_parameter_event();
rmw_dds_common::msg::ParticipantEntitiesInfo filled_participant_entities_info();
tf2_msgs::msg::TFMessage filled_tf_message();
afford_msgs::msg::SegmentLabels filled_segment_labels();
afford_msgs::msg::AssistiveTask filled_assistive_task();

}  // namespace afford::msgs::test
