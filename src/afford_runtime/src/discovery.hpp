// Private: publishes this participant's nodes on `ros_discovery_info`
// (rmw_dds_common/msg/ParticipantEntitiesInfo) and reads the other participants' into the Graph,
// as rmw_fastrtps's init_rmw_context_impl.cpp does; `ros2 node list` needs it.
#pragma once

#include <memory>
#include <mutex>
#include <vector>

namespace afford::runtime {

class Context;
class Node;
class PublisherBase;
class SubscriptionBase;

class DiscoveryAnnouncer {
 public:
  explicit DiscoveryAnnouncer(std::shared_ptr<Context> ctx);
  ~DiscoveryAnnouncer();
  void add(const Node* node);
  void remove(const Node* node);
  // Publishes the current nodes and their reader/writer GIDs (transient local, keep last 1).
  void publish();

 private:
  std::shared_ptr<Context> ctx_;
  std::mutex mutex_;
  std::vector<const Node*> nodes_;
  std::shared_ptr<PublisherBase> pub_;
  std::shared_ptr<SubscriptionBase> sub_;
};

}  // namespace afford::runtime
