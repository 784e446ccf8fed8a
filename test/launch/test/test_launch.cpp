// The launch test of issue 5: `afford_launch bringup/talker_listener.yaml` starts a container
// with the example talker and listener and a lifecycle manager; both reach Active, talker first
// (node_names order); messages flow on the remapped topic; SIGINT ends it with exit code 0 and
// none of the processes it started is left.
#include <gtest/gtest.h>
#include <signal.h>
#include <std_msgs/msg/String.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <regex>
#include <sstream>
#include <thread>

#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_lifecycle/state_machine.hpp"
#include "afford_runtime/node.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;

namespace {
constexpr int kDomain = 73;
using afford::testing::wait_until;
std::string slurp(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}
}  // namespace

TEST(Launch, TalkerListenerComeUpInOrderTalkAndStopCleanlyOnSigint) {
  afford::runtime::Context::Options o;
  o.domain_id = kDomain;
  auto ctx = afford::runtime::Context::create(o);
  auto node = std::make_shared<afford::runtime::Node>(ctx, "launch_test_observer");
  std::mutex m;
  std::map<std::string, Clock::time_point> active_at;
  std::atomic<int> words{0};
  afford::runtime::SubscriptionOptions so;
  so.on_listener_thread = true;
  std::vector<std::shared_ptr<void>> subs;
  for (const std::string n : {"talker", "listener"}) {
    subs.push_back(node->create_subscription<lifecycle_msgs::msg::TransitionEvent>(
        "/" + n + "/transition_event", afford::runtime::QoS(10),
        [&, n](const lifecycle_msgs::msg::TransitionEvent& e) {
          if (e.goal_state().id() != afford::lifecycle::state::kActive) return;
          std::lock_guard<std::mutex> lock(m);
          active_at.emplace(n, Clock::now());
        },
        so));
  }
  subs.push_back(node->create_subscription<std_msgs::msg::String>(
      "/words", afford::runtime::QoS(10),
      [&](const std_msgs::msg::String&) { ++words; }, so));

  const std::string log = "/tmp/afford_launch_test_" + std::to_string(getpid()) + ".log";
  const pid_t launcher = fork();
  ASSERT_GE(launcher, 0);
  if (launcher == 0) {
    freopen(log.c_str(), "w", stderr);
    const std::string file = std::string(AFFORD_BRINGUP_DIR) + "/talker_listener.yaml";
    execl(AFFORD_LAUNCH_BIN, AFFORD_LAUNCH_BIN, file.c_str(), "--domain", std::to_string(kDomain).c_str(),
          nullptr);
    _exit(127);
  }
  const bool both_active = wait_until([&] {
    std::lock_guard<std::mutex> lock(m);
    return active_at.size() == 2;
  }, 45s);
  const bool talked = both_active && wait_until([&] { return words >= 3; }, 10s);

  ASSERT_EQ(kill(launcher, SIGINT), 0);
  int status = -1;
  const bool exited = wait_until([&] { return waitpid(launcher, &status, WNOHANG) == launcher; }, 20s);
  if (!exited) {
    kill(launcher, SIGKILL);
    waitpid(launcher, &status, 0);
  }
  const std::string out = slurp(log);
  std::remove(log.c_str());
  EXPECT_TRUE(both_active) << out;
  EXPECT_TRUE(talked) << "messages: " << words << "\n" << out;
  if (both_active) {
    std::lock_guard<std::mutex> lock(m);
    EXPECT_LT(active_at.at("talker"), active_at.at("listener"));
  }
  ASSERT_TRUE(exited) << out;
  EXPECT_TRUE(WIFEXITED(status) && WEXITSTATUS(status) == 0) << out;
  // Every child the launcher reported starting is gone.
  std::regex started(R"(started (\S+) \[pid (\d+)\])");
  int children = 0;
  for (std::sregex_iterator it(out.begin(), out.end(), started), end; it != end; ++it) {
    ++children;
    const pid_t pid = std::stoi((*it)[2]);
    EXPECT_NE(kill(pid, 0), 0) << (*it)[1] << " [pid " << pid << "] is still running";
  }
  EXPECT_EQ(children, 2) << out;  // the container and the manager
}
