// Publishing and subscribing any message type as CDR bytes, with a chosen QoS and the sample's
// timestamps: what the bag recorder and player need (rosbag2's GenericSubscription and
// GenericPublisher). The type is named as ROS 2 names it ("sensor_msgs/msg/Image"); nothing of
// the type is compiled in.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "afford_introspection/tools.hpp"
#include "afford_runtime/qos.hpp"

namespace afford::introspection {

struct RawSample {
  std::vector<std::uint8_t> cdr;   // with the 4-byte encapsulation header
  std::int64_t source_timestamp_ns = 0;
  std::int64_t received_timestamp_ns = 0;
};

class RawReader {
 public:
  // `on_sample` runs on Fast DDS's listener thread: it must be quick (the recorder only queues).
  RawReader(Session& s, const std::string& topic, const std::string& ros_type, const runtime::QoS& qos,
            std::function<void(RawSample&&)> on_sample);
  ~RawReader();
  std::size_t publisher_count() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class RawWriter {
 public:
  // `max_sample_size`: the largest sample that will be written (bytes).
  RawWriter(Session& s, const std::string& topic, const std::string& ros_type, const runtime::QoS& qos,
            std::uint32_t max_sample_size = 64 * 1024);
  ~RawWriter();
  // False when the writer refused the sample (e.g. a reliable history that is full).
  bool write(std::vector<std::uint8_t>& cdr);
  std::size_t subscription_count() const;
  // runtime::PublisherBase::wait_for_all_acked.
  bool wait_for_all_acked(std::chrono::nanoseconds timeout) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The full `ros2msg` definition of `ros_type` as rosbag2 embeds it in MCAP schemas and sqlite3
// `message_definitions` (rosbag2_cpp local_message_definition_source.cpp): the type's fields,
// then each nested type once, depth-first in sorted order, under an 80 '=' line and
// "MSG: pkg/Type" (the name as the field spells it, without "/msg/"). Made from the installed
// IDL, so comments and constants of the original .msg are not in it. Throws std::runtime_error
// when the type's IDL is not found.
std::string ros2msg_definition(const std::string& ros_type);

}  // namespace afford::introspection
