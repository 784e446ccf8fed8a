#include "afford_launch/run.hpp"

#include <signal.h>

#include <iostream>

#include "afford_launch/launcher.hpp"

namespace afford::launch {

namespace {
Launcher* g_launcher = nullptr;
extern "C" void on_stop_signal(int) {
  if (g_launcher) g_launcher->request_stop();  // an atomic store: async-signal-safe
}
}  // namespace

int run_launch_file(const std::string& file, const std::vector<std::string>& arguments, int domain_id) {
  LaunchDescription d;
  try {
    d = load_launch_file(file, parse_launch_arguments(arguments));
  } catch (const std::exception& e) {
    throw RunError(2, e.what());
  }
  Launcher l(std::move(d));
  g_launcher = &l;
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
  try {
    l.start(domain_id);
  } catch (const std::exception& e) {
    g_launcher = nullptr;
    throw RunError(1, e.what());
  }
  std::cerr << "[launch] all started; Ctrl-C to stop\n";
  l.supervise();
  l.stop();
  g_launcher = nullptr;
  return l.exit_code();
}

}  // namespace afford::launch
