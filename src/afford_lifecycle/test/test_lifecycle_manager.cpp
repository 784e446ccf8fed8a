// LifecycleManager against real LifecycleNodes: bring-up in node_names order and tear-down in
// reverse, manage_nodes and is_active over DDS, a timed-out transition verified by get_state,
// a manager started before its nodes (it waits up to discovery_timeout), and a managed process
// killed with SIGKILL: the bond breaks within bond_timeout, the set is reset, and the respawned
// process is brought back up.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <mutex>
#include <thread>

#include "afford_lifecycle/lifecycle_manager.hpp"
#include "afford_lifecycle/lifecycle_node.hpp"
#include "afford_lifecycle/lifecycle_types.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::lifecycle;
using namespace afford::runtime::testing;
using Manager = LifecycleManager;
using afford::testing::scaled;

namespace {
constexpr int kDomain = 71;

struct Journal {
  std::mutex m;
  std::vector<std::string> lines;
  void add(const std::string& s) {
    std::lock_guard<std::mutex> lock(m);
    lines.push_back(s);
  }
  std::vector<std::string> get() {
    std::lock_guard<std::mutex> lock(m);
    return lines;
  }
};

class Recorder : public LifecycleNode {
 public:
  Recorder(std::shared_ptr<afford::runtime::Context> ctx, const std::string& name, Journal& j,
           std::chrono::milliseconds configure_delay = 0ms)
      : LifecycleNode(std::move(ctx), name), j_(j), delay_(configure_delay) {}

 protected:
  CallbackReturn on_configure(const State&) override {
    std::this_thread::sleep_for(delay_);
    return note("configure");
  }
  CallbackReturn on_activate(const State&) override { return note("activate"); }
  CallbackReturn on_deactivate(const State&) override { return note("deactivate"); }
  CallbackReturn on_cleanup(const State&) override { return note("cleanup"); }
  CallbackReturn on_shutdown(const State&) override { return note("shutdown"); }

 private:
  CallbackReturn note(const std::string& what) {
    j_.add(what + " " + get_name());
    return CallbackReturn::SUCCESS;
  }
  Journal& j_;
  std::chrono::milliseconds delay_;
};

std::string tag() { return std::to_string(getpid()); }

afford::runtime::NodeOptions manager_options(const std::vector<std::string>& names, double bond_timeout,
                                             double service_timeout = 2.0, double discovery_timeout = 10.0) {
  afford::runtime::NodeOptions o;
  o.parameter_overrides["node_names"] = names;
  o.parameter_overrides["bond_timeout"] = bond_timeout;
  o.parameter_overrides["service_timeout"] = service_timeout;
  o.parameter_overrides["discovery_timeout"] = discovery_timeout;
  o.parameter_overrides["bond_respawn_max_duration"] = 10.0;
  return o;
}
}  // namespace

TEST(LifecycleManager, BringsUpInOrderAndTearsDownInReverse) {
  Journal j;
  auto nodes_ctx = make_context(kDomain);
  const std::vector<std::string> names = {"a_" + tag(), "b_" + tag(), "c_" + tag()};
  Spinner spin(nodes_ctx);
  std::vector<std::shared_ptr<Recorder>> nodes;
  for (const auto& n : names) {
    nodes.push_back(std::make_shared<Recorder>(nodes_ctx, n, j));
    spin.add(nodes.back());
  }
  spin.start();
  auto mctx = make_context(kDomain);
  auto manager = std::make_shared<Manager>(mctx, "manager_order_" + tag(), manager_options(names, 2.0));
  ASSERT_TRUE(manager->startup());
  EXPECT_TRUE(manager->is_active());
  for (auto& n : nodes) EXPECT_EQ(n->get_current_state().id, state::kActive);
  ASSERT_TRUE(manager->shutdown());
  EXPECT_FALSE(manager->is_active());
  for (auto& n : nodes) EXPECT_EQ(n->get_current_state().id, state::kFinalized);
  const auto& [a, b, c] = std::tie(names[0], names[1], names[2]);
  const std::vector<std::string> want = {
      "configure " + a, "configure " + b, "configure " + c, "activate " + a, "activate " + b,
      "activate " + c, "deactivate " + c, "deactivate " + b, "deactivate " + a, "cleanup " + c,
      "cleanup " + b, "cleanup " + a, "shutdown " + c, "shutdown " + b, "shutdown " + a};
  EXPECT_EQ(j.get(), want);
}

