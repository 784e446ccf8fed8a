// Executors, timers and callback groups; shutdown with callbacks in flight, by cancel() and by
// SIGINT (also as the process exits); nodes whose last reference goes while a pass holds their
// subscriptions.
#include <csignal>
#include <cstdlib>
#include <future>
#include <set>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using afford::testing::scaled;

namespace {
constexpr int kDomain = 64;
}

TEST(Timers, FireAtTheirPeriod) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "timed");
  std::atomic<int> ticks{0};
  auto timer = node->create_wall_timer(20ms, [&] { ++ticks; });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  const auto t0 = std::chrono::steady_clock::now();
  ASSERT_TRUE(exec.spin_until([&] { return ticks >= 5; }, 2s));
  EXPECT_GE(std::chrono::steady_clock::now() - t0, 95ms);  // 5 periods of 20 ms
  timer->cancel();
  const int frozen = ticks;
  exec.spin_until([] { return false; }, 100ms);
  EXPECT_EQ(ticks.load(), frozen);
}

TEST(CallbackGroups, ReentrantRunsInParallelExclusiveDoesNot) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "groups");
  std::atomic<int> running{0}, max_reentrant{0}, max_exclusive{0}, runs{0};
  auto body = [&](std::atomic<int>& max) {
    const int now = ++running;
    int seen = max.load();
    while (now > seen && !max.compare_exchange_weak(seen, now)) {}
    std::this_thread::sleep_for(30ms);
    --running;
    ++runs;
  };
  auto reentrant = node->create_callback_group(CallbackGroup::Type::Reentrant);
  std::vector<std::shared_ptr<Timer>> timers;
  for (int i = 0; i < 3; ++i) {
    timers.push_back(node->create_wall_timer(10ms, [&] { body(max_reentrant); }, reentrant));
  }
  MultiThreadedExecutor exec(ctx, 4);
  exec.add_node(node);
  exec.spin_until([&] { return runs >= 9; }, 3s);
  EXPECT_GE(max_reentrant.load(), 2);
  for (auto& t : timers) t->cancel();

  runs = 0;
  auto exclusive = node->create_callback_group(CallbackGroup::Type::MutuallyExclusive);
  for (int i = 0; i < 3; ++i) {
    timers.push_back(node->create_wall_timer(10ms, [&] { body(max_exclusive); }, exclusive));
  }
  exec.spin_until([&] { return runs >= 6; }, 3s);
  EXPECT_EQ(max_exclusive.load(), 1);
}

TEST(Shutdown, CancelWaitsForCallbacksInFlight) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "busy");
  std::atomic<bool> started{false}, finished{false};
  auto group = node->create_callback_group(CallbackGroup::Type::Reentrant);
  auto timer = node->create_wall_timer(5ms, [&] {
    if (started.exchange(true)) return;
    std::this_thread::sleep_for(200ms);
    finished = true;
  }, group);
  MultiThreadedExecutor exec(ctx, 3);
  exec.add_node(node);
  SpinningThread spinner(exec);
  ASSERT_TRUE(wait_until([&] { return started.load(); }));
  spinner.join();  // spin() returned...
  EXPECT_TRUE(finished.load());  // ...only after the callback in flight completed
}

// A harness that starts a spinner thread and stops it at once: the cancel() may come before the
// thread has begun to spin. The executor keeps it, so spin() returns; the spin after it runs.
TEST(Shutdown, CancelBeforeSpinIsKeptForTheNextSpinOnly) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "cancelled_early");
  std::atomic<int> ticks{0};
  auto timer = node->create_wall_timer(5ms, [&] { ++ticks; });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  exec.cancel();
  auto spun = std::async(std::launch::async, [&] { exec.spin(); });
  ASSERT_EQ(spun.wait_for(scaled(10s)), std::future_status::ready) << "spin() lost a cancel() made before it";
  EXPECT_EQ(ticks.load(), 0) << "a spin that starts cancelled runs nothing";
  EXPECT_TRUE(exec.spin_until([&] { return ticks >= 3; }, 5s)) << "the cancel was not cleared";

  exec.cancel();
  EXPECT_FALSE(exec.spin_once(1s)) << "spin_once keeps the cancel too";
  EXPECT_TRUE(exec.spin_once(1s)) << "and clears it";

  // Made and dropped within microseconds, many times: every join returns.
  for (int i = 0; i < 50; ++i) {
    SpinningThread spinner(exec);
    spinner.join();
  }
}

