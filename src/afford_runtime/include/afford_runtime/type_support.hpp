// Maps a generated message type T (fastddsgen -typeros2) to its PubSubType, its DDS type name
// and its ROS 2 type name, and wraps the PubSubType so that a malformed sample is dropped and
// counted instead of crashing the process (see safe_type.cpp).
//
// Every type of an interface package is registered where it is generated (afford_interfaces in
// afford_cmake writes <pkg>/msg/<Name>Traits.h, included by <pkg>/msg/<Name>.h): including the
// type's header is all a user does.
//   #include <sensor_msgs/msg/Image.h>        // sensor_msgs::msg::Image, registered
//   #include <std_srvs/srv/Trigger.h>         // std_srvs::srv::Trigger{,_Request,_Response}
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace eprosima::fastdds::dds {
class TopicDataType;
}

namespace afford::runtime {

// Specialised for each generated type by its generated <Name>Traits.h: `package`, `subfolder`,
// `name` and `make_pubsub_type()` (a new PubSubType, defined in the interface library).
template <class T>
struct MessageTraits;

struct TypeInfo {
  std::string dds_name;  // "pkg::msg::dds_::T_", as ROS 2's rmw names it
  std::string ros_name;  // "pkg/msg/T"
  // Makes the generated PubSubType; the runtime wraps it (make_safe_type) before registering.
  std::function<std::unique_ptr<eprosima::fastdds::dds::TopicDataType>()> make;
};

using PubSubTypeFactory = std::unique_ptr<eprosima::fastdds::dds::TopicDataType> (*)();
// The names rmw gives `package/subfolder/name`. Defined in the runtime, where TopicDataType is
// complete, so that a user's translation unit needs no Fast DDS header.
TypeInfo make_type_info(const char* package, const char* subfolder, const char* name,
                        PubSubTypeFactory make);

template <class T>
const TypeInfo& type_info() {
  static const TypeInfo info = make_type_info(MessageTraits<T>::package, MessageTraits<T>::subfolder,
                                              MessageTraits<T>::name, &MessageTraits<T>::make_pubsub_type);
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
