// A component container (rclcpp_components::ComponentManager): a node (default name
// "ComponentManager") with the services ~/_container/load_node, ~/_container/unload_node and
// ~/_container/list_nodes (composition_interfaces). load_node finds the class in the component
// index, dlopens its library, and constructs the node with the request's name, namespace,
// remap rules and parameters; a constructor that throws (or a missing class or library) is
// answered with success=false and the reason, and the container carries on. Callbacks that
// throw are caught and logged by the runtime's executor.
//
// Executors: Single (all components in one single-threaded executor), Multi (one executor with
// `threads` threads) and Isolated (each component in its own single-threaded executor and thread,
// as component_container_isolated).
#pragma once

#include <cstdint>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"

namespace afford::composition {

enum class ExecutorKind { Single, Multi, Isolated };
ExecutorKind executor_kind_from_string(const std::string& s);  // "single" | "multi" | "isolated"

struct LoadRequest {
  std::string package_name;
  std::string plugin_name;
  std::string node_name;       // "" = the component's default
  std::string node_namespace;  // "" = the container's
  std::vector<std::string> remap_rules;
  runtime::ParameterOverrides parameters;
};
struct LoadResult {
  bool success = false;
  std::string error_message;
  std::string full_node_name;
  uint64_t unique_id = 0;
};

class ComponentManager : public runtime::Node {
 public:
  ComponentManager(std::shared_ptr<runtime::Context> ctx, ExecutorKind kind = ExecutorKind::Single,
                   size_t threads = 0, const std::string& name = "ComponentManager",
                   runtime::NodeOptions options = {});
  ~ComponentManager() override;

  LoadResult load(const LoadRequest& req);
  // false with a reason when no component has that id.
  bool unload(uint64_t unique_id, std::string* error = nullptr);
  std::vector<std::pair<uint64_t, std::string>> list() const;

  // Runs the container (its services and the components) until the context shuts down.
  void spin();

 private:
  struct Loaded {
    std::shared_ptr<runtime::Node> node;
    std::unique_ptr<runtime::Executor> own_executor;  // Isolated only
    std::thread own_thread;
  };
  void stop(Loaded& l);

  ExecutorKind kind_;
  std::unique_ptr<runtime::Executor> executor_;
  std::shared_ptr<void> load_srv_, unload_srv_, list_srv_;
  mutable std::mutex mutex_;
  std::map<uint64_t, Loaded> nodes_;
  uint64_t next_id_ = 1;
  std::map<std::string, std::shared_ptr<void>> libraries_;  // dlopen handles, kept for the process
};

}  // namespace afford::composition