TEST(Shutdown, SigintShutsTheContextDownAndSpinReturns) {
  auto ctx = make_context(kDomain);
  Context::install_signal_handlers();
  auto node = std::make_shared<Node>(ctx, "interrupted");
  std::atomic<int> ticks{0};
  auto timer = node->create_wall_timer(10ms, [&] {
    if (++ticks == 3) std::raise(SIGINT);
  });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  std::thread spinner([&] { exec.spin(); });  // not SpinningThread: spin() must return unasked
  EXPECT_TRUE(wait_until([&] { return !ctx->ok(); }));
  spinner.join();
  EXPECT_GE(ticks.load(), 3);
  // After shutdown nothing runs any more.
  const int frozen = ticks;
  exec.spin_until([] { return false; }, 50ms);
  EXPECT_EQ(ticks.load(), frozen);
}

// SIGINT just before main returns: the signal watcher (a detached thread) may hold a context's
// last reference and so destroy it while the process exits, after Fast DDS's static reference to
// its participant factory is gone (ASan, session 13: ~Context asked that destroyed reference to
// delete the participant and read the freed factory). The child makes that order certain: an exit
// handler registered before the first participant (so it runs after Fast DDS's statics are
// destroyed) lets the watcher's shutdown callback return only then, so the watcher releases the
// last reference during exit, and waits until the context is gone. The child must exit cleanly;
// under ASan (tools/sanitize.sh) the freed read of the old code stops it with a report.
namespace exit_race {
// Leaked, not static objects: they are used during static destruction.
auto* const exiting = new std::atomic<bool>(false);
auto* const callback_started = new std::atomic<bool>(false);
auto* const released = new std::weak_ptr<Context>();

void let_the_watcher_release() {
  exiting->store(true);
  const auto until = std::chrono::steady_clock::now() + scaled(10s);
  while (!released->expired() && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(1ms);
  }
}

[[noreturn]] void run() {
  std::atexit(let_the_watcher_release);  // before Fast DDS's statics: runs after they are gone
  auto ctx = make_context(kDomain);
  Context::install_signal_handlers();
  ctx->on_shutdown([] {  // on the watcher's thread, which holds `ctx` now
    callback_started->store(true);
    while (!exiting->load()) std::this_thread::sleep_for(1ms);
  });
  *released = ctx;
  std::raise(SIGINT);
  while (!callback_started->load()) std::this_thread::sleep_for(1ms);
  ctx.reset();  // the watcher's reference is the last
  std::exit(0);
}
}  // namespace exit_race

TEST(ShutdownDeathTest, ContextReleasedBySignalWatcherDuringExitEndsCleanly) {
  // A fresh process (the binary run again for this test only): the order above needs Fast DDS's
  // statics made after the exit handler, which a forked copy of this process would not have.
  GTEST_FLAG_SET(death_test_style, "threadsafe");
  EXPECT_EXIT(exit_race::run(), ::testing::ExitedWithCode(0), "");
}

TEST(Executor, ThrowingCallbackDoesNotStopTheExecutor) {
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "thrower");
  std::atomic<int> good{0};
  auto bad = node->create_wall_timer(10ms, [] { throw std::runtime_error("boom"); });
  auto ok = node->create_wall_timer(10ms, [&] { ++good; });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  EXPECT_TRUE(exec.spin_until([&] { return good >= 3; }, 2s));
}

// Nodes released while an executor pass holds their subscriptions, as a component container's
// teardown does. The listener's subscription, as Bond's, calls into the object that owns it, and
// the farewell node publishes from its destructor, as Bond's goodbye does. The pass must not keep
// a destroyed node's subscription attached: before the fix (ASan, session 12) it released the
// nodes before their waitables, so the listener went while its subscription stayed matched, and
// the goodbye ran the listener's callback on freed memory. The registry sees such a call without
// a sanitizer: the callback looks its object up by address before it touches it.
namespace {
struct Registry {
  std::mutex mutex;
  std::set<const void*> live;
  int calls = 0;
  int calls_into_destroyed = 0;
  std::thread::id listener_destroyed_on, farewell_destroyed_on;
};

class Listener : public Node {
 public:
  Listener(std::shared_ptr<Context> ctx, const std::string& topic, Registry& registry)
      : Node(std::move(ctx), "teardown_listener"), registry_(registry) {
    {
      std::lock_guard<std::mutex> lock(registry_.mutex);
      registry_.live.insert(this);
    }
    // The registry is captured by reference, not reached through `this`, so that a call after
    // the destruction (the defect this test exists for) reads nothing of the freed listener.
    sub_ = create_subscription<std_msgs::msg::String>(
        topic, QoS(10), [this, &registry](const std_msgs::msg::String&) { on_message(registry, this); });
  }
  // Leaves the registry before its members go, as ~Bond runs before the node's own destructor.
  ~Listener() override {
    std::lock_guard<std::mutex> lock(registry_.mutex);
    registry_.live.erase(this);
    registry_.listener_destroyed_on = std::this_thread::get_id();
  }

