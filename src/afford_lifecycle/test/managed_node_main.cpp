// A process with one LifecycleNode named argv[1] (test helper: the manager's bond test kills it
// with SIGKILL). Its domain comes from ROS_DOMAIN_ID.
#include "afford_lifecycle/lifecycle_node.hpp"
#include "afford_runtime/executor.hpp"

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  auto ctx = afford::runtime::Context::create(argc - 1, argv + 1);
  auto node = std::make_shared<afford::lifecycle::LifecycleNode>(ctx, argv[1]);
  afford::runtime::SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  exec.spin();
  return 0;
}
