#include "afford_runtime/graph.hpp"

#include <algorithm>
#include <set>

namespace afford::runtime {

std::string NodeInfo::fully_qualified_name() const {
  return name_space == "/" || name_space.empty() ? "/" + name : name_space + "/" + name;
}

namespace {
bool ends_with(const std::string& s, const std::string& suffix) {
  return s.size() >= suffix.size() && s.compare(s.size() - suffix.size(), suffix.size(), suffix) == 0;
}
}  // namespace

std::string ros_name_from_dds(const std::string& t) {
  if (t.rfind("rt/", 0) == 0) return t.substr(2);
  if (t.rfind("rq/", 0) == 0 && ends_with(t, "Request")) return t.substr(2, t.size() - 2 - 7);
  if (t.rfind("rr/", 0) == 0 && ends_with(t, "Reply")) return t.substr(2, t.size() - 2 - 5);
  return t;
}

std::string ros_type_from_dds(const std::string& t) {
  const auto d = t.find("::dds_::");
  if (d == std::string::npos || t.empty() || t.back() != '_') return t;
  std::string out = t.substr(0, d) + "/" + t.substr(d + 8, t.size() - d - 9);
  size_t p;
  while ((p = out.find("::")) != std::string::npos) out.replace(p, 2, "/");
  return out;
}

void Graph::attach_nodes(EndpointInfo& e) const {
  for (const auto& [pgid, nodes] : nodes_) {
    (void)pgid;
    for (const auto& n : nodes) {
      const auto& list = e.is_writer ? n.writer_gids : n.reader_gids;
      if (std::find(list.begin(), list.end(), e.gid) != list.end()) {
        e.node_namespace = n.name_space;
        e.node_name = n.name;
        return;
      }
    }
  }
}

void Graph::add_endpoint(EndpointInfo e) {
  std::lock_guard<std::mutex> lock(mutex_);
  attach_nodes(e);
  endpoints_[e.gid] = std::move(e);
  ++version_;
}

void Graph::remove_endpoint(const std::string& gid) {
  std::lock_guard<std::mutex> lock(mutex_);
  endpoints_.erase(gid);
  ++version_;
}

void Graph::remove_participant(const std::string& pgid) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = endpoints_.begin(); it != endpoints_.end();) {
    it = it->second.participant_gid == pgid ? endpoints_.erase(it) : std::next(it);
  }
  nodes_.erase(pgid);
  ++version_;
}

void Graph::set_participant_nodes(const std::string& pgid, std::vector<NodeInfo> nodes) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& n : nodes) n.participant_gid = pgid;
  nodes_[pgid] = std::move(nodes);
  for (auto& [gid, e] : endpoints_) {
    (void)gid;
    e.node_name.clear();
    e.node_namespace.clear();
    attach_nodes(e);
  }
  ++version_;
}

std::vector<EndpointInfo> Graph::endpoints() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EndpointInfo> out;
  for (const auto& [gid, e] : endpoints_) out.push_back(e);
  return out;
}

std::vector<EndpointInfo> Graph::endpoints_of(const std::string& dds_topic) const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<EndpointInfo> out;
  for (const auto& [gid, e] : endpoints_) {
    if (e.dds_topic == dds_topic) out.push_back(e);
  }
  return out;
}

std::map<std::string, std::vector<std::string>> Graph::topic_names_and_types() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::set<std::string>> acc;
  for (const auto& [gid, e] : endpoints_) {
    if (e.dds_topic.rfind("rt/", 0) == 0) acc[ros_name_from_dds(e.dds_topic)].insert(ros_type_from_dds(e.dds_type));
  }
  std::map<std::string, std::vector<std::string>> out;
  for (auto& [k, v] : acc) out[k] = {v.begin(), v.end()};
  return out;
}

std::map<std::string, std::vector<std::string>> Graph::service_names_and_types() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::map<std::string, std::set<std::string>> acc;
  for (const auto& [gid, e] : endpoints_) {
    if (e.dds_topic.rfind("rq/", 0) != 0) continue;
    std::string type = ros_type_from_dds(e.dds_type);  // "pkg/srv/T_Request"
    if (ends_with(type, "_Request")) type.resize(type.size() - 8);
    acc[ros_name_from_dds(e.dds_topic)].insert(type);
  }
  std::map<std::string, std::vector<std::string>> out;
  for (auto& [k, v] : acc) out[k] = {v.begin(), v.end()};
  return out;
}

std::vector<NodeInfo> Graph::nodes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<NodeInfo> out;
  for (const auto& [pgid, nodes] : nodes_) out.insert(out.end(), nodes.begin(), nodes.end());
  std::sort(out.begin(), out.end(), [](const NodeInfo& a, const NodeInfo& b) {
    return a.fully_qualified_name() < b.fully_qualified_name();
  });
  return out;
}

size_t Graph::count(const std::string& dds_topic, bool writers) const {
  std::lock_guard<std::mutex> lock(mutex_);
  size_t n = 0;
  for (const auto& [gid, e] : endpoints_) n += e.dds_topic == dds_topic && e.is_writer == writers;
  return n;
}

uint64_t Graph::version() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return version_;
}

}  // namespace afford::runtime
