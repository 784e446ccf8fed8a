// Components: node classes that a container loads from a shared library at run time
// (rclcpp_components' RCLCPP_COMPONENTS_REGISTER_NODE). A component class derives from
// runtime::Node (or lifecycle::LifecycleNode) and has the constructor
//   Class(std::shared_ptr<afford::runtime::Context> ctx, const afford::runtime::NodeOptions& options)
// where it picks its default node name; the container renames it with a `__node:=` remap in
// options.arguments. Register it once, in its .cpp, at global scope:
//   AFFORD_COMPONENT_REGISTER_NODE(my_pkg::Talker)
// and list it in the component index with afford_register_components() in CMake.
#pragma once

#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "afford_runtime/node.hpp"

namespace afford::composition {

using NodeFactory = std::function<std::shared_ptr<runtime::Node>(std::shared_ptr<runtime::Context>,
                                                                 const runtime::NodeOptions&)>;

// The classes registered by the libraries loaded into this process.
class ComponentRegistry {
 public:
  static ComponentRegistry& instance();
  void add(const std::string& class_name, NodeFactory factory);
  // Empty function when no loaded library registered `class_name`.
  NodeFactory find(const std::string& class_name) const;
  std::vector<std::string> classes() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, NodeFactory> factories_;
};

namespace detail {
struct Registrar {
  Registrar(const char* class_name, NodeFactory f) {
    ComponentRegistry::instance().add(class_name, std::move(f));
  }
};
}  // namespace detail

}  // namespace afford::composition

#define AFFORD_COMPONENT_CAT2(a, b) a##b
#define AFFORD_COMPONENT_CAT(a, b) AFFORD_COMPONENT_CAT2(a, b)
#define AFFORD_COMPONENT_REGISTER_NODE(CLASS)                                                    \
  namespace {                                                                                    \
  const ::afford::composition::detail::Registrar AFFORD_COMPONENT_CAT(afford_component_, __LINE__)( \
      #CLASS, [](std::shared_ptr<::afford::runtime::Context> ctx,                                \
                 const ::afford::runtime::NodeOptions& options) -> std::shared_ptr<::afford::runtime::Node> { \
        return std::make_shared<CLASS>(std::move(ctx), options);                                 \
      });                                                                                        \
  }
