#include "afford_bag/qos_profiles.hpp"

#include <yaml-cpp/yaml.h>

namespace afford::bag {

namespace {

// rmw/types.h orders, as rosbag2 wrote them before metadata version 9.
std::string enum_text(const YAML::Node& n, const std::vector<const char*>& by_int, const std::string& fallback) {
  if (!n) return fallback;
  try {
    const int i = n.as<int>();
    return i >= 0 && i < static_cast<int>(by_int.size()) && by_int[i][0] ? by_int[i] : "unknown";
  } catch (const YAML::Exception&) {
    return n.as<std::string>();
  }
}

}  // namespace

std::vector<QosProfile> parse_qos_profiles(const std::string& yaml) {
  std::vector<QosProfile> out;
  try {
    const YAML::Node seq = YAML::Load(yaml);
    if (!seq.IsSequence()) return out;
    for (const auto& item : seq) {
      QosProfile q;
      q.history = enum_text(item["history"], {"system_default", "keep_last", "keep_all", "unknown"}, q.history);
      q.depth = item["depth"] ? item["depth"].as<std::uint64_t>() : 0;
      q.reliability = enum_text(item["reliability"], {"system_default", "reliable", "best_effort", "unknown", "best_available"}, q.reliability);
      q.durability = enum_text(item["durability"], {"system_default", "transient_local", "volatile", "unknown", "best_available"}, q.durability);
      q.liveliness = enum_text(item["liveliness"], {"system_default", "automatic", "", "manual_by_topic", "unknown"}, q.liveliness);
      q.avoid_ros_namespace_conventions = item["avoid_ros_namespace_conventions"] && item["avoid_ros_namespace_conventions"].as<bool>();
      out.push_back(q);
    }
  } catch (const YAML::Exception&) {
    out.clear();
  }
  return out;
}

std::string format_qos_profiles(const std::vector<QosProfile>& profiles) {
  YAML::Emitter e;
  e << YAML::BeginSeq;
  auto infinite = [&](const char* key) {
    e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << "sec" << YAML::Value << 9223372036LL
      << YAML::Key << "nsec" << YAML::Value << 854775807LL << YAML::EndMap;
  };
  for (const auto& q : profiles) {
    e << YAML::BeginMap;
    e << YAML::Key << "history" << YAML::Value << q.history;
    e << YAML::Key << "depth" << YAML::Value << q.depth;
    e << YAML::Key << "reliability" << YAML::Value << q.reliability;
    e << YAML::Key << "durability" << YAML::Value << q.durability;
    infinite("deadline");
    infinite("lifespan");
    e << YAML::Key << "liveliness" << YAML::Value << q.liveliness;
    infinite("liveliness_lease_duration");
    e << YAML::Key << "avoid_ros_namespace_conventions" << YAML::Value << q.avoid_ros_namespace_conventions;
    e << YAML::EndMap;
  }
  e << YAML::EndSeq;
  return e.c_str();
}

}  // namespace afford::bag
