// Bring-up time of a 5-component pipeline (bringup/pipeline5.yaml).
//
//   bench_bringup [RUNS (default 5)] [--phases]
//
// Measured, from outside, from the moment the launcher is constructed (nothing of the pipeline
// exists yet: the container and manager processes, their DDS participants, the five components
// and the launcher's own participant are all created inside the interval) until
//   active:    this observer has received, for every node in the manager's node_names, the
//              transition_event whose goal is Active (the headline figure), and
//   is_active: the lifecycle manager's is_active service answers true (also every bond formed).
// is_active is later mostly by discovery: the manager process is new, this observer is not,
// and Fast DDS 2.9 often takes 1-3 s before the two have matched each other's service
// endpoints (its SEDP repairs every 1 s). Made beforehand, as by any outside tool: this
// observer's participant, its transition_event readers and its is_active client.
//
// --phases prints, per run, when each process was started and each component loaded,
// configured and active (ms after the start). ROS_DOMAIN_ID picks the domain (default 74).
// Prints each run, median and maximum of both figures against the 1 s goal, and the load
// average before and after.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <mutex>
#include <string>
#include <thread>
#include <vector>

#include "afford_launch/launcher.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/node.hpp"

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {

std::string load_average() {
  std::ifstream in("/proc/loadavg");
  std::string one, five, fifteen;
  in >> one >> five >> fifteen;
  return one + " " + five + " " + fifteen;
}

// What happened when during one run, in ms after its start.
class Timeline {
 public:
  void mark(const std::string& what, Clock::time_point t0) {
    const double ms = std::chrono::duration<double, std::milli>(Clock::now() - t0).count();
    std::lock_guard<std::mutex> lock(m_);
    events_.emplace_back(ms, what);
  }
  void print() {
    std::lock_guard<std::mutex> lock(m_);
    std::sort(events_.begin(), events_.end());
    for (const auto& [ms, what] : events_) std::printf("  %8.1f ms  %s\n", ms, what.c_str());
  }

 private:
  std::mutex m_;
  std::vector<std::pair<double, std::string>> events_;
};

}  // namespace

