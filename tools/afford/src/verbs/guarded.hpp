// Shared by the graph verbs (topic, param, service, node): run a verb's body and turn a library
// error into the CLI's exit status 1 with its message (an ExitError passes through unchanged).
#pragma once

#include <exception>

#include "verb_registry.hpp"

namespace afford::cli {

template <class F>
void guarded(F&& f) {
  try {
    f();
  } catch (const ExitError&) {
    throw;
  } catch (const std::exception& e) {
    throw ExitError{1, e.what()};
  }
}

}  // namespace afford::cli
