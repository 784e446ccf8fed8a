// `afford param list|get|set|dump`: a running node's parameters through its rcl_interfaces
// services, as `ros2 param` does.
#include <iostream>

#include <afford_introspection/tools.hpp>

#include "verb_registry.hpp"
#include "verbs/guarded.hpp"

namespace param_verb {

namespace rt = afford::introspection;
using afford::cli::ExitError;
using afford::cli::guarded;

std::string fq(const std::string& node) { return node.empty() || node[0] != '/' ? "/" + node : node; }

void add_param(CLI::App& root) {
  auto* param = root.add_subcommand("param", "Read and change the parameters of a running node");
  param->require_subcommand(1);
  static std::string node, name, value;

  auto* list = param->add_subcommand("list", "List a node's parameter names");
  list->add_option("node", node, "Node, e.g. /camera")->required();
  list->callback([] {
    guarded([] {
      auto s = rt::open_session(std::chrono::milliseconds(300));
      for (const auto& n : rt::list_parameters(s, fq(node))) std::cout << "  " << n << "\n";
    });
  });

  auto* get = param->add_subcommand("get", "Print one parameter's type and value");
  get->add_option("node", node, "Node")->required();
  get->add_option("name", name, "Parameter name")->required();
  get->callback([] {
    guarded([] {
      auto s = rt::open_session(std::chrono::milliseconds(300));
      const auto v = rt::get_parameters(s, fq(node), {name}).at(name);
      if (v.type() == afford::runtime::ParameterType::NotSet) {
        throw ExitError{1, "parameter '" + name + "' is not set on " + fq(node)};
      }
      std::string kind = afford::runtime::to_string(v.type());
      kind[0] = static_cast<char>(std::toupper(kind[0]));
      std::cout << kind << " value is: " << v.to_string() << "\n";
    });
  });

  auto* set = param->add_subcommand("set", "Set a parameter (the value is YAML: 5, 2.5, true, text, [1, 2])");
  set->add_option("node", node, "Node")->required();
  set->add_option("name", name, "Parameter name")->required();
  set->add_option("value", value, "New value")->required();
  set->callback([] {
    guarded([] {
      auto s = rt::open_session(std::chrono::milliseconds(300));
      const auto r = rt::set_parameter(s, fq(node), {name, afford::runtime::parse_parameter_value(value)});
      if (!r.successful) throw ExitError{1, "Setting parameter failed: " + r.reason};
      std::cout << "Set parameter successful\n";
    });
  });

  auto* dump = param->add_subcommand("dump", "Print all parameters of a node as a ROS 2 parameter file");
  dump->add_option("node", node, "Node")->required();
  dump->callback([] {
    guarded([] {
      auto s = rt::open_session(std::chrono::milliseconds(300));
      std::cout << rt::dump_parameters(s, fq(node));
    });
  });
}

AFFORD_REGISTER_VERB("param", add_param);

}  // namespace param_verb
