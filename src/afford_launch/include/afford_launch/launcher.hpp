// Runs a LaunchDescription: starts the containers, loads their components (LoadNode), starts the
// lifecycle managers and plain processes, supervises them, and tears everything down.
//
// Order: every process is started at once (containers, plain processes, lifecycle managers: a
// manager waits for its nodes' services, see lifecycle_manager.hpp), then the components are
// loaded: all containers are discovered in parallel and all LoadNode requests sent at once (a
// container serves them in file order). Every child runs in its own process group. Tear-down (stop(), or SIGINT/SIGTERM to
// the launcher) goes in reverse start order: SIGINT to each group, up to `grace` for it to exit,
// then SIGKILL; no child is left behind. A child that exits on its own is reported; with
// `respawn: true` a plain process is restarted, and a container too, its components then loaded
// again (its lifecycle manager, through the bonds, resets and brings them back up); with `on_exit: shutdown` its exit ends
// supervise() and exit_code() is its status (the launch then stops the rest as on Ctrl-C).
#pragma once

#include <sys/types.h>

#include <atomic>
#include <chrono>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "afford_launch/launch_file.hpp"

namespace afford::launch {

// Where programs are looked up: $PATH and <prefix>/bin of every prefix the component index uses.
std::string find_executable(const std::string& name);

class Launcher {
 public:
  struct Child {
    std::string name;
    std::vector<std::string> argv;
    pid_t pid = -1;
    bool respawn = false;
    bool shutdown_on_exit = false;
    int container = -1;  // index into the description's containers; -1 for other processes
  };
  explicit Launcher(LaunchDescription d, std::function<void(const std::string&)> log = {});
  ~Launcher();  // stop()

  // Starts everything; throws std::runtime_error naming what failed (after stopping what was
  // started). `domain_id` >= 0 sets ROS_DOMAIN_ID for the children.
  void start(int domain_id = -1);
  // Supervises until stop_requested() (set by the signal handler or request_stop()).
  void supervise();
  void request_stop() { stop_ = true; }
  bool stop_requested() const { return stop_; }
  void stop(std::chrono::milliseconds grace = std::chrono::milliseconds(5000));
  // The status the launch should end with: that of the on_exit: shutdown process that ended it
  // (its exit code, or 128 + the signal that killed it), else 0.
  int exit_code() const { return exit_code_; }
  // What start() started. supervise() updates it (a pid goes to -1, a respawn gets a new one)
  // without a lock: read it before supervise() runs or after it has returned.
  const std::vector<Child>& children() const { return children_; }

 private:
  pid_t spawn(Child& c);
  // The components of every container, or only of container `only` (after its respawn).
  void load_components(int only = -1);
  void say(const std::string& m) const;

  LaunchDescription d_;
  std::function<void(const std::string&)> log_;
  std::vector<Child> children_;
  std::atomic<bool> stop_{false};
  int exit_code_ = 0;
};

}  // namespace afford::launch
