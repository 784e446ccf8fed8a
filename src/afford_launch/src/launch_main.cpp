// afford_launch FILE [--domain N] [name:=value ...]: runs a YAML launch file until Ctrl-C
// (SIGINT), SIGTERM or the exit of an on_exit: shutdown process, then tears everything down (see
// launcher.hpp) and exits with that process's status. `afford launch` is the same front end.
#include <signal.h>

#include <cstring>
#include <iostream>
#include <string>
#include <vector>

#include "afford_launch/launcher.hpp"

namespace {
afford::launch::Launcher* g_launcher = nullptr;
extern "C" void on_signal(int) {
  if (g_launcher) g_launcher->request_stop();  // an atomic store: async-signal-safe
}
}  // namespace

int main(int argc, char** argv) {
  if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h")) {
    std::cout << "usage: afford_launch FILE [--domain N] [name:=value ...]\n"
                 "Starts the containers, components, lifecycle managers and processes of a YAML\n"
                 "launch file, supervises them, and stops them all on Ctrl-C.\n";
    return argc < 2 ? 2 : 0;
  }
  int domain = -1;
  std::vector<std::string> words;
  for (int i = 2; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--domain") && i + 1 < argc) domain = std::atoi(argv[++i]);
    else words.push_back(argv[i]);
  }
  int code = 0;
  try {
    afford::launch::Launcher l(
        afford::launch::load_launch_file(argv[1], afford::launch::parse_launch_arguments(words)));
    g_launcher = &l;
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
    l.start(domain);
    l.supervise();
    l.stop();
    code = l.exit_code();
    g_launcher = nullptr;
  } catch (const std::exception& e) {
    std::cerr << "afford_launch: " << e.what() << "\n";
    return 1;
  }
  return code;
}
