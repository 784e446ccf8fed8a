// What the `afford topic|service|param|node|lifecycle|component` verbs do, as functions over a
// live graph: the CLI verbs only parse arguments and print. A Session is one Context (one
// participant) with a hidden node; the functions return plain data or throw std::runtime_error
// with a message for the user.
#pragma once

#include <chrono>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <stdexcept>

#include "afford_runtime/graph.hpp"
#include "afford_runtime/node.hpp"
#include "afford_runtime/parameter.hpp"

namespace afford::introspection {

using runtime::EndpointInfo;
using runtime::NodeInfo;
using runtime::Parameter;
using runtime::ParameterValue;
using runtime::SetParametersResult;

struct Session {
  std::shared_ptr<runtime::Context> ctx;
  std::shared_ptr<runtime::Node> node;
};
// A context and a node named "_afford_cli_<pid>" (no parameter services), after waiting
// `discovery` for the graph to fill in (ROS_DOMAIN_ID, FASTRTPS_DEFAULT_PROFILES_FILE honoured).
// 0: no wait (a verb that only calls a named service waits for that service instead).
Session open_session(std::chrono::milliseconds discovery = std::chrono::milliseconds(1500));

// "/name" for "name": node and container names on the command line are absolute.
std::string absolute_name(const std::string& name);

// call() found no server for the service within its discovery wait.
struct ServiceNotFound : std::runtime_error {
  using std::runtime_error::runtime_error;
};

// A typed call of service `service` (an absolute name): waits up to `discovery` for a server
// (else ServiceNotFound, "no service <name>"), then up to `timeout` for the reply (else
// std::runtime_error, "no reply from <name> within <t> s").
template <class Srv>
typename Srv::Response call(Session& s, const std::string& service, const typename Srv::Request& request,
                            std::chrono::milliseconds discovery, std::chrono::milliseconds timeout) {
  auto client = s.node->template create_client<Srv>(service);
  if (!client->wait_for_service(discovery)) throw ServiceNotFound("no service " + service);
  auto reply = client->call(request, timeout);
  if (!reply) {
    throw std::runtime_error("no reply from " + service + " within " +
                             std::to_string(std::chrono::duration_cast<std::chrono::seconds>(timeout).count()) + " s");
  }
  return *reply;
}

struct TopicSummary {
  std::string name;
  std::vector<std::string> types;
  size_t publishers = 0, subscribers = 0;
  std::vector<EndpointInfo> endpoints;
};
std::vector<TopicSummary> topics(Session& s);
// Throws when the topic is not in the graph.
TopicSummary topic(Session& s, const std::string& name);
std::map<std::string, std::vector<std::string>> services(Session& s);
std::vector<NodeInfo> nodes(Session& s);

struct NodeDetails {
  std::string name;
  std::vector<std::pair<std::string, std::string>> publishers, subscribers, services;  // name, type
};
NodeDetails node_info(Session& s, const std::string& fq_node);

// Subscribes to `name` with whatever type its publishers use, without knowing the type at
// compile time: `on_sample` gets the CDR bytes (with the 4-byte encapsulation header).
class RawSubscription {
 public:
  RawSubscription(Session& s, const std::string& name,
                  std::function<void(const std::vector<uint8_t>&)> on_sample);
  ~RawSubscription();
  const std::string& type() const { return ros_type_; }

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::string ros_type_;
};

// Any type of the interface packages, generically: the type's IDL (installed as
// share/<pkg>/<msg|srv>/<Name>.idl; AFFORD_IDL_PATH adds folders laid out <pkg>/msg/<Name>.idl)
// drives a CDR codec (idl_codec.hpp), so no type needs code of its own.

// The sample as ROS 2-style YAML; a size and hex dump, with the reason, when the type's IDL
// cannot be found or the bytes do not fit it.
std::string format_sample(const std::string& ros_type, const std::vector<uint8_t>& cdr);

// The CDR bytes of `yaml` ("{data: hello}"; absent fields are zero) as `ros_type`; throws
// std::runtime_error naming the field and the problem.
std::vector<uint8_t> encode_message(const std::string& ros_type, const std::string& yaml);

// Publishes `yaml` as `ros_type` (e.g. geometry_msgs/msg/Pose) `times` times at `rate_hz`, after
// waiting up to 2 s for a subscriber. Returns how many were sent.
int publish(Session& s, const std::string& name, const std::string& ros_type,
            const std::string& yaml, int times, double rate_hz);

// Calls service `name` of type `srv_type` (e.g. rcl_interfaces/srv/GetParameters) with the
// request `yaml`; returns the reply as YAML or throws (no server, no reply, bad request).
std::string call_service(Session& s, const std::string& name, const std::string& srv_type,
                         const std::string& yaml, std::chrono::milliseconds timeout);
// call_service for std_srvs/srv/Trigger (kept for existing callers).
std::string call_trigger(Session& s, const std::string& name, std::chrono::milliseconds timeout);

// Parameters of a remote node through its rcl_interfaces services.
std::vector<std::string> list_parameters(Session& s, const std::string& fq_node);
std::map<std::string, ParameterValue> get_parameters(Session& s, const std::string& fq_node,
                                                     const std::vector<std::string>& names);
SetParametersResult set_parameter(Session& s, const std::string& fq_node, const Parameter& p);
// ROS 2's `ros2 param dump` YAML: "<node>:\n  ros__parameters:\n    name: value".
std::string dump_parameters(Session& s, const std::string& fq_node);

}  // namespace afford::introspection
