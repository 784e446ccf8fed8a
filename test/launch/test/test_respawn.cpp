// A container killed with SIGKILL while its component is Active, under `afford_launch` with the
// container's `respawn: true` (issue 17, faults): the lifecycle manager (its own process) notices
// through the bond — the time from the kill to its "SERVER talker IS DOWN" line is measured
// against bond_timeout — resets, the launcher starts the container again and loads its
// component, and the manager brings it back to Active (measured from the kill, seen on the
// component's transition_event). Everything runs over UDP on loopback: Fast DDS 2.9 does not
// recover the shared-memory port of a killed process (afford_lifecycle/README.md).
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/node.hpp"
#include "afford_test_support/temp_dir.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {
constexpr int kDomain = 80;
constexpr double kBondTimeout = 1.0;
// The manager checks its bonds every 20 ms; its line reaches the log through the launcher's
// stderr, which this test reads every 5 ms; on a loaded 2-core CI machine a process may wait
// some 100 ms for a core. 0.5 s covers those with room; a detection that took a second
// bond_timeout (a missed check) still fails.
constexpr double kDetectionMargin = 0.5;
// Back to Active: 0.5 s before the launcher respawns, the container's start and discovery, the
// LoadNode round trip, the manager's respawn check (every 1 s), configure and activate.
constexpr double kBackWithin = 15.0;

std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

const char* kLaunchFile = R"(launch:
  - container:
      name: respawn_container
      respawn: true
      components:
        - package: afford_composition
          plugin: afford_composition::Talker
          name: talker
  - lifecycle_manager:
      name: respawn_manager
      node_names: [talker]
      autostart: true
      bond_timeout: 1.0
      bond_respawn_max_duration: 20.0
)";
}  // namespace

TEST(Respawn, SigkilledContainerIsDetectedWithinBondTimeoutAndBroughtBackActive) {
  setenv("FASTRTPS_DEFAULT_PROFILES_FILE", AFFORD_UDP_ONLY_PROFILE, 1);
  afford::testing::TempDir dir("afford_respawn");
  const auto launch_file = dir.write("respawn.yaml", kLaunchFile);
  afford::runtime::Context::Options o;
  o.domain_id = kDomain;
  auto ctx = afford::runtime::Context::create(o);
  auto node = std::make_shared<afford::runtime::Node>(ctx, "respawn_test_observer");
  std::mutex m;
  std::vector<Clock::time_point> active_at;
  afford::runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto sub = node->create_subscription<lifecycle_msgs::msg::TransitionEvent>(
      "/talker/transition_event", afford::runtime::QoS(10),
      [&](const lifecycle_msgs::msg::TransitionEvent& e) {
        if (e.goal_state().id() != afford::lifecycle::state::kActive) return;
        std::lock_guard<std::mutex> lock(m);
        active_at.push_back(Clock::now());
      },
      so);
  auto actives = [&] {
    std::lock_guard<std::mutex> lock(m);
    return active_at.size();
  };

  const std::string log = (dir / "launch.log").string();
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    freopen(log.c_str(), "w", stderr);
    execl(AFFORD_LAUNCH_BIN, AFFORD_LAUNCH_BIN, launch_file.c_str(), "--domain",
          std::to_string(kDomain).c_str(), nullptr);
    _exit(127);
  }
  struct Stop {
    pid_t pid;
    ~Stop() {
      if (pid <= 0) return;
      kill(pid, SIGINT);
      for (int i = 0; i < 200 && waitpid(pid, nullptr, WNOHANG) != pid; ++i)
        std::this_thread::sleep_for(50ms);
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, WNOHANG);
    }
  } stop{launcher};
  ASSERT_TRUE(afford::testing::wait_until([&] { return actives() >= 1; }, 45s)) << slurp(log);

  std::smatch pid;
  std::string out = slurp(log);
  ASSERT_TRUE(std::regex_search(out, pid, std::regex(R"(started respawn_container \[pid (\d+)\])"))) << out;
  const pid_t container = std::stoi(pid[1]);
  std::this_thread::sleep_for(300ms);  // a few heartbeats: the bond is formed and beating

  const auto killed_at = Clock::now();
  ASSERT_EQ(kill(container, SIGKILL), 0);
  Clock::time_point noticed_at{};
  ASSERT_TRUE(afford::testing::wait_until([&] {
    if (slurp(log).find("SERVER talker IS DOWN") == std::string::npos) return false;
    noticed_at = Clock::now();
    return true;
  }, 10s)) << slurp(log);
  const double noticed = std::chrono::duration<double>(noticed_at - killed_at).count();
  ASSERT_TRUE(afford::testing::wait_until([&] { return actives() >= 2; }, 30s)) << slurp(log);
  const double back = [&] {
    std::lock_guard<std::mutex> lock(m);
    return std::chrono::duration<double>(active_at.back() - killed_at).count();
  }();
  out = slurp(log);
  std::printf("[ measured ] bond_timeout %.1f s: SIGKILL noticed after %.3f s, Active again after %.3f s\n",
              kBondTimeout, noticed, back);
  // Silence is declared after bond_timeout; the last heartbeat may have been up to one
  // heartbeat period (0.1 s) before the kill.
  EXPECT_GE(noticed, kBondTimeout - 0.15) << out;
  EXPECT_LE(noticed, kBondTimeout + kDetectionMargin) << out;
  EXPECT_LE(back, kBackWithin) << out;
  EXPECT_NE(out.find("process respawn_container"), std::string::npos) << out;
  const std::regex loaded("loaded afford_composition::Talker");
  EXPECT_EQ(std::distance(std::sregex_iterator(out.begin(), out.end(), loaded), std::sregex_iterator()), 2)
      << "loaded at start and after the respawn:\n" << out;
  EXPECT_EQ(out.find("could not load its components"), std::string::npos) << out;

  ASSERT_EQ(kill(launcher, SIGINT), 0);
  int status = -1;
  ASSERT_TRUE(afford::testing::wait_until([&] { return waitpid(launcher, &status, WNOHANG) == launcher; }, 20s));
  stop.pid = -1;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << slurp(log);
}
