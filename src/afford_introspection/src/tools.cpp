#include "afford_introspection/tools.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <condition_variable>
#include <cstdio>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TopicDataType.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "afford_runtime/node.hpp"
#include "afford_runtime/ros_types.hpp"
#include "idl_codec.hpp"
#include "raw_type.hpp"

namespace afford::introspection {
namespace dds = eprosima::fastdds::dds;
// The runtime's types throughout (Context, Node, QoS, TypeInfo, the Publisher and Client bases).
using namespace afford::runtime;
using namespace std::chrono_literals;

Session open_session(std::chrono::milliseconds discovery) {
  Context::Options o;
  auto ctx = Context::create(o);
  NodeOptions no;
  no.start_parameter_services = false;
  no.start_parameter_event_publisher = false;
  auto node = std::make_shared<Node>(ctx, "_afford_cli_" + std::to_string(getpid()), no);
  // Discovery settles when the graph stops changing for a while (or after `discovery`).
  const auto until = std::chrono::steady_clock::now() + discovery;
  uint64_t last = ctx->graph().version();
  auto quiet_since = std::chrono::steady_clock::now();
  while (std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(50ms);
    const uint64_t v = ctx->graph().version();
    bool remote = false;  // settle only counts once something other than ourselves showed up
    for (const auto& e : ctx->graph().endpoints()) remote = remote || !e.local;
    if (!remote) continue;
    if (v != last) {
      last = v;
      quiet_since = std::chrono::steady_clock::now();
    } else if (std::chrono::steady_clock::now() - quiet_since > discovery / 2) {
      break;
    }
  }
  return {ctx, node};
}

std::string absolute_name(const std::string& name) {
  return name.empty() || name[0] != '/' ? "/" + name : name;
}

namespace {
bool is_own(const Session& s, const EndpointInfo& e) {
  return e.local || e.node_name == s.node->get_name();
}
}  // namespace

std::vector<TopicSummary> topics(Session& s) {
  std::map<std::string, TopicSummary> acc;
  for (const auto& e : s.ctx->graph().endpoints()) {
    if (is_own(s, e) || e.dds_topic.rfind("rt/", 0) != 0) continue;
    auto& t = acc[ros_name_from_dds(e.dds_topic)];
    t.name = ros_name_from_dds(e.dds_topic);
    const auto type = ros_type_from_dds(e.dds_type);
    if (std::find(t.types.begin(), t.types.end(), type) == t.types.end()) t.types.push_back(type);
    (e.is_writer ? t.publishers : t.subscribers)++;
    t.endpoints.push_back(e);
  }
  std::vector<TopicSummary> out;
  for (auto& [k, v] : acc) out.push_back(std::move(v));
  return out;
}

TopicSummary topic(Session& s, const std::string& name) {
  const std::string fq = name.empty() || name[0] != '/' ? "/" + name : name;
  // Discovery may still be filling in: look again for a moment before giving up.
  const auto until = std::chrono::steady_clock::now() + 2s;
  do {
    for (auto& t : topics(s)) {
      if (t.name == fq) return t;
    }
    std::this_thread::sleep_for(50ms);
  } while (std::chrono::steady_clock::now() < until);
  throw std::runtime_error("topic '" + fq + "' is not in the graph (no publisher or subscriber found)");
}

std::map<std::string, std::vector<std::string>> services(Session& s) {
  auto all = s.ctx->graph().service_names_and_types();
  for (auto it = all.begin(); it != all.end();) {
    it = it->first.rfind("/" + s.node->get_name() + "/", 0) == 0 ? all.erase(it) : std::next(it);
  }
  return all;
}

std::vector<NodeInfo> nodes(Session& s) {
  std::vector<NodeInfo> out;
  for (auto& n : s.ctx->graph().nodes()) {
    if (n.name != s.node->get_name()) out.push_back(std::move(n));
  }
  return out;
}

NodeDetails node_info(Session& s, const std::string& fq_node) {
  NodeDetails d;
  d.name = fq_node;
  bool found = false;
  for (const auto& n : nodes(s)) found = found || n.fully_qualified_name() == fq_node;
  if (!found) throw std::runtime_error("node '" + fq_node + "' is not in the graph");
  for (const auto& e : s.ctx->graph().endpoints()) {
    if (NodeInfo{e.node_namespace, e.node_name, "", {}, {}}.fully_qualified_name() != fq_node) continue;
    if (e.dds_topic.rfind("rt/", 0) != 0) continue;
    (e.is_writer ? d.publishers : d.subscribers)
        .emplace_back(ros_name_from_dds(e.dds_topic), ros_type_from_dds(e.dds_type));
  }
  // Services are matched by name: a stock ROS 2 node lists its service endpoints in
  // ros_discovery_info (ours do too), but names work for both and for older announcers.
  for (const auto& [name, types] : s.ctx->graph().service_names_and_types()) {
    if (name.rfind(fq_node + "/", 0) == 0) d.services.emplace_back(name, types.empty() ? "" : types[0]);
  }
  return d;
}

// --- raw subscription ---------------------------------------------------------------------

struct RawSubscription::Impl : dds::DataReaderListener {
  std::shared_ptr<Context> ctx;
  dds::Topic* topic = nullptr;
  dds::DataReader* reader = nullptr;
  std::function<void(const std::vector<uint8_t>&)> cb;
  std::string dds_type;
  void on_data_available(dds::DataReader* r) override {
    std::vector<uint8_t> bytes;
    dds::SampleInfo si;
    while (r->take_next_sample(&bytes, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) cb(bytes);
    }
  }
};

RawSubscription::RawSubscription(Session& s, const std::string& name,
                                 std::function<void(const std::vector<uint8_t>&)> on_sample)
    : impl_(std::make_unique<Impl>()) {
  const TopicSummary t = topic(s, name);
  std::string dds_type;
  for (const auto& e : t.endpoints) {
    if (e.is_writer) dds_type = e.dds_type;
  }
  if (dds_type.empty()) throw std::runtime_error("topic '" + t.name + "' has no publisher");
  ros_type_ = ros_type_from_dds(dds_type);
  impl_->dds_type = dds_type;
  impl_->ctx = s.ctx;
  impl_->cb = std::move(on_sample);
  auto* p = s.ctx->participant();
  // Registered under the publishers' type name; our own typed entities never use this context.
  if (auto existing = p->find_type(dds_type); existing.get()) {
    // A typed entity of this session already registered the real type: reading raw bytes
    // through it would be wrong, so refuse rather than misread.
    if (!dynamic_cast<RawType*>(existing.get())) {
      throw std::runtime_error("this session already uses " + ros_type_ + " with its own type");
    }
  } else {
    dds::TypeSupport(new RawType(dds_type)).register_type(p, dds_type);
  }
  const std::string dds_topic = "rt" + t.name;
  impl_->topic = p->create_topic(dds_topic + "", dds_type, dds::TOPIC_QOS_DEFAULT);
  if (!impl_->topic) throw std::runtime_error("cannot open topic '" + t.name + "'");
  dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
  q.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;  // matches reliable and best-effort writers
  q.endpoint().history_memory_policy = eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE;
  impl_->reader = s.ctx->dds_subscriber()->create_datareader(impl_->topic, q, impl_.get());
  if (!impl_->reader) throw std::runtime_error("cannot subscribe to '" + t.name + "'");
}

RawSubscription::~RawSubscription() {
  impl_->reader->set_listener(nullptr);
  impl_->ctx->dds_subscriber()->delete_datareader(impl_->reader);
  impl_->ctx->participant()->delete_topic(impl_->topic);
  // The raw type must not linger: a typed Publisher in this session may need the name next.
  impl_->ctx->participant()->unregister_type(impl_->dds_type);
}

namespace {

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}


// "pkg/<sub>/Name" with the expected sub-folder, else an error naming the argument.
void check_type_name(const std::string& ros_type, const std::string& sub, const std::string& example) {
  const size_t a = ros_type.find('/'), b = ros_type.rfind('/');
  if (a == std::string::npos || a == b || a == 0 || b + 1 == ros_type.size() ||
      ros_type.substr(a + 1, b - a - 1) != sub) {
    throw std::runtime_error("'" + ros_type + "' is not a " + (sub == "msg" ? "message" : "service") +
                             " type name like " + example);
  }
}

YAML::Node parse_yaml(const std::string& yaml, const std::string& what) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml.empty() ? "{}" : yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(what + " '" + yaml + "' is not YAML: " + e.what());
  }
  if (!doc.IsMap() && !doc.IsNull()) {
    throw std::runtime_error(what + " '" + yaml + "' must be a map like \"{field: value}\"");
  }
  return doc;
}

