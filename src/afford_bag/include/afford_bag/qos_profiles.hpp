// The `offered_qos_profiles` text rosbag2 stores per topic (rosbag2_storage/qos.cpp): a YAML
// sequence of maps {history, depth, reliability, durability, deadline{sec,nsec}, lifespan,
// liveliness, liveliness_lease_duration, avoid_ros_namespace_conventions}. Enums are integers in
// rmw/types.h order up to metadata version 8 and strings ("reliable", "transient_local", ...)
// from version 9; both are read. Durations of 9223372036 s 854775807 ns mean infinite.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace afford::bag {

struct QosProfile {
  std::string history = "unknown";        // keep_last, keep_all, system_default, unknown
  std::uint64_t depth = 0;
  std::string reliability = "reliable";   // reliable, best_effort, system_default, best_available
  std::string durability = "volatile";    // volatile, transient_local, system_default, best_available
  std::string liveliness = "automatic";   // automatic, manual_by_topic, system_default
  bool avoid_ros_namespace_conventions = false;
};

// Unknown or malformed text gives an empty list (the player then uses its default QoS).
std::vector<QosProfile> parse_qos_profiles(const std::string& yaml);
// String enums (version 9 layout), infinite deadline/lifespan/lease, as a recorder of offers.
std::string format_qos_profiles(const std::vector<QosProfile>& profiles);

}  // namespace afford::bag
