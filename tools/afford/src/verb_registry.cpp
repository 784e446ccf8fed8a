#include "verb_registry.hpp"

namespace afford::cli {

std::vector<Verb>& verbs() {
  static std::vector<Verb> all;  // function-local: safe from static initialisation order
  return all;
}

}  // namespace afford::cli
