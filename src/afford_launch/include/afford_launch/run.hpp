// The one way a launch file is run from a command line, shared by `afford launch` and the
// `afford_launch` executable (both are only argument parsing in front of run_launch_file()):
// load the file with its name:=value arguments, start everything, supervise until SIGINT/SIGTERM
// or the exit of an on_exit: shutdown process, stop everything in reverse order.
#pragma once

#include <stdexcept>
#include <string>
#include <vector>

namespace afford::launch {

// A launch that could not run: `exit_code` 2 when the file or its arguments cannot be used, 1
// when starting failed (what was started is stopped again).
struct RunError : std::runtime_error {
  RunError(int code, const std::string& what) : std::runtime_error(what), exit_code(code) {}
  int exit_code;
};

// Runs `file` to its end and returns the status the launch ends with (Launcher::exit_code()).
// `domain_id` >= 0 sets ROS_DOMAIN_ID for the children. Installs SIGINT and SIGTERM handlers
// that stop the launch while it runs.
int run_launch_file(const std::string& file, const std::vector<std::string>& arguments, int domain_id = -1);

}  // namespace afford::launch
