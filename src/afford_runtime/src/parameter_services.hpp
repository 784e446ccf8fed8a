// Private: a node's rcl_interfaces parameter services and its /parameter_events publisher.
#pragma once

#include <memory>
#include <vector>

namespace afford::runtime {

class Node;
class Waitable;
class PublisherBase;
class DiscoveryAnnouncer;

class ParameterServices {
 public:
  ParameterServices(Node& node, bool services, bool events);
  ~ParameterServices();

 private:
  std::vector<std::shared_ptr<Waitable>> services_;
  std::shared_ptr<PublisherBase> events_;
};

}  // namespace afford::runtime
