// The component index (the `rclcpp_components` ament resource, under our own resource type):
// each package that registers components installs
//   <prefix>/share/ament_index/resource_index/afford_components/<package>
// with one line per class, `pkg::Class;lib/libX.so` (the library relative to <prefix>).
// Prefixes searched, in order: $AFFORD_COMPONENT_PATH, $AMENT_PREFIX_PATH, $CMAKE_PREFIX_PATH
// (colon-separated), then every package folder beside this program's own prefix (colcon's
// isolated install/<pkg> layout, so nothing needs to be sourced).
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace afford::composition {

struct ComponentEntry {
  std::string package;
  std::string class_name;    // "pkg::Class"
  std::string library_path;  // absolute
};

std::vector<std::string> component_prefixes();
// All registered components, or those of one package. A malformed line is reported on stderr
// (file and line) and skipped.
std::vector<ComponentEntry> list_components(const std::string& package = "");
std::optional<ComponentEntry> find_component(const std::string& package, const std::string& class_name);

}  // namespace afford::composition
