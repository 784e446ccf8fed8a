// A node: a name and namespace in the ROS graph, a logger, parameters, and the publishers,
// subscriptions, timers, services and clients it creates. Nodes of one process share the
// Context's DomainParticipant. Designed to be derived from (LifecycleNode, components).
#pragma once

#include <chrono>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <utility>
#include <vector>

#include "afford_runtime/client.hpp"
#include "afford_runtime/context.hpp"
#include "afford_runtime/graph.hpp"
#include "afford_runtime/logger.hpp"
#include "afford_runtime/parameter.hpp"
#include "afford_runtime/publisher.hpp"
#include "afford_runtime/service.hpp"
#include "afford_runtime/subscription.hpp"
#include "afford_runtime/timer.hpp"

namespace afford::runtime {

struct NodeOptions {
  std::string name_space;                   // "" = "/"
  std::vector<std::string> arguments;       // node-local --ros-args (remaps, -p), after global ones
  bool use_global_arguments = true;         // apply the Context's remaps and parameters
  ParameterOverrides parameter_overrides;   // win over files and -p
  bool allow_undeclared_parameters = false;
  bool start_parameter_services = true;     // ~/get_parameters, ~/set_parameters, ...
  bool start_parameter_event_publisher = true;  // /parameter_events
};

class ParameterServices;  // parameter_services.cpp
class DiscoveryAnnouncer;

class Node : public std::enable_shared_from_this<Node> {
 public:
  Node(std::shared_ptr<Context> ctx, const std::string& name, NodeOptions options = {});
  virtual ~Node();
  Node(const Node&) = delete;
  Node& operator=(const Node&) = delete;

  const std::string& get_name() const { return name_; }
  const std::string& get_namespace() const { return ns_; }
  std::string get_fully_qualified_name() const;
  const Logger& get_logger() const { return logger_; }
  const std::shared_ptr<Context>& context() const { return ctx_; }

  // Expands (relative, "~", absolute) and applies the remap rules.
  std::string resolve_name(const std::string& name) const;

  template <class T>
  std::shared_ptr<Publisher<T>> create_publisher(const std::string& topic, const QoS& qos,
                                                 PublisherOptions options = {}) {
    const std::string fq = resolve_name(topic);
    auto p = std::make_shared<Publisher<T>>(ctx_, fq, qos_with_overrides(fq, "publisher", qos),
                                            std::move(options));
    on_entity_created(p->gid(), true);
    return p;
  }

  // `callback`: any callable taking (const T&) or (const T&, const MessageInfo&), such as a
  // plain lambda.
  template <class T, class F>
  std::shared_ptr<Subscription<T>> create_subscription(const std::string& topic, const QoS& qos,
                                                       F&& callback,
                                                       SubscriptionOptions options = {}) {
    const std::string fq = resolve_name(topic);
    auto group = options.callback_group ? options.callback_group : default_group_;
    auto s = std::make_shared<Subscription<T>>(
        ctx_, fq, qos_with_overrides(fq, "subscription", qos),
        detail::subscription_callback<T>(std::forward<F>(callback)), std::move(options), group);
    s->attach();
    add_waitable(s);
    on_entity_created(s->gid(), false);
    return s;
  }

  std::shared_ptr<Timer> create_wall_timer(std::chrono::nanoseconds period,
                                           std::function<void()> cb,
                                           std::shared_ptr<CallbackGroup> group = nullptr);

  template <class Srv>
  std::shared_ptr<Service<Srv>> create_service(const std::string& name,
                                               typename Service<Srv>::Callback cb,
                                               const QoS& qos = QoS::services(),
                                               std::shared_ptr<CallbackGroup> group = nullptr) {
    auto s = std::make_shared<Service<Srv>>(ctx_, resolve_name(name), std::move(cb), qos,
                                            group ? group : default_group_);
    add_waitable(s);
    // rmw_fastrtps announces a service's request reader and reply writer as the node's own.
    on_entities_created({s->request_reader_gid()}, {s->reply_writer_gid()});
    return s;
  }

  template <class Srv>
  std::shared_ptr<Client<Srv>> create_client(const std::string& name,
                                             const QoS& qos = QoS::services()) {
    auto c = std::make_shared<Client<Srv>>(ctx_, resolve_name(name), qos);
    on_entities_created({c->reply_reader_gid()}, {c->request_writer_gid()});
    return c;
  }

  std::shared_ptr<CallbackGroup> create_callback_group(CallbackGroup::Type type);
  const std::shared_ptr<CallbackGroup>& default_callback_group() const { return default_group_; }

  // --- parameters (see ParameterStore for the rules) ---
  ParameterValue declare_parameter(const std::string& name, const ParameterValue& default_value,
                                   const ParameterDescriptor& descriptor = {});
  template <class T>
  T declare_parameter(const std::string& name, const T& default_value,
                      const ParameterDescriptor& descriptor = {}) {
    return declare_parameter(name, ParameterValue(default_value), descriptor).template get<Stored<T>>();
  }
  bool has_parameter(const std::string& name) const { return params_.has(name); }
  ParameterValue get_parameter(const std::string& name) const { return params_.get(name); }
  template <class T>
  T get_parameter_as(const std::string& name) const {
    return params_.get(name).template get<Stored<T>>();
  }
  SetParametersResult set_parameter(const Parameter& p) { return params_.set({p}).front(); }
  std::vector<SetParametersResult> set_parameters(const std::vector<Parameter>& ps) { return params_.set(ps); }
  ParameterStore::Handle add_on_set_parameters_callback(ParameterStore::OnSetCallback cb) {
    return params_.add_on_set_callback(std::move(cb));
  }
  void remove_on_set_parameters_callback(ParameterStore::Handle h) { params_.remove_on_set_callback(h); }
  ParameterStore& parameters() { return params_; }

  // For executors: the live waitables of this node.
  void collect_waitables(std::vector<std::shared_ptr<Waitable>>& out);
  void add_waitable(const std::shared_ptr<Waitable>& w);

  // The GUIDs of this node's readers and writers (for ros_discovery_info).
  std::vector<std::string> reader_gids() const;
  std::vector<std::string> writer_gids() const;

 protected:
  // Called for each reader/writer this node creates (graph announcement).
  void on_entity_created(const std::string& gid, bool writer);
  // Several at once, announced once (a service's or client's pair).
  void on_entities_created(const std::vector<std::string>& readers, const std::vector<std::string>& writers);

 private:
  template <class T>
  using Stored = std::conditional_t<std::is_same_v<T, int>, int64_t,
                 std::conditional_t<std::is_same_v<T, float>, double, T>>;
  // rclcpp's qos_overrides.<topic>.<publisher|subscription>.<policy> parameters.
  QoS qos_with_overrides(const std::string& fq_topic, const std::string& kind, QoS qos);

  std::shared_ptr<Context> ctx_;
  std::string name_;
  std::string ns_;
  std::vector<RemapRule> remaps_;
  Logger logger_;
  ParameterStore params_;
  std::shared_ptr<CallbackGroup> default_group_;
  mutable std::mutex mutex_;
  std::vector<std::weak_ptr<Waitable>> waitables_;
  std::vector<std::string> reader_gids_, writer_gids_;
  std::shared_ptr<DiscoveryAnnouncer> announcer_;
  std::unique_ptr<ParameterServices> param_services_;
};

}  // namespace afford::runtime
