#include "afford_runtime/tools.hpp"

#include <unistd.h>
#include <yaml-cpp/yaml.h>

#include <cstdio>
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
#include <std_msgs/msg/Bool.h>
#include <std_msgs/msg/BoolPubSubTypes.h>
#include <std_msgs/msg/Header.h>
#include <std_msgs/msg/HeaderPubSubTypes.h>
#include <std_msgs/msg/String.h>
#include <std_msgs/msg/StringPubSubTypes.h>
#include <std_srvs/srv/Trigger.h>
#include <std_srvs/srv/TriggerPubSubTypes.h>

#include "afford_runtime/node.hpp"
#include "afford_runtime/ros_types.hpp"

AFFORD_RUNTIME_MESSAGE(std_msgs, msg, String)
AFFORD_RUNTIME_MESSAGE(std_msgs, msg, Bool)
AFFORD_RUNTIME_SERVICE(std_srvs, Trigger)

namespace afford::runtime::tools {
namespace dds = eprosima::fastdds::dds;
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
  // Services are matched by name: rmw_fastrtps's nodes do not list service endpoints per node
  // in every distribution, and ours do not yet either.
  for (const auto& [name, types] : s.ctx->graph().service_names_and_types()) {
    if (name.rfind(fq_node + "/", 0) == 0) d.services.emplace_back(name, types.empty() ? "" : types[0]);
  }
  return d;
}

// --- raw subscription ---------------------------------------------------------------------

namespace {

class RawType : public dds::TopicDataType {
 public:
  explicit RawType(const std::string& name) {
    setName(name.c_str());
    m_typeSize = 64 * 1024;
    m_isGetKeyDefined = false;
    auto_fill_type_information(false);
    auto_fill_type_object(false);
  }
  bool serialize(void*, eprosima::fastrtps::rtps::SerializedPayload_t*) override { return false; }
  bool deserialize(eprosima::fastrtps::rtps::SerializedPayload_t* p, void* data) override {
    auto& out = *static_cast<std::vector<uint8_t>*>(data);
    out.assign(p->data, p->data + p->length);
    return true;
  }
  std::function<uint32_t()> getSerializedSizeProvider(void*) override {
    return [] { return 0u; };
  }
  void* createData() override { return new std::vector<uint8_t>(); }
  void deleteData(void* d) override { delete static_cast<std::vector<uint8_t>*>(d); }
  bool getKey(void*, eprosima::fastrtps::rtps::InstanceHandle_t*, bool) override { return false; }
};

}  // namespace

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

template <class T, class PubSub>
bool decode(const std::vector<uint8_t>& cdr, T& out) {
  eprosima::fastrtps::rtps::SerializedPayload_t p(static_cast<uint32_t>(cdr.size()));
  std::copy(cdr.begin(), cdr.end(), p.data);
  p.length = static_cast<uint32_t>(cdr.size());
  PubSub ps;
  try {
    return ps.deserialize(&p, &out);
  } catch (const std::exception&) {
    return false;
  }
}

std::string quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

}  // namespace

std::string format_sample(const std::string& ros_type, const std::vector<uint8_t>& cdr) {
  std::ostringstream os;
  if (ros_type == "std_msgs/msg/String") {
    std_msgs::msg::String m;
    if (decode<std_msgs::msg::String, std_msgs::msg::StringPubSubType>(cdr, m)) {
      os << "data: " << quote(m.data()) << "\n";
      return os.str();
    }
  } else if (ros_type == "std_msgs/msg/Bool") {
    std_msgs::msg::Bool m;
    if (decode<std_msgs::msg::Bool, std_msgs::msg::BoolPubSubType>(cdr, m)) {
      os << "data: " << (m.data() ? "true" : "false") << "\n";
      return os.str();
    }
  } else if (ros_type == "std_msgs/msg/Header") {
    std_msgs::msg::Header m;
    if (decode<std_msgs::msg::Header, std_msgs::msg::HeaderPubSubType>(cdr, m)) {
      os << "stamp:\n  sec: " << m.stamp().sec() << "\n  nanosec: " << m.stamp().nanosec()
         << "\nframe_id: " << quote(m.frame_id()) << "\n";
      return os.str();
    }
  }
  os << "# " << ros_type << ": " << cdr.size() << " bytes of CDR (no pretty printer for this type)\n";
  char b[4];
  for (size_t i = 0; i < cdr.size() && i < 64; ++i) {
    std::snprintf(b, sizeof b, "%02x", cdr[i]);
    os << b << ((i % 16 == 15) ? "\n" : " ");
  }
  if (cdr.size() > 64) os << "...";
  os << "\n";
  return os.str();
}

