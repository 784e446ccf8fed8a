// rclcpp's ParameterService: ~/get_parameters, ~/get_parameter_types, ~/set_parameters,
// ~/set_parameters_atomically, ~/describe_parameters, ~/list_parameters, and the
// /parameter_events publisher (QoS parameter_events) announcing every change.
#include "parameter_services.hpp"

#include <chrono>

#include "afford_runtime/node.hpp"
#include "afford_runtime/ros_types.hpp"

namespace afford::runtime {

namespace rm = rcl_interfaces::msg;
namespace rs = rcl_interfaces::srv;

rm::ParameterValue to_msg(const ParameterValue& v) {
  rm::ParameterValue m;
  m.type(static_cast<uint8_t>(v.type()));
  struct V {
    rm::ParameterValue& m;
    void operator()(std::monostate) const {}
    void operator()(bool b) const { m.bool_value(b); }
    void operator()(int64_t i) const { m.integer_value(i); }
    void operator()(double d) const { m.double_value(d); }
    void operator()(const std::string& s) const { m.string_value(s); }
    void operator()(const std::vector<uint8_t>& a) const { m.byte_array_value(a); }
    void operator()(const std::vector<bool>& a) const { m.bool_array_value(a); }
    void operator()(const std::vector<int64_t>& a) const { m.integer_array_value(a); }
    void operator()(const std::vector<double>& a) const { m.double_array_value(a); }
    void operator()(const std::vector<std::string>& a) const { m.string_array_value(a); }
  };
  std::visit(V{m}, v.storage());
  return m;
}

ParameterValue from_msg(const rm::ParameterValue& m) {
  switch (static_cast<ParameterType>(m.type())) {
    case ParameterType::Bool: return ParameterValue(m.bool_value());
    case ParameterType::Integer: return ParameterValue(static_cast<int64_t>(m.integer_value()));
    case ParameterType::Double: return ParameterValue(m.double_value());
    case ParameterType::String: return ParameterValue(m.string_value());
    case ParameterType::ByteArray: return ParameterValue(m.byte_array_value());
    case ParameterType::BoolArray: return ParameterValue(m.bool_array_value());
    case ParameterType::IntegerArray: return ParameterValue(m.integer_array_value());
    case ParameterType::DoubleArray: return ParameterValue(m.double_array_value());
    case ParameterType::StringArray: return ParameterValue(m.string_array_value());
    default: return ParameterValue();
  }
}

rm::ParameterDescriptor to_msg(const ParameterDescriptor& d) {
  rm::ParameterDescriptor m;
  m.name(d.name);
  m.type(static_cast<uint8_t>(d.type));
  m.description(d.description);
  m.additional_constraints(d.additional_constraints);
  m.read_only(d.read_only);
  m.dynamic_typing(d.dynamic_typing);
  if (d.floating_point_range) {
    rm::FloatingPointRange r;
    r.from_value(d.floating_point_range->from_value);
    r.to_value(d.floating_point_range->to_value);
    r.step(d.floating_point_range->step);
    m.floating_point_range().push_back(r);
  }
  if (d.integer_range) {
    rm::IntegerRange r;
    r.from_value(d.integer_range->from_value);
    r.to_value(d.integer_range->to_value);
    r.step(d.integer_range->step);
    m.integer_range().push_back(r);
  }
  return m;
}

namespace {

std::vector<Parameter> from_msgs(const std::vector<rm::Parameter>& ps) {
  std::vector<Parameter> out;
  for (const auto& p : ps) out.push_back({p.name(), from_msg(p.value())});
  return out;
}

std::vector<rm::Parameter> to_msgs(const std::vector<Parameter>& ps) {
  std::vector<rm::Parameter> out;
  for (const auto& p : ps) {
    rm::Parameter m;
    m.name(p.name);
    m.value(to_msg(p.value));
    out.push_back(m);
  }
  return out;
}

}  // namespace

ParameterServices::ParameterServices(Node& node, bool services, bool events) {
  ParameterStore& store = node.parameters();
  if (events) {
    auto pub = std::make_shared<Publisher<rm::ParameterEvent>>(
        node.context(), "/parameter_events", QoS::parameter_events());
    events_ = pub;
    const std::string fqn = node.get_fully_qualified_name();
    store.set_on_changed([pub, fqn](const std::vector<Parameter>& added,
                                    const std::vector<Parameter>& changed,
                                    const std::vector<Parameter>& deleted) {
      rm::ParameterEvent e;
      const auto ns = std::chrono::duration_cast<std::chrono::nanoseconds>(
                          std::chrono::system_clock::now().time_since_epoch()).count();
      e.stamp().sec(static_cast<int32_t>(ns / 1000000000));
      e.stamp().nanosec(static_cast<uint32_t>(ns % 1000000000));
      e.node(fqn);
      e.new_parameters(to_msgs(added));
      e.changed_parameters(to_msgs(changed));
      e.deleted_parameters(to_msgs(deleted));
      pub->publish(e);
    });
  }
  if (!services) return;
  const QoS qos = QoS::parameters();
  ParameterStore* s = &store;
  services_.push_back(node.create_service<rs::GetParameters>(
      "~/get_parameters",
      [s](const rs::GetParameters::Request& req, rs::GetParameters::Response& resp) {
        for (const auto& n : req.names()) {
          resp.values().push_back(to_msg(s->get_if(n).value_or(ParameterValue())));
        }
      },
      qos));
  services_.push_back(node.create_service<rs::GetParameterTypes>(
      "~/get_parameter_types",
      [s](const rs::GetParameterTypes::Request& req, rs::GetParameterTypes::Response& resp) {
        for (const auto& n : req.names()) {
          resp.types().push_back(static_cast<uint8_t>(s->get_if(n).value_or(ParameterValue()).type()));
        }
      },
      qos));
  services_.push_back(node.create_service<rs::SetParameters>(
      "~/set_parameters",
      [s](const rs::SetParameters::Request& req, rs::SetParameters::Response& resp) {
        for (const auto& r : s->set(from_msgs(req.parameters()))) {
          rm::SetParametersResult m;
          m.successful(r.successful);
          m.reason(r.reason);
          resp.results().push_back(m);
        }
      },
      qos));
  services_.push_back(node.create_service<rs::SetParametersAtomically>(
      "~/set_parameters_atomically",
      [s](const rs::SetParametersAtomically::Request& req,
          rs::SetParametersAtomically::Response& resp) {
        const auto r = s->set_atomically(from_msgs(req.parameters()));
        resp.result().successful(r.successful);
        resp.result().reason(r.reason);
      },
      qos));
  services_.push_back(node.create_service<rs::DescribeParameters>(
      "~/describe_parameters",
      [s](const rs::DescribeParameters::Request& req, rs::DescribeParameters::Response& resp) {
        for (const auto& n : req.names()) {
          ParameterDescriptor d;
          d.name = n;
          if (s->has(n)) d = s->describe(n);
          resp.descriptors().push_back(to_msg(d));
        }
      },
      qos));
  services_.push_back(node.create_service<rs::ListParameters>(
      "~/list_parameters",
      [s](const rs::ListParameters::Request& req, rs::ListParameters::Response& resp) {
        auto names = s->list(req.prefixes(), req.depth());
        std::vector<std::string> prefixes;
        for (const auto& n : names) {
          const auto dot = n.rfind('.');
          if (dot != std::string::npos) {
            const std::string pre = n.substr(0, dot);
            if (std::find(prefixes.begin(), prefixes.end(), pre) == prefixes.end()) prefixes.push_back(pre);
          }
        }
        resp.result().names(names);
        resp.result().prefixes(prefixes);
      },
      qos));
}

ParameterServices::~ParameterServices() = default;

}  // namespace afford::runtime
