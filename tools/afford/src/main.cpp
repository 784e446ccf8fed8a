// afford: one command, many verbs. `afford --help` lists them; `afford VERB --help` explains one.
#include <algorithm>
#include <exception>
#include <iostream>

#include "verb_registry.hpp"

int main(int argc, char** argv) {
  CLI::App app{
      "afford: understand human activities and object affordances from RGB-D video, and help.\n"
      "Offline jobs (evaluate, train, label, bench, ...) and runtime tools (topic, node, ...)."};
  app.set_version_flag("--version", std::string("afford ") + AFFORD_VERSION);
  app.require_subcommand(1);
  auto& all = afford::cli::verbs();
  std::sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  for (auto& verb : all) verb.add(app);
  if (argc > 1 && argv[1][0] != '-' &&
      std::none_of(all.begin(), all.end(), [&](const auto& v) { return v.name == argv[1]; })) {
    std::cerr << "afford: unknown command '" << argv[1] << "'; run 'afford --help' for the list\n";
    return 2;
  }
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const afford::cli::ExitError& e) {
    if (!e.message.empty()) std::cerr << "afford: " << e.message << "\n";
    return e.code;
  } catch (const std::exception& e) {
    std::cerr << "afford: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
