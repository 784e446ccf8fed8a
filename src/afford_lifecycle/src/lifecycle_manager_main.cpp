// afford_lifecycle_manager: a LifecycleManager process. Parameters come from --ros-args
// (-p node_names:="[a, b]" -p autostart:=true, or --params-file FILE).
#include <iostream>

#include "afford_lifecycle/lifecycle_manager.hpp"
#include "afford_runtime/executor.hpp"

int main(int argc, char** argv) {
  try {
    auto ctx = afford::runtime::Context::create(argc, argv);
    auto manager = std::make_shared<afford::lifecycle::LifecycleManager>(ctx);
    afford::runtime::MultiThreadedExecutor exec(ctx, 2);
    exec.add_node(manager);
    exec.spin();
    // Ctrl-C: leave the managed nodes as they are (as nav2's manager does); each process tears
    // itself down on its own SIGINT.
  } catch (const std::exception& e) {
    std::cerr << "afford_lifecycle_manager: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