 private:
  static void on_message(Registry& registry, const Listener* self) {
    std::lock_guard<std::mutex> lock(registry.mutex);
    if (!registry.live.count(self)) {
      ++registry.calls_into_destroyed;  // `self` is gone: touch nothing of it
      return;
    }
    ++registry.calls;
  }
  Registry& registry_;
  std::shared_ptr<Subscription<std_msgs::msg::String>> sub_;
};

class Farewell : public Node {
 public:
  Farewell(std::shared_ptr<Context> ctx, const std::string& topic, Registry& registry)
      : Node(std::move(ctx), "teardown_farewell"),
        registry_(registry),
        pub_(create_publisher<std_msgs::msg::String>(topic, QoS(10))) {}
  ~Farewell() override {
    pub_->publish(text("goodbye"));
    std::lock_guard<std::mutex> lock(registry_.mutex);
    registry_.farewell_destroyed_on = std::this_thread::get_id();
  }
  void hello() { pub_->publish(text("hello")); }

 private:
  Registry& registry_;
  std::shared_ptr<Publisher<std_msgs::msg::String>> pub_;
};
}  // namespace

TEST(Teardown, NodesReleasedDuringAPassDetachBeforeTheirObjectsGo) {
  auto ctx = make_context(kDomain);
  const std::string topic = unique_topic();
  Registry registry;
  auto trigger = std::make_shared<Node>(ctx, "teardown_trigger");
  auto listener = std::make_shared<Listener>(ctx, topic, registry);
  auto farewell = std::make_shared<Farewell>(ctx, topic, registry);
  std::atomic<bool> armed{false};
  std::promise<void> in_pass, released;
  std::shared_future<void> released_future = released.get_future().share();
  auto timer = trigger->create_wall_timer(5ms, [&] {
    if (!armed.exchange(false)) return;
    in_pass.set_value();
    released_future.wait();  // the test drops its references while this pass holds the nodes
  });
  // Two callback slots: while the timer holds one, a sample published on the test's thread may
  // take the other and run the listener's callback there, in place.
  MultiThreadedExecutor exec(ctx, 2);
  exec.add_node(trigger);
  exec.add_node(listener);
  exec.add_node(farewell);
  SpinningThread spinner(exec);

  // Matched and delivering before the teardown.
  ASSERT_TRUE(wait_until([&] {
    farewell->hello();
    std::lock_guard<std::mutex> lock(registry.mutex);
    return registry.calls > 0;
  }));
  auto in_pass_future = in_pass.get_future();
  armed = true;
  ASSERT_EQ(in_pass_future.wait_for(scaled(10s)), std::future_status::ready);
  listener.reset();
  farewell.reset();  // its goodbye, from here, while the pass still holds the listener's subscription
  released.set_value();

  // Both are gone by the end of the pass, wherever their last reference went.
  EXPECT_TRUE(wait_until([&] {
    std::lock_guard<std::mutex> lock(registry.mutex);
    return registry.live.empty() && registry.farewell_destroyed_on != std::thread::id();
  }));
  spinner.join();

  std::lock_guard<std::mutex> lock(registry.mutex);
  EXPECT_EQ(registry.calls_into_destroyed, 0)
      << "a destroyed node's subscription stayed attached and ran its callback";
  // The pass held the last references: both went on an executor thread, after it, not here.
  EXPECT_NE(registry.listener_destroyed_on, std::this_thread::get_id());
  EXPECT_NE(registry.farewell_destroyed_on, std::this_thread::get_id());
}
