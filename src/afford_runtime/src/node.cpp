#include "afford_runtime/node.hpp"

#include <algorithm>

#include "discovery.hpp"
#include "parameter_services.hpp"

namespace afford::runtime {

namespace {

// __node:=x and __ns:=/y rules (global or "node:__node:=x") rename the node before anything else.
void apply_name_remaps(const std::vector<RemapRule>& rules, std::string& name, std::string& ns) {
  const std::string original = name;
  for (int pass = 0; pass < 2; ++pass) {
    for (const auto& r : rules) {
      if ((pass == 0) != !r.node.empty()) continue;
      if (!r.node.empty() && r.node != original) continue;
      if (r.from == "__node") name = r.to;
      if (r.from == "__ns") ns = normalize_namespace(r.to);
    }
  }
}

}  // namespace

Node::Node(std::shared_ptr<Context> ctx, const std::string& name, NodeOptions options)
    : ctx_(std::move(ctx)), name_(name) {
  ns_ = normalize_namespace(options.name_space);
  const Arguments local = parse_arguments(options.arguments);
  if (options.use_global_arguments) remaps_ = ctx_->arguments().remaps;
  // Node-local rules are tried first: put them in front.
  remaps_.insert(remaps_.begin(), local.remaps.begin(), local.remaps.end());
  apply_name_remaps(remaps_, name_, ns_);
  validate_node_name(name_);
  std::string logger_name = get_fully_qualified_name().substr(1);
  std::replace(logger_name.begin(), logger_name.end(), '/', '.');  // rclcpp: "ns.node"
  logger_ = Logger(logger_name);

  ParameterOverrides overrides;
  if (options.use_global_arguments) overrides = ctx_->parameter_overrides_for(get_fully_qualified_name());
  for (const auto& f : local.param_files) {
    for (auto& [k, v] : load_parameter_file(f, get_fully_qualified_name())) overrides[k] = v;
  }
  for (auto& [k, v] : local.params) overrides[k] = v;
  for (auto& [k, v] : options.parameter_overrides) overrides[k] = v;
  params_.reset(std::move(overrides), options.allow_undeclared_parameters);

  default_group_ = std::make_shared<CallbackGroup>(CallbackGroup::Type::MutuallyExclusive);
  announcer_ = ctx_->announcer();
  announcer_->add(this);
  param_services_ = std::make_unique<ParameterServices>(*this, options.start_parameter_services,
                                                        options.start_parameter_event_publisher);
  announcer_->publish();
}

Node::~Node() { announcer_->remove(this); }

std::string Node::get_fully_qualified_name() const { return fully_qualified_node_name(ns_, name_); }

std::string Node::resolve_name(const std::string& name) const {
  return apply_remaps(expand_name(name, ns_, name_), remaps_, ns_, name_);
}

std::shared_ptr<Timer> Node::create_wall_timer(std::chrono::nanoseconds period,
                                               std::function<void()> cb,
                                               std::shared_ptr<CallbackGroup> group) {
  auto t = std::make_shared<Timer>(period, std::move(cb), group ? group : default_group_);
  add_waitable(t);
  return t;
}

std::shared_ptr<CallbackGroup> Node::create_callback_group(CallbackGroup::Type type) {
  return std::make_shared<CallbackGroup>(type);
}

ParameterValue Node::declare_parameter(const std::string& name, const ParameterValue& default_value,
                                       const ParameterDescriptor& descriptor) {
  return params_.declare(name, default_value, descriptor);
}

void Node::collect_waitables(std::vector<std::shared_ptr<Waitable>>& out) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = waitables_.begin();
  while (it != waitables_.end()) {
    if (auto w = it->lock()) {
      out.push_back(std::move(w));
      ++it;
    } else {
      it = waitables_.erase(it);
    }
  }
}

void Node::add_waitable(const std::shared_ptr<Waitable>& w) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    waitables_.push_back(w);
  }
  ctx_->wake().notify();
}

std::vector<std::string> Node::reader_gids() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return reader_gids_;
}
std::vector<std::string> Node::writer_gids() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return writer_gids_;
}

void Node::on_entity_created(const std::string& gid, bool writer) {
  if (writer) {
    on_entities_created({}, {gid});
  } else {
    on_entities_created({gid}, {});
  }
}

void Node::on_entities_created(const std::vector<std::string>& readers,
                               const std::vector<std::string>& writers) {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    reader_gids_.insert(reader_gids_.end(), readers.begin(), readers.end());
    writer_gids_.insert(writer_gids_.end(), writers.begin(), writers.end());
  }
  if (announcer_) announcer_->publish();
}

QoS Node::qos_with_overrides(const std::string& fq_topic, const std::string& kind, QoS qos) {
  const std::string base = "qos_overrides." + fq_topic + "." + kind + ".";
  const auto& ov = params_.overrides();
  auto take = [&](const std::string& policy) -> std::optional<ParameterValue> {
    auto it = ov.find(base + policy);
    if (it == ov.end()) return std::nullopt;
    ParameterDescriptor d;
    d.read_only = true;  // QoS is fixed once the entity exists, as in rclcpp
    if (!params_.has(base + policy)) params_.declare(base + policy, it->second, d);
    return it->second;
  };
  if (auto v = take("history")) qos.history = history_from_string(v->get<std::string>());
  if (auto v = take("depth")) qos.depth = static_cast<size_t>(v->get<int64_t>());
  if (auto v = take("reliability")) qos.reliability = reliability_from_string(v->get<std::string>());
  if (auto v = take("durability")) qos.durability = durability_from_string(v->get<std::string>());
  return qos;
}

}  // namespace afford::runtime
