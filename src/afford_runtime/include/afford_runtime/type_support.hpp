// Maps a generated message type T (fastddsgen -typeros2) to its PubSubType, its DDS type name
// and its ROS 2 type name, and wraps the PubSubType so that a malformed sample is dropped and
// counted instead of crashing the process (see safe_type.cpp).
//
// Register a type once, at global scope, after including its generated headers:
//   #include <sensor_msgs/msg/Image.h>
//   #include <sensor_msgs/msg/ImagePubSubTypes.h>
//   AFFORD_RUNTIME_MESSAGE(sensor_msgs, msg, Image)
//   AFFORD_RUNTIME_SERVICE(std_srvs, Trigger)   // defines std_srvs::srv::Trigger{Request,Response}
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace afford::runtime {

// Specialised by AFFORD_RUNTIME_MESSAGE for each generated type.
template <class T>
struct MessageTraits;

struct TypeInfo {
  std::string dds_name;  // "pkg::msg::dds_::T_", as ROS 2's rmw names it
  std::string ros_name;  // "pkg/msg/T"
  // Makes the generated PubSubType; the runtime wraps it (make_safe_type) before registering.
  std::function<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>()> make;
};

template <class T>
const TypeInfo& type_info() {
  static const TypeInfo info{
      std::string(MessageTraits<T>::package) + "::" + MessageTraits<T>::subfolder + "::dds_::" +
          MessageTraits<T>::name + "_",
      std::string(MessageTraits<T>::package) + "/" + MessageTraits<T>::subfolder + "/" +
          MessageTraits<T>::name,
      [] { return std::make_unique<typename MessageTraits<T>::PubSubType>(); }};
  return info;
}

// Wraps a generated type: same name, sizes and serialization, but deserialize() catches Fast CDR
// exceptions, std::bad_alloc and any other exception and reports failure (the reader then drops
// the sample). Failures are counted per thread so the subscription that called take() can count
// its own drops (deserialization happens inside take(), on the caller's thread).
std::unique_ptr<eprosima::fastdds::dds::TopicDataType> make_safe_type(
    std::unique_ptr<eprosima::fastdds::dds::TopicDataType> inner);

namespace detail {
// Deserialization failures seen on this thread so far, and the last failure's reason.
uint64_t deserialize_failures_on_this_thread();
const std::string& last_deserialize_error_on_this_thread();
}  // namespace detail

}  // namespace afford::runtime

#define AFFORD_RUNTIME_MESSAGE(PKG, SUB, NAME)                  \
  namespace afford::runtime {                                   \
  template <>                                                   \
  struct MessageTraits<::PKG::SUB::NAME> {                      \
    using PubSubType = ::PKG::SUB::NAME##PubSubType;            \
    static constexpr const char* package = #PKG;                \
    static constexpr const char* subfolder = #SUB;              \
    static constexpr const char* name = #NAME;                  \
  };                                                            \
  }

// A ROS 2 service `PKG/srv/NAME`: registers NAME_Request and NAME_Response and defines the tag
// type PKG::srv::NAME (Request, Response, name), like rclcpp's std_srvs::srv::Trigger.
#define AFFORD_RUNTIME_SERVICE(PKG, NAME)                       \
  AFFORD_RUNTIME_MESSAGE(PKG, srv, NAME##_Request)              \
  AFFORD_RUNTIME_MESSAGE(PKG, srv, NAME##_Response)             \
  namespace PKG::srv {                                          \
  struct NAME {                                                 \
    using Request = NAME##_Request;                             \
    using Response = NAME##_Response;                           \
    static constexpr const char* ros_name = #PKG "/srv/" #NAME; \
  };                                                            \
  }