// YAML for one type, with the type named in any error.
std::vector<uint8_t> encode(const std::string& ros_type, const std::string& yaml, const std::string& what) {
  auto& reg = idl::Registry::from_environment();
  const idl::Struct& type = reg.get(ros_type);
  try {
    return idl::from_yaml(reg, type, parse_yaml(yaml, what));
  } catch (const std::runtime_error& e) {
    throw std::runtime_error(what + " '" + yaml + "' does not fit " + ros_type + ": " + e.what());
  }
}

class RawPublisher : public PublisherBase {
 public:
  using PublisherBase::PublisherBase;
  bool publish(std::vector<uint8_t>& cdr) { return write_raw(&cdr); }
};

// A client for any service type: requests and replies are CDR bytes; one call at a time.
class RawClient : public ClientBase {
 public:
  RawClient(std::shared_ptr<Context> ctx, const std::string& name, const TypeInfo& req, const TypeInfo& resp)
      : ClientBase(std::move(ctx), name, req, resp, QoS::services()) {}
  ~RawClient() override { stop(); }

  std::optional<std::vector<uint8_t>> call(std::vector<uint8_t> request, std::chrono::milliseconds timeout) {
    std::unique_lock<std::mutex> lock(pending_mutex_);  // send_raw wants it held (see ClientBase)
    reply_.reset();
    pending_ = send_raw(&request);
    if (pending_ < 0) throw std::runtime_error("cannot send the request to '" + service_name() + "'");
    cv_.wait_for(lock, timeout, [&] { return reply_.has_value(); });
    pending_ = -1;
    return std::move(reply_);
  }

