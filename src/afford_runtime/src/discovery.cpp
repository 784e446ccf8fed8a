#include "discovery.hpp"

#include <algorithm>
#include <cstdio>

#include <fastdds/dds/domain/DomainParticipant.hpp>

#include "afford_runtime/graph.hpp"
#include "afford_runtime/node.hpp"
#include "afford_runtime/ros_types.hpp"
#include "dds_util.hpp"

namespace afford::runtime {

using rmw_dds_common::msg::ParticipantEntitiesInfo;

namespace {

QoS discovery_qos(bool writer) {
  QoS q(1);
  if (!writer) q.keep_all();
  q.reliable().transient_local();
  q.avoid_ros_namespace_conventions = true;
  return q;
}

rmw_dds_common::msg::Gid to_gid(const std::string& hex) {
  rmw_dds_common::msg::Gid g{};
  for (size_t i = 0; i < 16 && 2 * i + 1 < hex.size(); ++i) {
    unsigned v = 0;
    std::sscanf(hex.c_str() + 2 * i, "%2x", &v);
    g.data()[i] = static_cast<uint8_t>(v);
  }
  return g;
}

std::string from_gid(const rmw_dds_common::msg::Gid& g) {
  std::string out;
  char b[3];
  for (size_t i = 0; i < 16; ++i) {
    std::snprintf(b, sizeof b, "%02x", g.data()[i]);
    out += b;
  }
  return out;
}

}  // namespace

DiscoveryAnnouncer::DiscoveryAnnouncer(std::shared_ptr<Context> ctx) : ctx_(std::move(ctx)) {
  pub_ = std::make_shared<Publisher<ParticipantEntitiesInfo>>(ctx_, "ros_discovery_info",
                                                              discovery_qos(true));
  SubscriptionOptions so;
  so.on_listener_thread = true;
  Graph* graph = &ctx_->graph();
  auto sub = std::make_shared<Subscription<ParticipantEntitiesInfo>>(
      ctx_, "ros_discovery_info", discovery_qos(false),
      [graph](const ParticipantEntitiesInfo& m, const MessageInfo&) {
        std::vector<NodeInfo> nodes;
        for (const auto& n : m.node_entities_info_seq()) {
          NodeInfo ni;
          ni.name_space = n.node_namespace().to_string();
          ni.name = n.node_name().to_string();
          for (const auto& g : n.reader_gid_seq()) ni.reader_gids.push_back(from_gid(g));
          for (const auto& g : n.writer_gid_seq()) ni.writer_gids.push_back(from_gid(g));
          nodes.push_back(std::move(ni));
        }
        graph->set_participant_nodes(from_gid(m.gid()), std::move(nodes));
      },
      so, std::make_shared<CallbackGroup>(CallbackGroup::Type::Reentrant));
  sub->attach();
  sub_ = sub;
}

DiscoveryAnnouncer::~DiscoveryAnnouncer() = default;

void DiscoveryAnnouncer::add(const Node* node) {
  std::lock_guard<std::mutex> lock(mutex_);
  nodes_.push_back(node);
}

void DiscoveryAnnouncer::remove(const Node* node) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    nodes_.erase(std::remove(nodes_.begin(), nodes_.end(), node), nodes_.end());
  }
  publish();
}

void DiscoveryAnnouncer::publish() {
  ParticipantEntitiesInfo m;
  m.gid(to_gid(detail::gid_string(ctx_->participant()->guid())));
  {
    std::lock_guard<std::mutex> lock(mutex_);
    for (const Node* n : nodes_) {
      rmw_dds_common::msg::NodeEntitiesInfo e;
      e.node_namespace(n->get_namespace());
      e.node_name(n->get_name());
      for (const auto& g : n->reader_gids()) e.reader_gid_seq().push_back(to_gid(g));
      for (const auto& g : n->writer_gids()) e.writer_gid_seq().push_back(to_gid(g));
      m.node_entities_info_seq().push_back(std::move(e));
    }
  }
  static_cast<Publisher<ParticipantEntitiesInfo>*>(pub_.get())->publish(m);
}

std::shared_ptr<DiscoveryAnnouncer> Context::announcer() {
  std::lock_guard<std::mutex> lock(announcer_mutex_);
  auto a = announcer_.lock();
  if (!a) {
    a = std::make_shared<DiscoveryAnnouncer>(shared_from_this());
    announcer_ = a;
  }
  return a;
}

}  // namespace afford::runtime
