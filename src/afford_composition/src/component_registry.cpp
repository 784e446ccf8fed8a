#include "afford_composition/component.hpp"

namespace afford::composition {

ComponentRegistry& ComponentRegistry::instance() {
  static ComponentRegistry r;
  return r;
}
void ComponentRegistry::add(const std::string& class_name, NodeFactory factory) {
  std::lock_guard<std::mutex> lock(mutex_);
  factories_[class_name] = std::move(factory);
}
NodeFactory ComponentRegistry::find(const std::string& class_name) const {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = factories_.find(class_name);
  return it == factories_.end() ? NodeFactory() : it->second;
}
std::vector<std::string> ComponentRegistry::classes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::vector<std::string> out;
  for (const auto& [k, v] : factories_) out.push_back(k);
  return out;
}

}  // namespace afford::composition
