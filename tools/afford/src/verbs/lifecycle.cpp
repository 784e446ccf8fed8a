// `afford lifecycle get|set|list NODE`: the managed-node state of a (ROS 2 or afford) lifecycle
// node through its lifecycle_msgs services, like `ros2 lifecycle`.
#include <iostream>

#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_runtime/node.hpp"
#include "verb_registry.hpp"

namespace {

using namespace std::chrono_literals;
namespace srvs = lifecycle_msgs::srv;

std::shared_ptr<afford::runtime::Node> cli_node() {
  afford::runtime::Context::Options o;
  static auto ctx = afford::runtime::Context::create(o);
  afford::runtime::NodeOptions no;
  no.start_parameter_services = false;
  no.start_parameter_event_publisher = false;
  return std::make_shared<afford::runtime::Node>(ctx, "afford_lifecycle_cli", no);
}

std::string fq(const std::string& n) { return n.empty() || n[0] != '/' ? "/" + n : n; }

template <class Srv>
typename Srv::Response call(const std::string& service, const typename Srv::Request& req) {
  auto node = cli_node();
  auto c = node->template create_client<Srv>(service);
  if (!c->wait_for_service(5s)) throw afford::cli::ExitError{1, "Node not found: no service " + service};
  auto r = c->call(req, 10s);
  if (!r) throw afford::cli::ExitError{1, "no reply from " + service + " within 10 s"};
  return *r;
}

void add_lifecycle(CLI::App& root) {
  auto* cmd = root.add_subcommand("lifecycle", "Get or change the lifecycle state of a managed node");
  cmd->require_subcommand(1);
  auto node = std::make_shared<std::string>();
  auto transition = std::make_shared<std::string>();

  auto* get = cmd->add_subcommand("get", "Print the current state, e.g. 'active [3]'");
  get->add_option("node", *node, "Node name (/ns/name)")->required();
  get->callback([node] {
    const auto r = call<srvs::GetState>(fq(*node) + "/get_state", srvs::GetState_Request());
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
    const auto r = call<srvs::ChangeState>(fq(*node) + "/change_state", req);
    if (!r.success()) throw afford::cli::ExitError{1, "Transitioning failed"};
    std::cout << "Transitioning successful\n";
  });

  auto* list = cmd->add_subcommand("list", "List the transitions available from the current state");
  list->add_option("node", *node, "Node name (/ns/name)")->required();
  list->callback([node] {
    const auto r = call<srvs::GetAvailableTransitions>(fq(*node) + "/get_available_transitions",
                                                      srvs::GetAvailableTransitions_Request());
    for (const auto& t : r.available_transitions())
      std::cout << "- " << t.transition().label() << " [" << int(t.transition().id()) << "]\n\tStart: "
                << t.start_state().label() << "\n\tGoal: " << t.goal_state().label() << "\n";
  });
}

AFFORD_REGISTER_VERB("lifecycle", add_lifecycle);

}  // namespace
