// DDS faults between real processes (issue 17): a subscriber that stops reading, and a
// participant that vanishes without a goodbye. The other process is fault_peer
// (fault_peer_main.cpp); this test's side runs on afford_runtime in this process.
//
// Stalled subscriber (domain 81): this process publishes 100 numbered messages at 100 Hz,
// RELIABLE, to a normal reader (its own participant) and to fault_peer's reader, which takes
// nothing for 3 s. The normal reader gets them at rate while the other stalls (3/4 by the end
// of publishing, all after RELIABLE's repairs); no publish()
// call blocks for long (a KEEP_LAST writer overwrites its oldest sample, it does not wait for
// the stalled reader's acknowledgements; RELIABLE's max_blocking_time, 100 ms, would bound a
// KEEP_ALL one); and the stalled reader's history holds at most its depth (KEEP_LAST 5): the
// newest 5 when it reads again.
//
// Vanishing participant (domain 82): fault_peer publishes with AUTOMATIC liveliness of 2 s and
// announces a 2 s participant lease (short_lease.xml); it is killed with SIGKILL, so no goodbye
// is sent: this side's reader must see the writer's liveliness lost and the writer unmatched
// (the participant dropped at lease expiry) within the lease plus a margin.
#include <gtest/gtest.h>
#include <signal.h>
#include <std_msgs/msg/String.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <mutex>
#include <thread>

#include "afford_runtime/node.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace std::chrono_literals;
using Clock = std::chrono::steady_clock;
namespace rt = afford::runtime;
using std_msgs::msg::String;
using afford::testing::wait_until;

namespace {

// fault_peer with its stdout on a pipe; killed (SIGKILL) when it goes.
struct Peer {
  pid_t pid = -1;
  FILE* out = nullptr;
  Peer(const std::vector<std::string>& args, int domain, const char* profile = nullptr) {
    int fds[2];
    if (pipe(fds) != 0) return;
    pid = fork();
    if (pid == 0) {
      dup2(fds[1], 1);
      close(fds[0]);
      setenv("ROS_DOMAIN_ID", std::to_string(domain).c_str(), 1);
      if (profile) setenv("FASTRTPS_DEFAULT_PROFILES_FILE", profile, 1);
      std::vector<char*> argv{const_cast<char*>(AFFORD_FAULT_PEER_BIN)};
      for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
      argv.push_back(nullptr);
      execv(AFFORD_FAULT_PEER_BIN, argv.data());
      _exit(127);
    }
    close(fds[1]);
    out = fdopen(fds[0], "r");
  }
  ~Peer() {
    if (pid > 0) {
      kill(pid, SIGKILL);
      waitpid(pid, nullptr, 0);
    }
    if (out) fclose(out);
  }
  std::string line() {  // blocks until the peer writes a line (or exits: "")
    char buf[256];
    return out && fgets(buf, sizeof buf, out) ? std::string(buf) : std::string();
  }
};

std::shared_ptr<rt::Node> make_node(int domain, const std::string& name) {
  rt::Context::Options o;
  o.domain_id = domain;
  rt::NodeOptions no;
  no.start_parameter_services = false;
  no.start_parameter_event_publisher = false;
  return std::make_shared<rt::Node>(rt::Context::create(o), name, no);
}

}  // namespace

