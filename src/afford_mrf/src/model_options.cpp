#include "afford_mrf/model_options.hpp"

#include <stdexcept>
#include <utility>
#include <vector>

namespace afford::mrf {

ModelOptions ModelOptions::full() { return {}; }
ModelOptions ModelOptions::nodes_only() {
  ModelOptions o;
  o.object_object_edges = o.object_sub_activity_edges = o.temporal_edges = false;
  return o;
}
ModelOptions ModelOptions::object_only() {
  ModelOptions o;
  o.sub_activity_nodes = false;
  return o;
}
ModelOptions ModelOptions::sub_activity_only() {
  ModelOptions o;
  o.object_nodes = false;
  return o;
}
ModelOptions ModelOptions::no_temporal() {
  ModelOptions o;
  o.temporal_edges = false;
  return o;
}
ModelOptions ModelOptions::no_object_object() {
  ModelOptions o;
  o.object_object_edges = false;
  return o;
}

namespace {
const std::vector<std::pair<std::string, ModelOptions>>& named() {
  static const std::vector<std::pair<std::string, ModelOptions>> all = {
      {"full", ModelOptions::full()},
      {"nodes_only", ModelOptions::nodes_only()},
      {"object_only", ModelOptions::object_only()},
      {"sub_activity_only", ModelOptions::sub_activity_only()},
      {"no_temporal", ModelOptions::no_temporal()},
      {"no_object_object", ModelOptions::no_object_object()}};
  return all;
}
}  // namespace

std::string ModelOptions::name() const {
  for (const auto& [n, o] : named())
    if (o == *this) return n;
  std::string s;
  auto add = [&](bool on, const char* what) {
    if (!on) return;
    if (!s.empty()) s += '+';
    s += what;
  };
  add(object_nodes, "objects");
  add(sub_activity_nodes, "sub_activities");
  add(has_object_object(), "object_object");
  add(has_object_sub_activity(), "object_sub_activity");
  add(has_temporal_object() || has_temporal_sub_activity(), "temporal");
  return s.empty() ? "empty" : s;
}

ModelOptions ModelOptions::from_name(const std::string& name) {
  std::string list;
  for (const auto& [n, o] : named()) {
    if (n == name) return o;
    list += (list.empty() ? "" : ", ") + n;
  }
  throw std::invalid_argument("unknown model variant '" + name + "' (known: " + list + ")");
}

}  // namespace afford::mrf
