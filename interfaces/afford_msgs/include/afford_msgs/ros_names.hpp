// ROS 2's mapping of names onto DDS (rmw_fastrtps namespace_prefix.cpp,
// rmw_service.cpp, type_support_common.hpp; design article 140_topic_and_service_name_mapping):
//   topic   /robot1/cam/image          -> rt/robot1/cam/image
//   service /node/get_parameters       -> rq/node/get_parametersRequest, rr/node/get_parametersReply
//   type    sensor_msgs/msg/Image      -> sensor_msgs::msg::dds_::Image_
// Header-only and free of DDS so that tests and tools can use it; the runtime may replace it.
// Names are taken as fully qualified (namespace resolution and remapping are the caller's job).
#pragma once

#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>

namespace afford::msgs {

// DDS topic names are limited to 256 characters, prefix included (design article 140).
inline constexpr std::size_t kMaxDdsTopicNameLength = 256;

namespace detail {

inline std::string_view strip_leading_slash(std::string_view name) {
  return (!name.empty() && name.front() == '/') ? name.substr(1) : name;
}

inline std::string checked_topic(std::string_view prefix, std::string_view ros_name,
                                 std::string_view suffix) {
  const std::string_view bare = strip_leading_slash(ros_name);
  if (bare.empty()) {
    throw std::invalid_argument("ROS name '" + std::string(ros_name) + "' is empty");
  }
  std::string dds;
  dds.reserve(prefix.size() + bare.size() + suffix.size());
  dds.append(prefix).append(bare).append(suffix);
  if (dds.size() > kMaxDdsTopicNameLength) {
    throw std::invalid_argument("DDS topic name for '" + std::string(ros_name) + "' has " +
                                std::to_string(dds.size()) + " characters, more than " +
                                std::to_string(kMaxDdsTopicNameLength));
  }
  return dds;
}

}  // namespace detail

// "/robot1/cam/image" (or "robot1/cam/image") -> "rt/robot1/cam/image".
inline std::string dds_topic_name(std::string_view ros_topic) {
  return detail::checked_topic("rt/", ros_topic, "");
}

// A service's request and reply topics: "/n/get_parameters" -> "rq/n/get_parametersRequest".
inline std::string dds_request_topic_name(std::string_view ros_service) {
  return detail::checked_topic("rq/", ros_service, "Request");
}
inline std::string dds_reply_topic_name(std::string_view ros_service) {
  return detail::checked_topic("rr/", ros_service, "Reply");
}

// "rt/robot1/cam/image" -> "/robot1/cam/image"; nullopt when the name is not a ROS topic.
inline std::optional<std::string> ros_topic_name(std::string_view dds_topic) {
  constexpr std::string_view prefix = "rt/";
  if (dds_topic.size() <= prefix.size() || dds_topic.substr(0, prefix.size()) != prefix) {
    return std::nullopt;
  }
  return "/" + std::string(dds_topic.substr(prefix.size()));
}

// The DDS type name of a ROS type: ("sensor_msgs", "msg", "Image") -> "sensor_msgs::msg::dds_::Image_";
// services: ("rcl_interfaces", "srv", "GetParameters_Request").
inline std::string dds_type_name(std::string_view package, std::string_view kind,
                                 std::string_view type) {
  std::string out;
  out.append(package).append("::").append(kind).append("::dds_::").append(type).append("_");
  return out;
}

// "sensor_msgs/msg/Image" -> "sensor_msgs::msg::dds_::Image_"; throws on anything else.
inline std::string dds_type_name(std::string_view ros_type) {
  const auto first = ros_type.find('/');
  const auto second = first == std::string_view::npos ? first : ros_type.find('/', first + 1);
  if (first == 0 || second == std::string_view::npos || second == first + 1 ||
      second + 1 >= ros_type.size() || ros_type.find('/', second + 1) != std::string_view::npos) {
    throw std::invalid_argument("'" + std::string(ros_type) +
                                "' is not a ROS type name of the form pkg/msg/Type");
  }
  return dds_type_name(ros_type.substr(0, first), ros_type.substr(first + 1, second - first - 1),
                       ros_type.substr(second + 1));
}

// "sensor_msgs::msg::dds_::Image_" -> "sensor_msgs/msg/Image" (the name rosbag2 and `ros2 topic`
// show); nullopt when the name does not follow the convention.
inline std::optional<std::string> ros_type_name(std::string_view dds_type) {
  constexpr std::string_view marker = "::dds_::";
  const auto at = dds_type.find(marker);
  if (at == std::string_view::npos || dds_type.size() < at + marker.size() + 2 ||
      dds_type.back() != '_') {
    return std::nullopt;
  }
  const std::string_view scope = dds_type.substr(0, at);  // pkg::msg
  const auto sep = scope.find("::");
  if (sep == 0 || sep == std::string_view::npos || sep + 2 >= scope.size() ||
      scope.find("::", sep + 2) != std::string_view::npos) {
    return std::nullopt;
  }
  const std::string_view type =
      dds_type.substr(at + marker.size(), dds_type.size() - at - marker.size() - 1);
  std::string out;
  out.append(scope.substr(0, sep)).append("/").append(scope.substr(sep + 2)).append("/").append(type);
  return out;
}

}  // namespace afford::msgs