TEST(DdsFaults, AStalledSubscriberBlocksNeitherThePublisherNorOtherReadersAndKeepsItsDepth) {
  constexpr int kDomain = 81, kMessages = 100, kDepth = 5;
  const std::string topic = "/stall_" + std::to_string(getpid());
  Peer stalled({"stall", topic, std::to_string(kDepth), "3000"}, kDomain);
  ASSERT_EQ(stalled.line(), "ready\n");

  auto pub_node = make_node(kDomain, "stall_publisher");
  auto reader_node = make_node(kDomain, "normal_reader");
  std::atomic<int> received{0};
  std::atomic<long> last{-1};
  rt::SubscriptionOptions so;
  so.on_listener_thread = true;
  auto sub = reader_node->create_subscription<String>(
      topic, rt::QoS(kMessages).reliable(),
      [&](const String& m) {
        ++received;
        last = std::atol(m.data().c_str());
      },
      so);
  // The writer keeps every message (KEEP_LAST 100), so that a sample lost on the way to the
  // normal reader can be repaired; the stalled reader's own history is KEEP_LAST 5.
  auto pub = pub_node->create_publisher<String>(topic, rt::QoS(kMessages).reliable());
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() == 2; }, 10s));

  double slowest_publish_ms = 0;
  const auto t0 = Clock::now();
  for (int n = 0; n < kMessages; ++n) {
    String m;
    m.data(std::to_string(n));
    const auto before = Clock::now();
    ASSERT_TRUE(pub->publish(m));
    slowest_publish_ms = std::max(
        slowest_publish_ms, std::chrono::duration<double, std::milli>(Clock::now() - before).count());
    std::this_thread::sleep_until(t0 + (n + 1) * 10ms);
  }
  const double publishing = std::chrono::duration<double>(Clock::now() - t0).count();
  std::this_thread::sleep_for(100ms);
  const int on_time = received;  // by 0.1 s after the last publish(): at rate
  // The rest by RELIABLE's repairs (the next heartbeat: Fast DDS sends one every 3 s or sooner).
  const bool all = wait_until([&] { return received == kMessages; }, 4s);
  const double seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  const std::string report = stalled.line();  // after its 3 s stall
  int waiting = -1;
  long first = -1, newest = -1;
  ASSERT_EQ(std::sscanf(report.c_str(), "waiting %d first %ld last %ld", &waiting, &first, &newest), 3) << report;
  std::printf("[ measured ] published %d in %.2f s; normal reader: %d by 0.1 s after, %d of %d after %.2f s; "
              "slowest publish() %.2f ms; stalled reader held %d (numbers %ld..%ld)\n",
              kMessages, publishing, on_time, received.load(), kMessages, seconds, slowest_publish_ms, waiting,
              first, newest);
  EXPECT_TRUE(all) << received << " of " << kMessages << ", last " << last;
  // Not held back by the stalled reader: most arrived as they were sent (a reader blocked with
  // the other would have next to none by then).
  EXPECT_GE(on_time, kMessages * 3 / 4);
  // 100 ms: RELIABLE's max_blocking_time, the longest a writer may wait at all; this one needs none.
  EXPECT_LT(slowest_publish_ms, 100.0);
  EXPECT_GE(waiting, 1);
  EXPECT_LE(waiting, kDepth) << report;
  EXPECT_EQ(newest, kMessages - 1) << "KEEP_LAST keeps the newest: " << report;
  EXPECT_GE(first, kMessages - kDepth) << report;
}

TEST(DdsFaults, AVanishedParticipantIsNoticedWithinItsLease) {
  constexpr int kDomain = 82;
  constexpr double kLease = 2.0;
  // A lease ends at most one lease after the last assertion; the check runs on Fast DDS's
  // timer thread, and on a loaded 2-core CI machine threads may wait ~100 ms for a core.
  constexpr double kMargin = 0.5;
  const std::string topic = "/vanish_" + std::to_string(getpid());
  auto node = make_node(kDomain, "vanish_watcher");
  std::mutex m;
  std::optional<Clock::time_point> not_alive, unmatched;
  std::atomic<int> received{0};
  rt::SubscriptionOptions so;
  so.on_listener_thread = true;
  so.on_event = [&](const rt::QoSEvent& e) {
    std::lock_guard<std::mutex> lock(m);
    if (e.kind == rt::QoSEvent::Kind::LivelinessChanged && e.alive_count == 0 && e.not_alive_count > 0 && !not_alive)
      not_alive = Clock::now();
    if (e.kind == rt::QoSEvent::Kind::Matched && e.current_count == 0 && received > 0 && !unmatched)
      unmatched = Clock::now();
  };
  auto sub = node->create_subscription<String>(
      topic, rt::QoS(10).reliable().set_liveliness(rt::Liveliness::Automatic, std::chrono::milliseconds(2000)),
      [&](const String&) { ++received; }, so);
  Peer peer({"publish", topic, "2000", "20"}, kDomain, AFFORD_SHORT_LEASE_PROFILE);
  ASSERT_EQ(peer.line(), "ready\n");
  ASSERT_TRUE(wait_until([&] { return received > 3; }, 10s));

  const auto killed_at = Clock::now();
  ASSERT_EQ(kill(peer.pid, SIGKILL), 0);
  waitpid(peer.pid, nullptr, 0);
  peer.pid = -1;
  const auto done = [&] {
    std::lock_guard<std::mutex> lock(m);
    return not_alive && unmatched;
  };
  const bool both = wait_until(done, std::chrono::milliseconds(static_cast<int>((kLease + 3) * 1000)));
  std::lock_guard<std::mutex> lock(m);
  auto since_kill = [&](const std::optional<Clock::time_point>& t) {
    return t ? std::chrono::duration<double>(*t - killed_at).count() : -1.0;
  };
  std::printf("[ measured ] lease %.1f s: liveliness lost after %.3f s, participant dropped (unmatched) after %.3f s\n",
              kLease, since_kill(not_alive), since_kill(unmatched));
  ASSERT_TRUE(both) << "liveliness lost: " << since_kill(not_alive) << " s, unmatched: " << since_kill(unmatched) << " s";
  EXPECT_LE(since_kill(not_alive), kLease + kMargin);
  EXPECT_LE(since_kill(unmatched), kLease + kMargin);
  // Not a goodbye: a killed process sends none, so it took a lease, less the time since the
  // last assertion (liveliness and participant announcements come at least twice a lease).
  EXPECT_GE(since_kill(not_alive), kLease / 2);
  EXPECT_GE(since_kill(unmatched), kLease / 2);
}
