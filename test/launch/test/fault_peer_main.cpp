// The other process of the DDS fault tests (test_dds_faults.cpp), on std_msgs/String:
//   fault_peer publish TOPIC LEASE_MS HZ     RELIABLE writer with AUTOMATIC liveliness of
//                                            LEASE_MS, publishing "N" at HZ until killed
//                                            (prints "ready" once matched)
//   fault_peer stall TOPIC DEPTH STALL_MS    RELIABLE KEEP_LAST DEPTH reader that takes nothing
//                                            for STALL_MS (no executor spins), then takes what
//                                            waits and prints "waiting K first F last L"
//                                            (K samples, numbered F to L)
#include <std_msgs/msg/String.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <thread>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"

namespace rt = afford::runtime;
using std_msgs::msg::String;

int main(int argc, char** argv) {
  if (argc != 5) {
    std::fprintf(stderr, "usage: fault_peer publish TOPIC LEASE_MS HZ | stall TOPIC DEPTH STALL_MS\n");
    return 2;
  }
  const std::string mode = argv[1], topic = argv[2];
  const long a = std::atol(argv[3]), b = std::atol(argv[4]);
  rt::Context::Options co;
  co.install_signal_handlers = true;
  auto ctx = rt::Context::create(co);
  rt::NodeOptions no;
  no.start_parameter_services = false;
  no.start_parameter_event_publisher = false;
  auto node = std::make_shared<rt::Node>(ctx, "fault_peer_" + mode, no);
  if (mode == "publish") {
    auto qos = rt::QoS(10).reliable().set_liveliness(rt::Liveliness::Automatic, std::chrono::milliseconds(a));
    auto pub = node->create_publisher<String>(topic, qos);
    String m;
    bool said = false;
    for (long n = 0; ctx->ok(); ++n) {
      m.data(std::to_string(n));
      pub->publish(m);
      if (!said && pub->subscription_count() > 0) {
        std::printf("ready\n");
        std::fflush(stdout);
        said = true;
      }
      std::this_thread::sleep_for(std::chrono::microseconds(1000000 / b));
    }
    return 0;
  }
  if (mode == "stall") {
    rt::SubscriptionOptions so;
    so.executor_thread_only = true;  // nothing runs until an executor spins: the reader stops taking
    long count = 0, first = -1, last = -1;
    auto sub = node->create_subscription<String>(
        topic, rt::QoS(static_cast<size_t>(a)).reliable(),
        [&](const String& m) {
          const long n = std::atol(m.data().c_str());
          if (first < 0) first = n;
          last = n;
          ++count;
        },
        so);
    std::printf("ready\n");
    std::fflush(stdout);
    std::this_thread::sleep_for(std::chrono::milliseconds(b));
    rt::SingleThreadedExecutor ex(ctx);
    ex.add_node(node);
    // What the history held (the test has stopped publishing): until 300 ms bring nothing.
    while (ex.spin_once(std::chrono::milliseconds(300))) {
    }
    std::printf("waiting %ld first %ld last %ld\n", count, first, last);
    std::fflush(stdout);
    return 0;
  }
  std::fprintf(stderr, "fault_peer: unknown mode '%s'\n", mode.c_str());
  return 2;
}