int main(int argc, char** argv) {
  int runs = 5;
  bool phases = false;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--phases")) {
      phases = true;
    } else if (std::atoi(argv[i]) > 0) {
      runs = std::atoi(argv[i]);
    } else {
      std::fprintf(stderr, "bench_bringup: '%s' is neither a run count nor --phases\n", argv[i]);
      return 2;
    }
  }
  const char* env = std::getenv("ROS_DOMAIN_ID");
  const int domain = env && *env ? std::atoi(env) : 74;
  afford::runtime::Context::Options o;
  o.domain_id = domain;
  auto ctx = afford::runtime::Context::create(o);
  auto node = std::make_shared<afford::runtime::Node>(ctx, "bench_bringup");
  const auto desc = afford::launch::load_launch_file(std::string(AFFORD_BRINGUP_DIR) + "/pipeline5.yaml");
  if (desc.managers.size() != 1) {
    std::fprintf(stderr, "bench_bringup: %s must have exactly one lifecycle_manager\n", desc.path.c_str());
    return 2;
  }
  const auto& manager = desc.managers.front();
  auto is_active = node->create_client<std_srvs::srv::Trigger>(
      afford::runtime::fully_qualified_node_name(manager.name_space, manager.name) + "/is_active");

  const auto names = manager.parameters.at("node_names").get<std::vector<std::string>>();
  // Written by the transition_event callbacks (listener threads), read by the run loop.
  std::mutex m;
  Timeline* timeline = nullptr;  // the current run's
  Clock::time_point t0;
  std::map<std::string, Clock::time_point> active_at;
  afford::runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  std::vector<std::shared_ptr<void>> subs;
  for (const auto& n : names) {
    subs.push_back(node->create_subscription<lifecycle_msgs::msg::TransitionEvent>(
        "/" + n + "/transition_event", afford::runtime::QoS(10),
        [&, n](const lifecycle_msgs::msg::TransitionEvent& e) {
          using afford::lifecycle::state::kActive;
          using afford::lifecycle::state::kInactive;
          const auto goal = e.goal_state().id();
          if (goal != kInactive && goal != kActive) return;
          std::lock_guard<std::mutex> lock(m);
          if (!timeline) return;
          timeline->mark(n + (goal == kActive ? " active" : " configured"), t0);
          if (goal == kActive) active_at.emplace(n, Clock::now());
        },
        so));
  }

  const std::string load_before = load_average();
  std::vector<double> actives, is_actives;
  for (int r = 0; r < runs; ++r) {
    Timeline tl;
    {
      std::lock_guard<std::mutex> lock(m);
      active_at.clear();
      t0 = Clock::now();
      timeline = &tl;
    }
    afford::launch::Launcher l(desc, [&](const std::string& msg) {
      tl.mark("launch: " + msg.substr(0, msg.find(" [pid")), t0);
    });
    l.start(domain);
    bool up = false, seen = false, answered = false;
    while (!up && Clock::now() - t0 < 60s) {
      if (!is_active->wait_for_service(100ms)) continue;
      if (!seen) tl.mark("is_active service discovered", t0);
      seen = true;
      // The manager answers in a few ms; a reply sent before the manager has discovered our
      // reply reader is lost, so ask again soon.
      auto reply = is_active->call(std_srvs::srv::Trigger_Request(), 250ms);
      up = reply && reply->success();
      if (reply && !answered) tl.mark("is_active answers (first reply)", t0);
      answered = answered || reply;
      if (!up) std::this_thread::sleep_for(2ms);
    }
    const double is_active_s = std::chrono::duration<double>(Clock::now() - t0).count();
    tl.mark("is_active answers true", t0);
    double active_s = -1;
    {
      std::lock_guard<std::mutex> lock(m);
      timeline = nullptr;
      if (active_at.size() == names.size()) {
        Clock::time_point last = t0;
        for (const auto& [n, t] : active_at) last = std::max(last, t);
        active_s = std::chrono::duration<double>(last - t0).count();
      }
    }
    if (!up) {
      std::printf("run %d: is_active NOT true after %.1f s\n", r + 1, is_active_s);
    } else if (active_s < 0) {
      // A transition_event sent before our reader matched its writer is not seen.
      std::printf("run %d: is_active after %.3f s; an Active transition_event was missed, so "
                  "this run counts its is_active time as its active time\n", r + 1, is_active_s);
      active_s = is_active_s;
    } else {
      std::printf("run %d: all %zu active after %.3f s, is_active after %.3f s\n", r + 1,
                  names.size(), active_s, is_active_s);
    }
    if (phases) {
      tl.print();
      // The children's own log lines carry wall-clock stamps: this lines them up.
      std::printf("  (run %d started at %.6f s since the epoch)\n", r + 1, std::chrono::duration<double>(
          std::chrono::system_clock::now().time_since_epoch() - (Clock::now() - t0)).count());
    }
    if (up) {
      actives.push_back(active_s);
      is_actives.push_back(is_active_s);
    }
    l.stop();
    std::fflush(stdout);
  }
  if (actives.size() != static_cast<size_t>(runs)) {
    std::printf("%zu of %d runs did not come up within 60 s\n", runs - actives.size(), runs);
    return 1;
  }
  auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : (v[v.size() / 2 - 1] + v[v.size() / 2]) / 2;
  };
  const double med = median(actives);
  std::printf("bring-up of %zu components, N=%zu: all active median %.3f s, max %.3f s (goal 1 s: %s); "
              "is_active median %.3f s, max %.3f s; load average %s before, %s after\n",
              names.size(), actives.size(), med, *std::max_element(actives.begin(), actives.end()),
              med < 1.0 ? "met" : "NOT met", median(is_actives),
              *std::max_element(is_actives.begin(), is_actives.end()), load_before.c_str(),
              load_average().c_str());
  return 0;
}
