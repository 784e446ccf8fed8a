// YAML launch files. A file is a list of entities under `launch:`:
//
//   launch:
//     - container:                       # an afford_component_container process
//         name: pipeline                 # its node name (services /<ns>/<name>/_container/...)
//         namespace: /                   # optional
//         executor: single               # single | multi | isolated
//         respawn: false                 # true: a container that dies is started again and
//                                        # its components loaded again (a lifecycle manager
//                                        # with bonds then brings them back up)
//         arguments: [--keep-memory, "0"]   # optional: the container program's own options,
//                                        # before its --ros-args (ROS 2 launch's `arguments`
//                                        # of ComposableNodeContainer); see its --help
//         components:
//           - package: afford_composition
//             plugin: afford_composition::Talker
//             name: talker
//             namespace: /               # optional, default the container's
//             parameters: [config/talker.yaml, {period_ms: 50}]   # files and/or inline maps
//             remaps: {chatter: words}
//     - lifecycle_manager:               # an afford_lifecycle_manager process
//         name: lifecycle_manager
//         node_names: [talker, listener]
//         autostart: true
//         bond_timeout: 4.0              # any other manager parameter likewise
//     - process:                         # any program
//         name: recorder
//         cmd: [afford, topic, echo, /words]
//         respawn: false
//         on_exit: shutdown              # optional: when it exits, stop everything and end the
//                                        # launch with its exit status (ROS 2 launch's
//                                        # on_exit=Shutdown()); not with respawn: true
//     - arg:                             # a launch argument (ROS 2 launch's DeclareLaunchArgument)
//         name: subject
//         default: "1"                   # optional: without it the argument must be given
//         description: held-out subject  # optional, for the reader
//
// Launch arguments are given on the command line as name:=value (afford launch FILE subject:=3)
// and substituted as $(var name) in every string of the file's other entities (names, namespaces,
// commands, inline parameters, remaps), before those are read; an unknown $(var x), an argument
// given but not declared, or one declared without default and not given is an error.
// Relative parameter-file paths are resolved against the launch file's folder, then its parent
// (so bringup/x.yaml can name config/y.yaml). Errors name the file and the entity.
#pragma once

#include <map>
#include <string>
#include <vector>

#include "afford_runtime/parameter.hpp"

namespace afford::launch {

struct ComponentSpec {
  std::string package, plugin, name, name_space;
  std::vector<std::string> parameter_files;
  runtime::ParameterOverrides inline_parameters;
  std::vector<std::pair<std::string, std::string>> remaps;
};
struct ContainerSpec {
  std::string name, name_space = "/", executor = "single";
  std::vector<ComponentSpec> components;
  bool respawn = false;
  std::vector<std::string> arguments;  // afford_component_container's options (--keep-memory 0)
};
struct ManagerSpec {
  std::string name = "lifecycle_manager", name_space = "/";
  runtime::ParameterOverrides parameters;  // node_names, autostart, bond_timeout, ...
};
struct ProcessSpec {
  std::string name;
  std::vector<std::string> cmd;
  bool respawn = false;
  bool shutdown_on_exit = false;  // on_exit: shutdown
};
struct ArgumentSpec {
  std::string name, default_value, description;
  bool has_default = false;
};
struct LaunchDescription {
  std::string path;
  std::vector<ContainerSpec> containers;
  std::vector<ManagerSpec> managers;
  std::vector<ProcessSpec> processes;
  std::vector<ArgumentSpec> arguments;  // as declared, with the values used in `argument_values`
  std::map<std::string, std::string> argument_values;
};

// Throws std::runtime_error "<file>: <entity>: <problem>" for unreadable or malformed files.
// `arguments`: launch arguments, name -> value (see above).
LaunchDescription load_launch_file(const std::string& path,
                                   const std::map<std::string, std::string>& arguments = {});
// Splits command-line words "name:=value" into `arguments`; throws std::invalid_argument naming
// a word that is not of that form.
std::map<std::string, std::string> parse_launch_arguments(const std::vector<std::string>& words);

}  // namespace afford::launch
