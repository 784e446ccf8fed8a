// Bring-up time of a 5-component pipeline (bringup/pipeline5.yaml): from starting the launcher
// (container process, five LoadNode calls, manager process) until the lifecycle manager's
// is_active answers true, i.e. every component configured and activated in order with its bond
// formed. Prints each run and the median against the 1 s goal (ratio < 1 meets it).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <thread>
#include <vector>

#include "afford_launch/launcher.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_runtime/node.hpp"

using namespace std::chrono_literals;

int main(int argc, char** argv) {
  const int runs = argc > 1 ? std::atoi(argv[1]) : 3;
  constexpr int kDomain = 74;
  afford::runtime::Context::Options o;
  o.domain_id = kDomain;
  auto ctx = afford::runtime::Context::create(o);
  auto node = std::make_shared<afford::runtime::Node>(ctx, "bench_bringup");
  auto is_active = node->create_client<std_srvs::srv::Trigger>("/pipeline_manager/is_active");
  const auto desc = afford::launch::load_launch_file(std::string(AFFORD_BRINGUP_DIR) + "/pipeline5.yaml");
  std::vector<double> times;
  for (int r = 0; r < runs; ++r) {
    const auto t0 = std::chrono::steady_clock::now();
    afford::launch::Launcher l(desc, [](const std::string&) {});
    l.start(kDomain);
    bool up = false;
    while (!up && std::chrono::steady_clock::now() - t0 < 60s) {
      if (!is_active->wait_for_service(100ms)) continue;
      auto reply = is_active->call(std_srvs::srv::Trigger_Request(), 1s);
      up = reply && reply->success();
      if (!up) std::this_thread::sleep_for(5ms);
    }
    const double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("run %d: %s after %.3f s\n", r + 1, up ? "active" : "NOT active", s);
    if (up) times.push_back(s);
    l.stop();
  }
  if (times.empty()) return 1;
  std::sort(times.begin(), times.end());
  const double median = times[times.size() / 2];
  std::printf("bring-up of 5 components: median %.3f s over %zu runs; ratio to the 1 s goal: %.2f\n",
              median, times.size(), median / 1.0);
  return 0;
}
