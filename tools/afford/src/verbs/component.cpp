// `afford component types|list|load|unload`: the component index and running containers,
// like `ros2 component`.
#include <composition_interfaces/srv/ListNodes.h>
#include <composition_interfaces/srv/LoadNode.h>
#include <composition_interfaces/srv/UnloadNode.h>

#include <iostream>
#include <map>

#include "afford_composition/component_index.hpp"
#include "afford_introspection/tools.hpp"
#include "afford_runtime/ros_types.hpp"
#include "service_call.hpp"
#include "verb_registry.hpp"

namespace component_verb {

using namespace std::chrono_literals;
namespace ci = composition_interfaces::srv;

namespace introspection = afford::introspection;
using introspection::absolute_name;

// ros2 component's wording when the container does not offer the service.
template <class Srv>
typename Srv::Response call(const std::string& service, const typename Srv::Request& req) {
  return afford::cli::call_service<Srv>(service, req, "Unable to find container: ", 30s);
}

void add_component(CLI::App& root) {
  auto* cmd = root.add_subcommand("component", "Component index and running containers");
  cmd->require_subcommand(1);
  auto container = std::make_shared<std::string>();
  auto package = std::make_shared<std::string>();
  auto plugin = std::make_shared<std::string>();
  auto name = std::make_shared<std::string>();
  auto ns = std::make_shared<std::string>();
  auto remaps = std::make_shared<std::vector<std::string>>();
  auto params = std::make_shared<std::vector<std::string>>();
  auto id = std::make_shared<uint64_t>(0);

  auto* types = cmd->add_subcommand("types", "List the registered component classes by package");
  types->add_option("package", *package, "Only this package");
  types->callback([package] {
    std::map<std::string, std::vector<std::string>> by_pkg;
    for (const auto& e : afford::composition::list_components(*package)) by_pkg[e.package].push_back(e.class_name);
    if (by_pkg.empty() && !package->empty()) throw afford::cli::ExitError{1, "no components registered by " + *package};
    for (const auto& [p, classes] : by_pkg) {
      std::cout << p << "\n";
      for (const auto& c : classes) std::cout << "  " << c << "\n";
    }
  });

  auto* list = cmd->add_subcommand("list", "List the components loaded in a container");
  list->add_option("container", *container, "Container node name")->required();
  list->callback([container] {
    const auto r = call<ci::ListNodes>(absolute_name(*container) + "/_container/list_nodes", ci::ListNodes_Request());
    for (size_t i = 0; i < r.full_node_names().size(); ++i)
      std::cout << r.unique_ids()[i] << "  " << r.full_node_names()[i] << "\n";
  });

  auto* load = cmd->add_subcommand("load", "Load a component into a running container");
  load->add_option("container", *container, "Container node name")->required();
  load->add_option("package", *package, "Package that registers the component")->required();
  load->add_option("plugin", *plugin, "Class name, e.g. afford_composition::Talker")->required();
  load->add_option("-n,--node-name", *name, "Node name");
  load->add_option("--node-namespace", *ns, "Node namespace");
  load->add_option("-r,--remap-rule", *remaps, "Remap rule from:=to (repeatable)");
  load->add_option("-p,--parameter", *params, "Parameter name:=value (repeatable)");
  load->callback([=] {
    ci::LoadNode_Request req;
    req.package_name(*package);
    req.plugin_name(*plugin);
    req.node_name(*name);
    req.node_namespace(*ns);
    req.remap_rules(*remaps);
    for (const auto& p : *params) {
      const auto sep = p.find(":=");
      if (sep == std::string::npos || sep == 0)
        throw afford::cli::ExitError{2, "parameter '" + p + "': expected name:=value"};
      rcl_interfaces::msg::Parameter m;
      m.name(p.substr(0, sep));
      m.value(afford::runtime::to_msg(afford::runtime::parse_parameter_value(p.substr(sep + 2))));
      req.parameters().push_back(m);
    }
    const auto r = call<ci::LoadNode>(absolute_name(*container) + "/_container/load_node", req);
    if (!r.success()) throw afford::cli::ExitError{1, "Failed to load component: " + r.error_message()};
    std::cout << "Loaded component " << r.unique_id() << " into '" << absolute_name(*container)
              << "' container node as '" << r.full_node_name() << "'\n";
  });

  auto* unload = cmd->add_subcommand("unload", "Unload a component from a container by its id");
  unload->add_option("container", *container, "Container node name")->required();
  unload->add_option("id", *id, "Unique id (see 'afford component list')")->required();
  unload->callback([container, id] {
    ci::UnloadNode_Request req;
    req.unique_id(*id);
    const auto r = call<ci::UnloadNode>(absolute_name(*container) + "/_container/unload_node", req);
    if (!r.success()) throw afford::cli::ExitError{1, "Failed to unload component " + std::to_string(*id) + ": " + r.error_message()};
    std::cout << "Unloaded component " << *id << " from '" << absolute_name(*container) << "' container node\n";
  });
}

AFFORD_REGISTER_VERB("component", add_component);

}  // namespace component_verb