TEST(LifecycleManager, ManageNodesAndIsActiveServices) {
  Journal j;
  auto nodes_ctx = make_context(kDomain);
  const std::vector<std::string> names = {"s1_" + tag(), "s2_" + tag()};
  Spinner spin(nodes_ctx);
  std::vector<std::shared_ptr<Recorder>> nodes;  // the executor holds nodes weakly
  for (const auto& n : names) {
    nodes.push_back(std::make_shared<Recorder>(nodes_ctx, n, j));
    spin.add(nodes.back());
  }
  spin.start();
  auto mctx = make_context(kDomain);
  const std::string mname = "manager_srv_" + tag();
  auto manager = std::make_shared<Manager>(mctx, mname, manager_options(names, 0.0));
  Spinner mspin(mctx);
  mspin.add(manager);
  mspin.start();

  auto cctx = make_context(kDomain);
  auto caller = std::make_shared<afford::runtime::Node>(cctx, "caller");
  auto manage = caller->create_client<nav2_msgs::srv::ManageLifecycleNodes>("/" + mname + "/manage_nodes");
  auto active = caller->create_client<std_srvs::srv::Trigger>("/" + mname + "/is_active");
  ASSERT_TRUE(manage->wait_for_service(scaled(3s)) && active->wait_for_service(scaled(3s)));
  auto send = [&](uint8_t cmd) {
    nav2_msgs::srv::ManageLifecycleNodes_Request req;
    req.command(cmd);
    auto r = manage->call(req, 10s);
    EXPECT_TRUE(r.has_value());
    return r && r->success();
  };
  auto is_active = [&] {
    auto r = active->call(std_srvs::srv::Trigger_Request(), 3s);
    EXPECT_TRUE(r.has_value());
    return r && r->success();
  };
  EXPECT_FALSE(is_active());
  EXPECT_TRUE(send(0));  // STARTUP
  EXPECT_TRUE(is_active());
  EXPECT_TRUE(send(1));  // PAUSE
  EXPECT_FALSE(is_active());
  EXPECT_TRUE(send(2));  // RESUME
  EXPECT_TRUE(is_active());
  EXPECT_TRUE(send(3));  // RESET: back to Unconfigured
  EXPECT_FALSE(is_active());
  EXPECT_TRUE(send(5));  // CONFIGURE
  EXPECT_TRUE(send(6));  // CLEANUP
  EXPECT_FALSE(send(42));  // unknown command
  EXPECT_TRUE(send(4));  // SHUTDOWN
  const auto lines = j.get();
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "configure " + names[0]), 2);
  EXPECT_EQ(std::count(lines.begin(), lines.end(), "shutdown " + names[1]), 1);
}

TEST(LifecycleManager, TimedOutTransitionThatWasReachedIsNotAFailure) {
  Journal j;
  auto nodes_ctx = make_context(kDomain);
  const std::string slow = "slow_" + tag();
  auto node = std::make_shared<Recorder>(nodes_ctx, slow, j, 700ms);
  Spinner spin(nodes_ctx);
  spin.add(node);
  spin.start();
  auto mctx = make_context(kDomain);
  // change_state answers after 0.7 s; the manager waits 0.4 s, then asks get_state.
  auto manager = std::make_shared<Manager>(mctx, "manager_slow_" + tag(), manager_options({slow}, 0.0, 0.4));
  EXPECT_TRUE(manager->manage(Manager::Command::Configure));
  EXPECT_EQ(node->get_current_state().id, state::kInactive);
}

TEST(LifecycleManager, UnreachableNodeFailsStartupAfterDiscoveryTimeout) {
  auto mctx = make_context(kDomain);
  constexpr double kDiscoveryTimeout = 0.5;
  auto manager = std::make_shared<Manager>(mctx, "manager_missing_" + tag(),
                                           manager_options({"nobody_" + tag()}, 0.0, 0.2, kDiscoveryTimeout));
  const auto t0 = std::chrono::steady_clock::now();
  EXPECT_FALSE(manager->startup());
  const double took = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_FALSE(manager->is_active());
  EXPECT_GE(took, kDiscoveryTimeout);  // it did wait for the node to appear
  EXPECT_LT(took, kDiscoveryTimeout + 5.0);
}

