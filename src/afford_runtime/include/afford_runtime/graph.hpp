// What this participant knows about the ROS graph: endpoints discovered through DDS (topic, type,
// GUID, QoS) and the nodes that participants announce on `ros_discovery_info`.
#pragma once

#include <cstdint>
#include <map>
#include <mutex>
#include <string>
#include <vector>

#include "afford_runtime/qos.hpp"

namespace afford::runtime {

struct EndpointInfo {
  std::string dds_topic;       // "rt/chatter"
  std::string dds_type;        // "std_msgs::msg::dds_::String_"
  std::string gid;             // GUID as 32 hex digits (prefix + entity id)
  std::string participant_gid;  // GUID prefix + participant entity id, 32 hex digits
  bool is_writer = false;
  bool local = false;
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  // Filled from ros_discovery_info when the owning node is known.
  std::string node_namespace;
  std::string node_name;
};

struct NodeInfo {
  std::string name_space;
  std::string name;
  std::string participant_gid;
  std::vector<std::string> reader_gids;
  std::vector<std::string> writer_gids;
  std::string fully_qualified_name() const;
};

// "rt/a/b" -> "/a/b"; "rq/a/bRequest" and "rr/a/bReply" -> "/a/b"; others returned unchanged.
std::string ros_name_from_dds(const std::string& dds_topic);
// "pkg::msg::dds_::T_" -> "pkg/msg/T"; others returned unchanged.
std::string ros_type_from_dds(const std::string& dds_type);

class Graph {
 public:
  void add_endpoint(EndpointInfo e);
  void remove_endpoint(const std::string& gid);
  void remove_participant(const std::string& participant_gid);
  // Replaces the nodes announced by one participant (ros_discovery_info).
  void set_participant_nodes(const std::string& participant_gid, std::vector<NodeInfo> nodes);

  std::vector<EndpointInfo> endpoints() const;
  std::vector<EndpointInfo> endpoints_of(const std::string& dds_topic) const;
  // ROS topic name -> ROS type names, for "rt/" topics only (services excluded).
  std::map<std::string, std::vector<std::string>> topic_names_and_types() const;
  // ROS service name -> ROS service type ("pkg/srv/T"), from "rq/" request topics.
  std::map<std::string, std::vector<std::string>> service_names_and_types() const;
  std::vector<NodeInfo> nodes() const;
  size_t count(const std::string& dds_topic, bool writers) const;
  // Bumped on every change, so waiters can poll cheaply.
  uint64_t version() const;

 private:
  void attach_nodes(EndpointInfo& e) const;
  mutable std::mutex mutex_;
  std::map<std::string, EndpointInfo> endpoints_;
  std::map<std::string, std::vector<NodeInfo>> nodes_;
  uint64_t version_ = 0;
};

}  // namespace afford::runtime
