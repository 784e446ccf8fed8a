// `afford node list|info`: the nodes that participants announce on ros_discovery_info.
#include <iostream>

#include <afford_introspection/tools.hpp>

#include "verb_registry.hpp"
#include "verbs/guarded.hpp"

namespace node_verb {

namespace rt = afford::introspection;
using afford::cli::guarded;

void add_node(CLI::App& root) {
  auto* node = root.add_subcommand("node", "List nodes of the ROS graph and what they use");
  node->require_subcommand(1);
  node->add_subcommand("list", "List the nodes (afford and ROS 2 alike)")->callback([] {
    guarded([] {
      auto s = rt::open_session();
      for (const auto& n : rt::nodes(s)) std::cout << n.fully_qualified_name() << "\n";
    });
  });
  auto* info = node->add_subcommand("info", "Publishers, subscribers and services of one node");
  static std::string name;
  info->add_option("node", name, "Node, e.g. /camera")->required();
  info->callback([] {
    guarded([] {
      auto s = rt::open_session();
      const auto d = rt::node_info(s, name.empty() || name[0] != '/' ? "/" + name : name);
      auto print = [](const char* title, const auto& list) {
        std::cout << "  " << title << ":\n";
        for (const auto& [n, t] : list) std::cout << "    " << n << ": " << t << "\n";
      };
      std::cout << d.name << "\n";
      print("Subscribers", d.subscribers);
      print("Publishers", d.publishers);
      print("Service Servers", d.services);
    });
  });
}

AFFORD_REGISTER_VERB("node", add_node);

}  // namespace node_verb
