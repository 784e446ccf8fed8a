// `afford launch FILE [name:=value ...]`: runs a YAML launch file (see
// afford_launch/launch_file.hpp) until Ctrl-C or the exit of an on_exit: shutdown process, then
// stops every process it started, in reverse order, and exits with that process's status. The
// work is afford_launch's run_launch_file() (the `afford_launch` executable is the same call).
#include "afford_launch/run.hpp"
#include "verb_registry.hpp"

namespace launch_verb {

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
    int code = 0;
    try {
      code = afford::launch::run_launch_file(*file, *args, *domain);
    } catch (const afford::launch::RunError& e) {
      throw afford::cli::ExitError{e.exit_code, e.what()};
    }
    if (code != 0) throw afford::cli::ExitError{code, ""};
  });
}

AFFORD_REGISTER_VERB("launch", add_launch);

}  // namespace launch_verb
