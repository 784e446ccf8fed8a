// `afford launch FILE [name:=value ...]`: runs a YAML launch file (see
// afford_launch/launch_file.hpp) until Ctrl-C or the exit of an on_exit: shutdown process, then
// stops every process it started, in reverse order, and exits with that process's status.
#include <signal.h>

#include <iostream>

#include "afford_launch/launcher.hpp"
#include "verb_registry.hpp"

namespace launch_verb {

afford::launch::Launcher* g_launcher = nullptr;
extern "C" void on_stop_signal(int) {
  if (g_launcher) g_launcher->request_stop();  // an atomic store: async-signal-safe
}

void add_launch(CLI::App& root) {
  auto* cmd = root.add_subcommand(
      "launch", "Start the containers, components, lifecycle managers and processes of a YAML "
                "launch file (bringup/*.yaml), supervise them, stop them all on Ctrl-C");
  auto file = std::make_shared<std::string>();
  auto domain = std::make_shared<int>(-1);
  auto args = std::make_shared<std::vector<std::string>>();
  cmd->add_option("file", *file, "Launch file (YAML)")->required();
  cmd->add_option("arguments", *args, "Launch arguments name:=value (the file's arg: entities)");
  cmd->add_option("--domain", *domain, "ROS_DOMAIN_ID for the launched processes (default: inherited)");
  cmd->callback([file, domain, args] {
    afford::launch::LaunchDescription d;
    try {
      d = afford::launch::load_launch_file(*file, afford::launch::parse_launch_arguments(*args));
    } catch (const std::exception& e) {
      throw afford::cli::ExitError{2, e.what()};
    }
    afford::launch::Launcher l(std::move(d));
    g_launcher = &l;
    struct sigaction sa {};
    sa.sa_handler = on_stop_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    try {
      l.start(*domain);
    } catch (const std::exception& e) {
      g_launcher = nullptr;
      throw afford::cli::ExitError{1, e.what()};
    }
    std::cerr << "[launch] all started; Ctrl-C to stop\n";
    l.supervise();
    l.stop();
    g_launcher = nullptr;
    if (l.exit_code() != 0) throw afford::cli::ExitError{l.exit_code(), ""};
  });
}

AFFORD_REGISTER_VERB("launch", add_launch);

}  // namespace launch_verb