 protected:
  void on_replies() override {
    std::vector<uint8_t> r;
    int64_t seq = 0;
    while (take_reply(&r, &seq)) {
      std::lock_guard<std::mutex> lock(pending_mutex_);
      if (seq == pending_) {
        reply_ = std::move(r);
        cv_.notify_all();
      }
      r.clear();
    }
  }

 private:
  std::condition_variable cv_;
  int64_t pending_ = -1;
  std::optional<std::vector<uint8_t>> reply_;
};

}  // namespace

std::string format_sample(const std::string& ros_type, const std::vector<uint8_t>& cdr) {
  std::string why;
  try {
    auto& reg = idl::Registry::from_environment();
    return idl::to_yaml(reg, reg.get(ros_type), cdr);
  } catch (const std::runtime_error& e) {
    why = e.what();
  }
  std::ostringstream os;
  os << "# " << ros_type << ": " << cdr.size() << " bytes of CDR, not decoded (" << why << ")\n";
  char b[4];
  for (size_t i = 0; i < cdr.size() && i < 64; ++i) {
    std::snprintf(b, sizeof b, "%02x", cdr[i]);
    os << b << ((i % 16 == 15) ? "\n" : " ");
  }
  if (cdr.size() > 64) os << "...";
  os << "\n";
  return os.str();
}

std::vector<uint8_t> encode_message(const std::string& ros_type, const std::string& yaml) {
  return encode(ros_type, yaml, "message");
}

int publish(Session& s, const std::string& name, const std::string& ros_type,
            const std::string& yaml, int times, double rate_hz) {
  check_type_name(ros_type, "msg", "std_msgs/msg/String");
  std::vector<uint8_t> cdr = encode(ros_type, yaml, "message");
  const TypeInfo t = raw_type_info(ros_type);
  register_raw(s, t);
  RawPublisher pub(s.ctx, s.node->resolve_name(name), t, QoS(), {});
  const auto until = std::chrono::steady_clock::now() + 2s;
  while (pub.subscription_count() == 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(20ms);
  }
  int sent = 0;
  for (int i = 0; times <= 0 || i < times; ++i) {
    if (!s.ctx->ok()) break;
    sent += pub.publish(cdr) ? 1 : 0;
    if (times > 0 && i + 1 == times) break;
    std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / (rate_hz > 0 ? rate_hz : 1.0)));
  }
  return sent;
}

