// `afford service list|call`: the graph's services, as `ros2 service` shows them.
#include <iostream>

#include <afford_introspection/tools.hpp>

#include "verb_registry.hpp"
#include "verbs/guarded.hpp"

namespace service_verb {

namespace rt = afford::introspection;
using afford::cli::guarded;

void add_service(CLI::App& root) {
  auto* service = root.add_subcommand("service", "List and call services of the ROS graph");
  service->require_subcommand(1);

  auto* list = service->add_subcommand("list", "List the services that have a server");
  static bool show_types = false;
  list->add_flag("-t,--show-types", show_types, "Also print each service's type");
  list->callback([] {
    guarded([] {
      auto s = rt::open_session();
      for (const auto& [name, types] : rt::services(s)) {
        std::cout << name;
        if (show_types && !types.empty()) std::cout << " [" << types[0] << "]";
        std::cout << "\n";
      }
    });
  });

  auto* call = service->add_subcommand(
      "call", "Call a service of any interface type with a YAML request and print the reply");
  static std::string name, type, values;
  static double timeout = 5;
  call->add_option("service", name, "Service name, e.g. /camera/calibrate")->required();
  call->add_option("type", type, "Service type, e.g. std_srvs/srv/Trigger or rcl_interfaces/srv/GetParameters")->required();
  call->add_option("values", values, "Request as YAML, e.g. \"{names: [rate]}\" (absent fields are zero)");
  call->add_option("--timeout", timeout, "Seconds to wait for the server and for the reply")->check(CLI::PositiveNumber);
  call->callback([] {
    guarded([] {
      auto s = rt::open_session(std::chrono::milliseconds(300));
      std::cout << rt::call_service(s, name, type, values, std::chrono::milliseconds(static_cast<int>(timeout * 1000)));
    });
  });
}

AFFORD_REGISTER_VERB("service", add_service);

}  // namespace service_verb