int publish(Session& s, const std::string& name, const std::string& ros_type,
            const std::string& yaml, int times, double rate_hz) {
  YAML::Node doc;
  try {
    doc = YAML::Load(yaml.empty() ? "{}" : yaml);
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("message '" + yaml + "' is not YAML: " + e.what());
  }
  if (!doc.IsMap() && !doc.IsNull()) throw std::runtime_error("message '" + yaml + "' must be a map like {data: ...}");
  auto wait_and_send = [&](auto pub, auto msg) {
    const auto until = std::chrono::steady_clock::now() + 2s;
    while (pub->subscription_count() == 0 && std::chrono::steady_clock::now() < until) {
      std::this_thread::sleep_for(20ms);
    }
    int sent = 0;
    for (int i = 0; times <= 0 || i < times; ++i) {
      if (!s.ctx->ok()) break;
      sent += pub->publish(msg) ? 1 : 0;
      if (times > 0 && i + 1 == times) break;
      std::this_thread::sleep_for(std::chrono::duration<double>(1.0 / (rate_hz > 0 ? rate_hz : 1.0)));
    }
    return sent;
  };
  try {
    if (ros_type == "std_msgs/msg/String") {
      std_msgs::msg::String m;
      if (doc["data"]) m.data(doc["data"].as<std::string>());
      return wait_and_send(s.node->create_publisher<std_msgs::msg::String>(name, QoS()), m);
    }
    if (ros_type == "std_msgs/msg/Bool") {
      std_msgs::msg::Bool m;
      if (doc["data"]) m.data(doc["data"].as<bool>());
      return wait_and_send(s.node->create_publisher<std_msgs::msg::Bool>(name, QoS()), m);
    }
  } catch (const YAML::Exception& e) {
    throw std::runtime_error("message '" + yaml + "' does not fit " + ros_type + ": " + e.what());
  }
  throw std::runtime_error("publishing " + ros_type +
                           " is not supported (supported: std_msgs/msg/String, std_msgs/msg/Bool)");
}

std::string call_trigger(Session& s, const std::string& name, std::chrono::milliseconds timeout) {
  auto client = s.node->create_client<std_srvs::srv::Trigger>(name);
  if (!client->wait_for_service(timeout)) {
    throw std::runtime_error("service '" + client->service_name() + "' is not available");
  }
  auto r = client->call(std_srvs::srv::Trigger::Request(), timeout);
  if (!r) throw std::runtime_error("no reply from '" + client->service_name() + "' within the timeout");
  return std::string("success: ") + (r->success() ? "true" : "false") + "\nmessage: " +
         quote(r->message()) + "\n";
}

namespace {

template <class Srv>
typename Srv::Response call(Session& s, const std::string& fq_node, const std::string& srv,
                            const typename Srv::Request& req) {
  auto client = s.node->create_client<Srv>(fq_node + "/" + srv);
  if (!client->wait_for_service(2s)) {
    throw std::runtime_error("node '" + fq_node + "' offers no " + srv + " service (is it running?)");
  }
  auto r = client->call(req, 2s);
  if (!r) throw std::runtime_error("no reply from " + fq_node + "/" + srv);
  return *r;
}

}  // namespace

std::vector<std::string> list_parameters(Session& s, const std::string& fq_node) {
  return call<rcl_interfaces::srv::ListParameters>(s, fq_node, "list_parameters", {}).result().names();
}

std::map<std::string, ParameterValue> get_parameters(Session& s, const std::string& fq_node,
                                                     const std::vector<std::string>& names) {
  rcl_interfaces::srv::GetParameters::Request req;
  req.names(names);
  auto resp = call<rcl_interfaces::srv::GetParameters>(s, fq_node, "get_parameters", req);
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
  auto resp = call<rcl_interfaces::srv::SetParameters>(s, fq_node, "set_parameters", req);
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

}  // namespace afford::runtime::tools
