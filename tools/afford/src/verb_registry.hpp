// Verbs of the `afford` command register themselves here, so adding one touches only its own
// file (and the source list in CMakeLists.txt). A verb adds its subcommand to the root app.
// The afford executable is a unity build (several verb files compiled as one translation unit:
// each verb file costs seconds of CLI11 code alone), so a verb keeps its file-local code in a
// namespace of its own, `<file>_verb` (as verbs/version.cpp), not in an anonymous namespace.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

namespace afford::cli {

struct Verb {
  std::string name;
  std::function<void(CLI::App& root)> add;
};

std::vector<Verb>& verbs();

struct RegisterVerb {
  RegisterVerb(std::string name, std::function<void(CLI::App&)> add) {
    verbs().push_back({std::move(name), std::move(add)});
  }
};

// Thrown by a verb to end with this exit code after printing its message to stderr.
struct ExitError {
  int code;
  std::string message;
};

}  // namespace afford::cli

#define AFFORD_CLI_CONCAT_(a, b) a##b
#define AFFORD_CLI_CONCAT(a, b) AFFORD_CLI_CONCAT_(a, b)
#define AFFORD_REGISTER_VERB(name, fn) \
  static const ::afford::cli::RegisterVerb AFFORD_CLI_CONCAT(afford_verb_, __COUNTER__){name, fn}
