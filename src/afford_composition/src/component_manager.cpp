#include "afford_composition/component_manager.hpp"

#include <composition_interfaces/srv/ListNodes.h>
#include <composition_interfaces/srv/LoadNode.h>
#include <composition_interfaces/srv/UnloadNode.h>
#include <dlfcn.h>

#include <chrono>
#include <stdexcept>

#include "afford_composition/component.hpp"
#include "afford_composition/component_index.hpp"
#include "afford_runtime/ros_types.hpp"

namespace afford::composition {

namespace ci = composition_interfaces::srv;

ExecutorKind executor_kind_from_string(const std::string& s) {
  if (s == "single") return ExecutorKind::Single;
  if (s == "multi") return ExecutorKind::Multi;
  if (s == "isolated") return ExecutorKind::Isolated;
  throw std::invalid_argument("executor '" + s + "': expected single, multi or isolated");
}

ComponentManager::ComponentManager(std::shared_ptr<runtime::Context> ctx, ExecutorKind kind,
                                   size_t threads, const std::string& name,
                                   runtime::NodeOptions options)
    : runtime::Node(ctx, name, std::move(options)), kind_(kind) {
  if (kind == ExecutorKind::Multi)
    executor_ = std::make_unique<runtime::MultiThreadedExecutor>(ctx, threads);
  else
    executor_ = std::make_unique<runtime::SingleThreadedExecutor>(ctx);

  load_srv_ = create_service<ci::LoadNode>(
      "~/_container/load_node", [this](const ci::LoadNode_Request& rq, ci::LoadNode_Response& rs) {
        LoadRequest req{rq.package_name(), rq.plugin_name(), rq.node_name(), rq.node_namespace(),
                        rq.remap_rules(), {}};
        for (const auto& p : rq.parameters()) req.parameters[p.name()] = runtime::from_msg(p.value());
        const auto r = load(req);
        rs.success(r.success);
        rs.error_message(r.error_message);
        rs.full_node_name(r.full_node_name);
        rs.unique_id(r.unique_id);
      });
  unload_srv_ = create_service<ci::UnloadNode>(
      "~/_container/unload_node", [this](const ci::UnloadNode_Request& rq, ci::UnloadNode_Response& rs) {
        std::string err;
        rs.success(unload(rq.unique_id(), &err));
        rs.error_message(err);
      });
  list_srv_ = create_service<ci::ListNodes>(
      "~/_container/list_nodes", [this](const ci::ListNodes_Request&, ci::ListNodes_Response& rs) {
        for (const auto& [id, name] : list()) {
          rs.unique_ids().push_back(id);
          rs.full_node_names().push_back(name);
        }
      });
}

ComponentManager::~ComponentManager() {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto& [id, l] : nodes_) stop(l);
  nodes_.clear();
}

void ComponentManager::stop(Loaded& l) {
  if (l.own_executor) {
    // Kept by the executor when the thread has not begun to spin yet: its spin() returns at once.
    l.own_executor->cancel();
    if (l.own_thread.joinable()) l.own_thread.join();
  } else {
    executor_->remove_node(l.node);
  }
}

LoadResult ComponentManager::load(const LoadRequest& req) {
  LoadResult r;
  const auto entry = find_component(req.package_name, req.plugin_name);
  if (!entry) {
    r.error_message = "Failed to find class with the requested plugin name '" + req.plugin_name +
                      "' in package '" + req.package_name + "' (component index)";
    get_logger().error(r.error_message);
    return r;
  }
  NodeFactory factory;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    if (!libraries_.count(entry->library_path)) {
      void* h = dlopen(entry->library_path.c_str(), RTLD_NOW | RTLD_GLOBAL);
      if (!h) {
        r.error_message = std::string("Failed to load library '") + entry->library_path + "': " + dlerror();
        get_logger().error(r.error_message);
        return r;
      }
      // Never dlclose: nodes' vtables and registered factories live in the library.
      libraries_[entry->library_path] = std::shared_ptr<void>(h, [](void*) {});
    }
    factory = ComponentRegistry::instance().find(req.plugin_name);
  }
  if (!factory) {
    r.error_message = "Library '" + entry->library_path + "' does not register '" + req.plugin_name + "'";
    get_logger().error(r.error_message);
    return r;
  }
  runtime::NodeOptions o;
  // The container's own command line (`-r __node:=my_container`, its parameters) is not the
  // component's: forwarding it would rename every component after the container.
  o.use_global_arguments = false;
  o.name_space = req.node_namespace.empty() ? get_namespace() : req.node_namespace;
  o.parameter_overrides = req.parameters;
  for (const auto& rule : req.remap_rules) {
    o.arguments.push_back("-r");
    o.arguments.push_back(rule);
  }
  if (!req.node_name.empty()) {
    o.arguments.push_back("-r");
    o.arguments.push_back("__node:=" + req.node_name);
  }
  if (!o.arguments.empty()) o.arguments.insert(o.arguments.begin(), "--ros-args");
  std::shared_ptr<runtime::Node> node;
  try {
    node = factory(context(), o);
  } catch (const std::exception& e) {
    r.error_message = "Component constructor threw an exception: " + std::string(e.what());
    get_logger().error(r.error_message);
    return r;
  } catch (...) {
    r.error_message = "Component constructor threw an exception (not a std::exception)";
    get_logger().error(r.error_message);
    return r;
  }
  Loaded l;
  l.node = node;
  if (kind_ == ExecutorKind::Isolated) {
    l.own_executor = std::make_unique<runtime::SingleThreadedExecutor>(context());
    l.own_executor->add_node(node);
    l.own_thread = std::thread([ex = l.own_executor.get()] { ex->spin(); });
  } else {
    executor_->add_node(node);
  }
  std::lock_guard<std::mutex> lock(mutex_);
  r.unique_id = next_id_++;
  r.full_node_name = node->get_fully_qualified_name();
  r.success = true;
  nodes_.emplace(r.unique_id, std::move(l));
  get_logger().info("Loaded " + req.plugin_name + " as " + r.full_node_name + " (id " +
                    std::to_string(r.unique_id) + ")");
  return r;
}

bool ComponentManager::unload(uint64_t id, std::string* error) {
  Loaded l;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    auto it = nodes_.find(id);
    if (it == nodes_.end()) {
      if (error) *error = "No node found with unique_id: " + std::to_string(id);
      return false;
    }
    l = std::move(it->second);
    nodes_.erase(it);
  }
  stop(l);
  get_logger().info("Unloaded " + l.node->get_fully_qualified_name());
  return true;
}

std::vector<std::pair<uint64_t, std::string>> ComponentManager::list() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::pair<uint64_t, std::string>> out;
  for (const auto& [id, l] : nodes_) out.emplace_back(id, l.node->get_fully_qualified_name());
  return out;
}

void ComponentManager::spin() {
  executor_->add_node(std::static_pointer_cast<runtime::Node>(shared_from_this()));
  executor_->spin();
}

}  // namespace afford::composition