std::string call_service(Session& s, const std::string& name, const std::string& srv_type,
                         const std::string& yaml, std::chrono::milliseconds timeout) {
  check_type_name(srv_type, "srv", "std_srvs/srv/Trigger");
  const std::string req_type = srv_type + "_Request", resp_type = srv_type + "_Response";
  std::vector<uint8_t> request = encode(req_type, yaml, "request");
  auto& reg = idl::Registry::from_environment();
  const idl::Struct& resp = reg.get(resp_type);  // before the call: a missing IDL fails fast
  const TypeInfo rq = raw_type_info(req_type), rs = raw_type_info(resp_type);
  register_raw(s, rq);
  register_raw(s, rs);
  RawClient client(s.ctx, s.node->resolve_name(name), rq, rs);
  if (!client.wait_for_service(timeout)) {
    throw std::runtime_error("service '" + client.service_name() + "' is not available");
  }
  auto reply = client.call(std::move(request), timeout);
  if (!reply) throw std::runtime_error("no reply from '" + client.service_name() + "' within the timeout");
  try {
    return idl::to_yaml(reg, resp, *reply);
  } catch (const std::runtime_error& e) {
    throw std::runtime_error("the reply from '" + client.service_name() + "' is not a " + resp_type + ": " + e.what());
  }
}

std::string call_trigger(Session& s, const std::string& name, std::chrono::milliseconds timeout) {
  return call_service(s, name, "std_srvs/srv/Trigger", "", timeout);
}

namespace {

// A parameter service of `fq_node`, named in the error when the node does not offer it.
template <class Srv>
typename Srv::Response call_node(Session& s, const std::string& fq_node, const std::string& srv,
                                 const typename Srv::Request& req) {
  try {
    return call<Srv>(s, fq_node + "/" + srv, req, 2s, 2s);
  } catch (const ServiceNotFound&) {
    throw std::runtime_error("node '" + fq_node + "' offers no " + srv + " service (is it running?)");
  }
}

}  // namespace

std::vector<std::string> list_parameters(Session& s, const std::string& fq_node) {
  return call_node<rcl_interfaces::srv::ListParameters>(s, fq_node, "list_parameters", {}).result().names();
}

std::map<std::string, ParameterValue> get_parameters(Session& s, const std::string& fq_node,
                                                     const std::vector<std::string>& names) {
  rcl_interfaces::srv::GetParameters::Request req;
  req.names(names);
  auto resp = call_node<rcl_interfaces::srv::GetParameters>(s, fq_node, "get_parameters", req);
  std::map<std::string, ParameterValue> out;
  for (size_t i = 0; i < names.size() && i < resp.values().size(); ++i) {
    out[names[i]] = from_msg(resp.values()[i]);
  }
  return out;
}

SetParametersResult set_parameter(Session& s, const std::string& fq_node, const Parameter& p) {
  rcl_interfaces::srv::SetParameters::Request req;
  rcl_interfaces::msg::Parameter m;
  m.name(p.name);
  m.value(to_msg(p.value));
  req.parameters({m});
  auto resp = call_node<rcl_interfaces::srv::SetParameters>(s, fq_node, "set_parameters", req);
  if (resp.results().empty()) throw std::runtime_error("empty reply from " + fq_node + "/set_parameters");
  return {resp.results()[0].successful(), resp.results()[0].reason()};
}

std::string dump_parameters(Session& s, const std::string& fq_node) {
  const auto values = get_parameters(s, fq_node, list_parameters(s, fq_node));
  std::ostringstream os;
  os << fq_node << ":\n  ros__parameters:\n";
  // Dotted names nest, as ros2 param dump writes them.
  std::vector<std::string> open;
  for (const auto& [name, value] : values) {
    std::vector<std::string> parts;
    std::stringstream ss(name);
    for (std::string part; std::getline(ss, part, '.');) parts.push_back(part);
    size_t common = 0;
    while (common < open.size() && common + 1 < parts.size() && open[common] == parts[common]) ++common;
    open.resize(common);
    for (size_t i = common; i + 1 < parts.size(); ++i) {
      os << std::string(4 + 2 * i, ' ') << parts[i] << ":\n";
      open.push_back(parts[i]);
    }
    std::string v = value.to_string();
    if (value.type() == ParameterType::String) v = quote(v);
    os << std::string(4 + 2 * (parts.size() - 1), ' ') << parts.back() << ": " << v << "\n";
  }
  return os.str();
}

}  // namespace afford::introspection
