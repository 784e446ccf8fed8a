// Two robots on one machine: network namespaces afford_n1 and afford_n2 joined by a veth pair,
// each with a /dev/shm of its own. `afford launch bringup/talker_listener.yaml` runs on n1.
//   - With FASTRTPS_DEFAULT_PROFILES_FILE=config/fastdds_network.xml (the README's one setting,
//     nothing else), n2 receives the talker's samples (`afford topic echo`), reads its lifecycle
//     state (`afford lifecycle get`), lists its parameters (`afford param list`), and a Cyclone DDS
//     participant on n2 receives the samples too: all over UDP across the veth.
//   - With the default profile, the talker still talks on n1 itself, and nothing reaches n2.
//   - With no profile and ROS_STATIC_PEERS naming the other host on each, they connect too.
// Skips with a message when namespaces cannot be made (not root, no `ip`).
#include <gtest/gtest.h>

#include <regex>

#include "netns.hpp"

using namespace afford::network_test;

namespace {

const NamespacePair::Names kNames{"afford_n1", "afford_n2", "afford_v1", "afford_v2", "10.213.77.1",
                                  "10.213.77.2"};
constexpr const char* kNetworkProfile = "config/fastdds_network.xml";  // relative, as the README says

// The environment of every process: the domain, and none of the developer's own discovery settings.
std::map<std::string, std::string> environment(int domain, const std::string& profiles_file) {
  return {{"ROS_DOMAIN_ID", std::to_string(domain)},
          {"FASTRTPS_DEFAULT_PROFILES_FILE", profiles_file},
          {"ROS_LOCALHOST_ONLY", ""},
          {"ROS_AUTOMATIC_DISCOVERY_RANGE", ""},
          {"ROS_STATIC_PEERS", ""},
          {"SKIP_DEFAULT_XML_FILE", ""},
          {"CYCLONEDDS_URI", ""}};
}

int count_of(const std::string& text, const std::string& what) {
  int n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

class TwoHosts : public ::testing::Test {
 protected:
  void SetUp() override {
    hosts_ = std::make_unique<NamespacePair>(kNames);
    if (!hosts_->ok()) GTEST_SKIP() << hosts_->skip_reason();
  }
  void TearDown() override {
    processes_.clear();  // stop every process before the namespaces go
    hosts_.reset();
  }
  NamespacedProcess& start(const std::string& ns, const std::vector<std::string>& argv,
                           const std::map<std::string, std::string>& env) {
    processes_.push_back(std::make_unique<NamespacedProcess>(hosts_->ip(), ns, argv, env, AFFORD_REPO_ROOT));
    return *processes_.back();
  }
  // Runs an `afford` CLI command on `ns`, again until it succeeds or `retry_for` has passed
  // (each run is a fresh participant that discovers the other host anew; the launched nodes
  // may still be coming up). Returns the last run.
  NamespacedProcess& afford(const std::string& ns, std::vector<std::string> args,
                            const std::map<std::string, std::string>& env,
                            std::chrono::seconds retry_for = 0s) {
    args.insert(args.begin(), AFFORD_BIN);
    const auto until = std::chrono::steady_clock::now() + retry_for;
    while (true) {
      NamespacedProcess& p = start(ns, args, env);
      if (p.wait(90s) == 0 || std::chrono::steady_clock::now() >= until) return p;
      std::this_thread::sleep_for(500ms);
    }
  }
  std::unique_ptr<NamespacePair> hosts_;
  std::vector<std::unique_ptr<NamespacedProcess>> processes_;
};

}  // namespace

TEST_F(TwoHosts, WithTheNetworkProfileTheOtherHostSeesTheTalkerOverUdp) {
  const auto env = environment(100, kNetworkProfile);
  auto& launch = start(kNames.a, {AFFORD_BIN, "launch", "bringup/talker_listener.yaml"}, env);
  // The other robot: a Cyclone DDS reader on its own NIC, and `afford topic echo`.
  auto& cyclone = start(kNames.b, {CYCLONE_READER_BIN, "100", "rt/words", "5", "60", kNames.b_if}, env);
  auto& echo = afford(kNames.b, {"topic", "echo", "/words", "-n", "3", "--timeout", "30"}, env, 60s);
  ASSERT_EQ(echo.wait(0s), 0) << echo.report() << "\n" << launch.report();
  EXPECT_EQ(count_of(echo.out(), "data: 'hello "), 3) << echo.report();

  auto& state = afford(kNames.b, {"lifecycle", "get", "/talker"}, env, 30s);
  EXPECT_EQ(state.wait(0s), 0) << state.report();
  EXPECT_NE(state.out().find("active [3]"), std::string::npos) << state.report();

  auto& params = afford(kNames.b, {"param", "list", "/talker"}, env, 30s);
  EXPECT_EQ(params.wait(0s), 0) << params.report();
  EXPECT_NE(params.out().find("period_ms"), std::string::npos) << params.report();

  EXPECT_EQ(cyclone.wait(60s), 0) << cyclone.report();
  EXPECT_TRUE(std::regex_search(cyclone.out(), std::regex("^hello [0-9]+$", std::regex::multiline)))
      << cyclone.report();

  // The talker's start-up line says which profile it uses and that it listens beyond loopback.
  const std::string log = launch.err();
  EXPECT_NE(log.find("profile 'afford_participant' from config/fastdds_network.xml"), std::string::npos) << log;
  EXPECT_NE(log.find("UDPv4 on every interface (" ), std::string::npos) << log;
  EXPECT_NE(log.find(kNames.a_ip), std::string::npos) << log;
  EXPECT_EQ(launch.stop(), 0) << launch.report();
}

TEST_F(TwoHosts, WithTheDefaultProfileNothingLeavesTheTalkersHost) {
  const auto env_a = environment(101, "");                 // the talker's robot: default profile
  const auto env_b = environment(101, kNetworkProfile);    // the other robot listens on the network
  auto& launch = start(kNames.a, {AFFORD_BIN, "launch", "bringup/talker_listener.yaml"}, env_a);
  // The talker does talk, on its own host.
  auto& local = afford(kNames.a, {"topic", "echo", "/words", "-n", "2", "--timeout", "30"}, env_a, 60s);
  ASSERT_EQ(local.wait(0s), 0) << local.report() << "\n" << launch.report();
  EXPECT_EQ(count_of(local.out(), "data: 'hello "), 2) << local.report();

  // From the other host, for a bounded while (10 s): no sample, no node, for either vendor.
  auto& cyclone = start(kNames.b, {CYCLONE_READER_BIN, "101", "rt/words", "1", "10", kNames.b_if}, env_b);
  auto& state = start(kNames.b, {AFFORD_BIN, "lifecycle", "get", "/talker"}, env_b);
  auto& echo = afford(kNames.b, {"topic", "echo", "/words", "-n", "1", "--timeout", "8"}, env_b, 10s);
  EXPECT_NE(echo.wait(0s), 0) << echo.report();
  EXPECT_EQ(count_of(echo.out(), "data:"), 0) << echo.report();
  EXPECT_NE(state.wait(30s), 0) << state.report();
  EXPECT_NE(state.err().find("Node not found"), std::string::npos) << state.report();
  EXPECT_EQ(cyclone.wait(30s), 1) << cyclone.report();
  EXPECT_EQ(cyclone.out(), "") << cyclone.report();

  const std::string log = launch.err();
  EXPECT_NE(log.find("built-in (this host only"), std::string::npos) << log;
  EXPECT_EQ(log.find("every interface"), std::string::npos) << log;
  EXPECT_EQ(launch.stop(), 0) << launch.report();
}

// Jazzy's way without any XML file: each robot names the other in ROS_STATIC_PEERS. The built-in
// default then opens UDPv4 to every interface and announces by unicast to the peer (no multicast).
TEST_F(TwoHosts, StaticPeersAloneConnectTheHostsWithoutAProfile) {
  auto env_a = environment(102, "");
  env_a["ROS_STATIC_PEERS"] = kNames.b_ip;
  auto env_b = environment(102, "");
  env_b["ROS_STATIC_PEERS"] = kNames.a_ip;
  auto& launch = start(kNames.a, {AFFORD_BIN, "launch", "bringup/talker_listener.yaml"}, env_a);
  auto& echo = afford(kNames.b, {"topic", "echo", "/words", "-n", "2", "--timeout", "30"}, env_b, 60s);
  ASSERT_EQ(echo.wait(0s), 0) << echo.report() << "\n" << launch.report();
  EXPECT_EQ(count_of(echo.out(), "data: 'hello "), 2) << echo.report();
  EXPECT_NE(echo.err().find("discovery: no multicast, announced to " + kNames.a_ip), std::string::npos)
      << echo.report();
  EXPECT_EQ(launch.stop(), 0) << launch.report();
}
