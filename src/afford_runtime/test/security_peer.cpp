// A separate process for test_runtime_security: an afford node whose participant is configured
// from the environment alone (ROS_SECURITY_*, ROS_DOMAIN_ID), as any afford program's is.
//   security_peer TOPIC [--ros-args ...]   publishes "sample <n>" on TOPIC every 50 ms until
//                                          SIGTERM; says "secured=<0|1>" once the node exists.
// Exits 1 with the error on stderr when the context cannot be made (Enforce, missing files).
#include <chrono>
#include <cstdio>
#include <string>

#include <std_msgs/msg/String.h>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: security_peer TOPIC [--ros-args ...]\n");
    return 2;
  }
  try {
    auto ctx = afford::runtime::Context::create(argc - 1, argv + 1);
    auto node = std::make_shared<afford::runtime::Node>(ctx, "security_peer");
    auto pub = node->create_publisher<std_msgs::msg::String>(argv[1], afford::runtime::QoS(10));
    std::printf("secured=%d enclave=%s\n", ctx->secured() ? 1 : 0, ctx->enclave().c_str());
    std::fflush(stdout);
    int n = 0;
    auto timer = node->create_wall_timer(std::chrono::milliseconds(50), [&] {
      std_msgs::msg::String m;
      m.data("sample " + std::to_string(n++));
      pub->publish(m);
    });
    afford::runtime::SingleThreadedExecutor exec(ctx);
    exec.add_node(node);
    exec.spin();
  } catch (const std::exception& e) {
    std::fprintf(stderr, "security_peer: %s\n", e.what());
    return 1;
  }
  return 0;
}
