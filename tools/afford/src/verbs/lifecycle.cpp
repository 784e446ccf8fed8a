// `afford lifecycle get|set|list NODE`: the managed-node state of a (ROS 2 or afford) lifecycle
// node through its lifecycle_msgs services, like `ros2 lifecycle`.
#include <iostream>

#include "afford_introspection/tools.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "service_call.hpp"
#include "verb_registry.hpp"

namespace lifecycle_verb {

using namespace std::chrono_literals;
namespace srvs = lifecycle_msgs::srv;

namespace introspection = afford::introspection;
using introspection::absolute_name;

// ros2 lifecycle's wording when the node does not offer the service.
template <class Srv>
typename Srv::Response call(const std::string& service, const typename Srv::Request& req) {
  return afford::cli::call_service<Srv>(service, req, "Node not found: ", 10s);
}

void add_lifecycle(CLI::App& root) {
  auto* cmd = root.add_subcommand("lifecycle", "Get or change the lifecycle state of a managed node");
  cmd->require_subcommand(1);
  auto node = std::make_shared<std::string>();
  auto transition = std::make_shared<std::string>();

  auto* get = cmd->add_subcommand("get", "Print the current state, e.g. 'active [3]'");
  get->add_option("node", *node, "Node name (/ns/name)")->required();
  get->callback([node] {
    const auto r = call<srvs::GetState>(absolute_name(*node) + "/get_state", srvs::GetState_Request());
    std::cout << r.current_state().label() << " [" << int(r.current_state().id()) << "]\n";
  });

  auto* set = cmd->add_subcommand("set", "Trigger a transition by label (configure, activate, "
                                         "deactivate, cleanup, shutdown) or id");
  set->add_option("node", *node, "Node name (/ns/name)")->required();
  set->add_option("transition", *transition, "Transition label or id")->required();
  set->callback([node, transition] {
    srvs::ChangeState_Request req;
    if (!transition->empty() && std::isdigit(static_cast<unsigned char>((*transition)[0])))
      req.transition().id(static_cast<uint8_t>(std::stoi(*transition)));
    else
      req.transition().label(*transition);
    const auto r = call<srvs::ChangeState>(absolute_name(*node) + "/change_state", req);
    if (!r.success()) throw afford::cli::ExitError{1, "Transitioning failed"};
    std::cout << "Transitioning successful\n";
  });

  auto* list = cmd->add_subcommand("list", "List the transitions available from the current state");
  list->add_option("node", *node, "Node name (/ns/name)")->required();
  list->callback([node] {
    const auto r = call<srvs::GetAvailableTransitions>(absolute_name(*node) + "/get_available_transitions",
                                                      srvs::GetAvailableTransitions_Request());
    for (const auto& t : r.available_transitions())
      std::cout << "- " << t.transition().label() << " [" << int(t.transition().id()) << "]\n\tStart: "
                << t.start_state().label() << "\n\tGoal: " << t.goal_state().label() << "\n";
  });
}

AFFORD_REGISTER_VERB("lifecycle", add_lifecycle);

}  // namespace lifecycle_verb
