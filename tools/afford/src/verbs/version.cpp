// `afford version`: the version and what this build was made with, for bug reports.
#include <iostream>

#include "verb_registry.hpp"

namespace version_verb {

void add_version(CLI::App& root) {
  auto* cmd = root.add_subcommand("version", "Print the afford version and build facts");
  cmd->callback([] {
    std::cout << "afford " << AFFORD_VERSION << "\n"
              << "C++ standard " << __cplusplus << ", compiler " << __VERSION__ << "\n";
  });
}

AFFORD_REGISTER_VERB("version", add_version);

}  // namespace version_verb
