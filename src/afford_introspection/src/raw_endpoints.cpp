#include "afford_introspection/raw_endpoints.hpp"

#include <functional>
#include <map>
#include <set>
#include <sstream>

#include "afford_runtime/publisher.hpp"
#include "afford_runtime/subscription.hpp"
#include "idl_codec.hpp"
#include "raw_type.hpp"

namespace afford::introspection {

using namespace afford::runtime;

namespace {

class RawSubscriptionBase final : public SubscriptionBase {
 public:
  RawSubscriptionBase(std::shared_ptr<Context> ctx, const std::string& topic, const TypeInfo& type, const QoS& qos,
                      std::function<void(RawSample&&)> cb)
      : SubscriptionBase(std::move(ctx), topic, type, qos, listener_options(), nullptr), cb_(std::move(cb)) {}
  ~RawSubscriptionBase() override { detach(); }
  std::shared_ptr<void> create_message() const override { return std::make_shared<std::vector<std::uint8_t>>(); }
  void dispatch(const std::shared_ptr<void>& message, const MessageInfo& info) override {
    RawSample s;
    s.cdr = std::move(*std::static_pointer_cast<std::vector<std::uint8_t>>(message));
    s.source_timestamp_ns = info.source_timestamp_ns;
    s.received_timestamp_ns = info.received_timestamp_ns;
    cb_(std::move(s));
  }

 private:
  static SubscriptionOptions listener_options() {
    SubscriptionOptions o;
    o.on_listener_thread = true;
    return o;
  }
  std::function<void(RawSample&&)> cb_;
};

class RawPublisherBase final : public PublisherBase {
 public:
  using PublisherBase::PublisherBase;
  bool publish(std::vector<std::uint8_t>& cdr) { return write_raw(&cdr); }
};

}  // namespace

struct RawReader::Impl {
  std::unique_ptr<RawSubscriptionBase> sub;
};

RawReader::RawReader(Session& s, const std::string& topic, const std::string& ros_type, const QoS& qos,
                     std::function<void(RawSample&&)> on_sample)
    : impl_(std::make_unique<Impl>()) {
  const TypeInfo t = raw_type_info(ros_type);
  register_raw(s, t);
  impl_->sub = std::make_unique<RawSubscriptionBase>(s.ctx, s.node->resolve_name(topic), t, qos, std::move(on_sample));
  impl_->sub->attach();
}

RawReader::~RawReader() = default;
std::size_t RawReader::publisher_count() const { return impl_->sub->publisher_count(); }

struct RawWriter::Impl {
  std::unique_ptr<RawPublisherBase> pub;
};

RawWriter::RawWriter(Session& s, const std::string& topic, const std::string& ros_type, const QoS& qos,
                     std::uint32_t max_sample_size)
    : impl_(std::make_unique<Impl>()) {
  const TypeInfo t = raw_type_info(ros_type, max_sample_size);
  register_raw(s, t);
  impl_->pub = std::make_unique<RawPublisherBase>(s.ctx, s.node->resolve_name(topic), t, qos, PublisherOptions{});
}

RawWriter::~RawWriter() = default;
bool RawWriter::write(std::vector<std::uint8_t>& cdr) { return impl_->pub->publish(cdr); }
std::size_t RawWriter::subscription_count() const { return impl_->pub->subscription_count(); }
bool RawWriter::wait_for_all_acked(std::chrono::nanoseconds timeout) const {
  return impl_->pub->wait_for_all_acked(timeout);
}

namespace {

std::string msg_primitive(idl::Kind k) {
  switch (k) {
    case idl::Kind::Bool: return "bool";
    case idl::Kind::Octet: return "byte";
    case idl::Kind::Char: return "char";
    case idl::Kind::Int8: return "int8";
    case idl::Kind::UInt8: return "uint8";
    case idl::Kind::Int16: return "int16";
    case idl::Kind::UInt16: return "uint16";
    case idl::Kind::Int32: return "int32";
    case idl::Kind::UInt32: return "uint32";
    case idl::Kind::Int64: return "int64";
    case idl::Kind::UInt64: return "uint64";
    case idl::Kind::Float: return "float32";
    case idl::Kind::Double: return "float64";
    case idl::Kind::String: return "string";
    case idl::Kind::Struct: break;
  }
  return "";
}

// "pkg::msg::T" -> "pkg/T", the spelling of a field's type in a .msg file.
std::string msg_reference(const std::string& scoped) {
  const auto first = scoped.find("::"), last = scoped.rfind("::");
  return scoped.substr(0, first) + "/" + scoped.substr(last + 2);
}

// "pkg::msg::T" -> "pkg/msg/T"
std::string ros_name(const std::string& scoped) {
  std::string out = scoped;
  for (std::size_t p; (p = out.find("::")) != std::string::npos;) out.replace(p, 2, "/");
  return out;
}

std::string msg_text(const idl::Struct& s) {
  std::ostringstream os;
  for (const auto& f : s.fields) {
    os << (f.kind == idl::Kind::Struct ? msg_reference(f.struct_name) : msg_primitive(f.kind));
    if (f.kind == idl::Kind::String && f.string_bound > 0) os << "<=" << f.string_bound;
    if (f.shape == idl::Field::Shape::Array) os << "[" << f.length << "]";
    if (f.shape == idl::Field::Shape::Sequence) os << (f.length > 0 ? "[<=" + std::to_string(f.length) + "]" : "[]");
    os << " " << f.name << "\n";
  }
  return os.str();
}

void append_dependencies(idl::Registry& reg, const idl::Struct& s, std::set<std::string>& done, std::ostringstream& os) {
  std::set<std::string> nested;  // sorted, as rosbag2's std::set
  for (const auto& f : s.fields)
    if (f.kind == idl::Kind::Struct) nested.insert(f.struct_name);
  for (const auto& scoped : nested) {
    if (!done.insert(scoped).second) continue;
    const idl::Struct& dep = reg.get(ros_name(scoped));
    os << "\n" << std::string(80, '=') << "\nMSG: " << msg_reference(scoped) << "\n" << msg_text(dep);
    append_dependencies(reg, dep, done, os);
  }
}

}  // namespace

std::string ros2msg_definition(const std::string& ros_type) {
  auto& reg = idl::Registry::from_environment();
  const idl::Struct& root = reg.get(ros_type);
  std::ostringstream os;
  os << msg_text(root);
  std::set<std::string> done{root.name};
  append_dependencies(reg, root, done, os);
  return os.str();
}

}  // namespace afford::introspection
