// YAML launch files. A file is a list of entities under `launch:`:
//
//   launch:
//     - container:                       # an afford_component_container process
//         name: pipeline                 # its node name (services /<ns>/<name>/_container/...)
//         namespace: /                   # optional
//         executor: single               # single | multi | isolated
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
//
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
};
struct ManagerSpec {
  std::string name = "lifecycle_manager", name_space = "/";
  runtime::ParameterOverrides parameters;  // node_names, autostart, bond_timeout, ...
};
struct ProcessSpec {
  std::string name;
  std::vector<std::string> cmd;
  bool respawn = false;
};
struct LaunchDescription {
  std::string path;
  std::vector<ContainerSpec> containers;
  std::vector<ManagerSpec> managers;
  std::vector<ProcessSpec> processes;
};

// Throws std::runtime_error "<file>: <entity>: <problem>" for unreadable or malformed files.
LaunchDescription load_launch_file(const std::string& path);

}  // namespace afford::launch
