// What a bag holds, independent of its storage (rosbag2's rosbag2_storage::TopicMetadata,
// SerializedBagMessage and MessageDefinition). Messages stay serialized: CDR with its 4-byte
// encapsulation header, exactly as the middleware sent them.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace afford::bag {

struct TopicMetadata {
  std::string name;                        // "/chatter" (ROS name, not the DDS "rt/chatter")
  std::string type;                        // "std_msgs/msg/String"
  std::string serialization_format = "cdr";
  std::string offered_qos_profiles;        // YAML text, rosbag2's layout (see qos_profiles.hpp)
  std::string type_description_hash;       // "RIHS01_<sha256>" or empty
};

struct MessageDefinition {
  std::string topic_type;                  // "std_msgs/msg/String"
  std::string encoding;                    // "ros2msg", "ros2idl" or "unknown" (then text is empty)
  std::string text;                        // the concatenated definition (ros2msg: root + "MSG:" sections)
};

struct BagMessage {
  std::string topic;
  std::int64_t recv_timestamp = 0;         // ns; MCAP log_time, sqlite3 messages.timestamp
  std::int64_t send_timestamp = 0;         // ns; MCAP publish_time (= recv in Humble/Iron bags)
  std::vector<std::uint8_t> data;
};

}  // namespace afford::bag