TEST(LifecycleManager, StartupWaitsForNodesThatAppearLater) {
  // As under `afford launch`, the manager starts before the container has loaded its nodes.
  Journal j;
  const std::vector<std::string> names = {"late1_" + tag(), "late2_" + tag()};
  auto mctx = make_context(kDomain);
  auto manager = std::make_shared<Manager>(mctx, "manager_late_" + tag(), manager_options(names, 2.0));
  std::atomic<bool> ok{false};
  std::thread starter([&] { ok = manager->startup(); });
  std::this_thread::sleep_for(300ms);
  auto nodes_ctx = make_context(kDomain);
  Spinner spin(nodes_ctx);
  std::vector<std::shared_ptr<Recorder>> nodes;
  for (const auto& n : names) {
    nodes.push_back(std::make_shared<Recorder>(nodes_ctx, n, j));
    spin.add(nodes.back());
  }
  spin.start();
  starter.join();
  EXPECT_TRUE(ok);
  for (auto& n : nodes) EXPECT_EQ(n->get_current_state().id, state::kActive);
  const std::vector<std::string> want = {"configure " + names[0], "configure " + names[1],
                                         "activate " + names[0], "activate " + names[1]};
  EXPECT_EQ(j.get(), want);
  manager.reset();  // its bonds go before the nodes they watch
}

TEST(LifecycleManager, SigkilledNodeBreaksItsBondAndTheSetIsResetThenRespawned) {
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  Journal j;
  auto nodes_ctx = make_context(kDomain);
  const std::string local = "local_" + tag();
  const std::string remote = "remote_" + tag();
  auto node = std::make_shared<Recorder>(nodes_ctx, local, j);
  Spinner spin(nodes_ctx);
  spin.add(node);
  spin.start();
  auto launch = [&] {
    const pid_t pid = fork();
    if (pid == 0) {
      // Over UDP: Fast DDS 2.9's shared memory loses data to a port whose process was killed
      // and started again (udp_loopback_only.xml says more).
      setenv("FASTRTPS_DEFAULT_PROFILES_FILE", AFFORD_UDP_ONLY_PROFILE, 1);
      execl(AFFORD_MANAGED_NODE_BIN, AFFORD_MANAGED_NODE_BIN, remote.c_str(), nullptr);
      _exit(127);
    }
    return pid;
  };
  pid_t child = launch();
  ASSERT_GT(child, 0);
  struct Reaper {
    pid_t* pid;
    ~Reaper() {
      if (*pid > 0) {
        kill(*pid, SIGKILL);
        waitpid(*pid, nullptr, 0);
      }
    }
  } reaper{&child};

  auto mctx = make_context(kDomain);
  constexpr double kBondTimeout = 0.5;
  auto manager = std::make_shared<Manager>(mctx, "manager_bond_" + tag(),
                                           manager_options({local, remote}, kBondTimeout));
  // Supervision runs on the manager's executor (timers in its own callback group).
  Spinner mspin(mctx, 2);
  mspin.add(manager);
  mspin.start();
  ASSERT_TRUE(manager->startup());
  ASSERT_EQ(node->get_current_state().id, state::kActive);

  const auto killed_at = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(child, SIGKILL), 0);
  waitpid(child, nullptr, 0);
  child = -1;
  auto find = [&](Manager::Event::Kind k) -> std::optional<Manager::Event> {
    for (const auto& e : manager->events())
      if (e.kind == k && e.when >= killed_at) return e;
    return std::nullopt;
  };
  ASSERT_TRUE(wait_until([&] { return find(Manager::Event::Kind::BondBroken).has_value(); }, 3000ms));
  const auto broken = *find(Manager::Event::Kind::BondBroken);
  EXPECT_EQ(broken.node, remote);
  const auto noticed = std::chrono::duration<double>(broken.when - killed_at).count();
  // Silence is declared after bond_timeout; the check runs every few ms after that.
  EXPECT_GE(noticed, kBondTimeout - 0.15);  // the last heartbeat may be up to 0.1 s old
  EXPECT_LE(noticed, kBondTimeout + 0.25);
  // Documented reaction: hard reset of the whole set, the survivor back to Unconfigured.
  ASSERT_TRUE(wait_until([&] { return find(Manager::Event::Kind::Reset).has_value(); }, 10000ms));
  EXPECT_FALSE(manager->is_active());
  EXPECT_EQ(node->get_current_state().id, state::kUnconfigured);

  // Respawn within bond_respawn_max_duration: the manager brings the set up again.
  child = launch();
  ASSERT_TRUE(wait_until([&] { return manager->is_active(); }, 15000ms));
  EXPECT_TRUE(find(Manager::Event::Kind::RespawnStartup).has_value());
  EXPECT_EQ(node->get_current_state().id, state::kActive);
  mspin.stop();
  manager.reset();
}
