// In-place delivery (dispatch.hpp): while spin() runs, a subscription's callback may run on the
// Fast DDS thread that received the sample. These tests hold the executor's promises under it:
// a single-threaded executor never runs two callbacks at once, a MutuallyExclusive group never
// does either, a subscription may drop itself from its own callback, and spin() returns only
// once in-place callbacks have finished.
#include <set>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;

namespace {
constexpr int kDomain = 66;

// Counts how many bodies run at once and the most ever seen.
struct Overlap {
  std::atomic<int> running{0}, max{0}, runs{0};
  void body(std::chrono::microseconds work) {
    const int now = ++running;
    int seen = max.load();
    while (now > seen && !max.compare_exchange_weak(seen, now)) {}
    std::this_thread::sleep_for(work);
    --running;
    ++runs;
  }
};

// A publisher in its own context (participant), so samples arrive on a Fast DDS receive thread.
struct Remote {
  std::shared_ptr<Context> ctx = make_context(kDomain);
  std::shared_ptr<Node> node = std::make_shared<Node>(ctx, "remote_talker");
  std::shared_ptr<Publisher<std_msgs::msg::String>> pub;
  explicit Remote(const std::string& topic)
      : pub(node->create_publisher<std_msgs::msg::String>(topic, QoS(100))) {}
};

}  // namespace

TEST(InPlace, SingleThreadedExecutorNeverOverlapsCallbacks) {
  const std::string topic = unique_topic();
  Remote remote(topic);
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "listener");
  // Two groups: only the executor's single slot keeps their callbacks apart.
  SubscriptionOptions other_group;
  other_group.callback_group = node->create_callback_group(CallbackGroup::Type::Reentrant);
  Overlap o;
  std::mutex threads_mutex;
  std::set<std::thread::id> threads;
  auto sub = node->create_subscription<std_msgs::msg::String>(
      topic, QoS(100), [&](const std_msgs::msg::String&) {
        {
          std::lock_guard<std::mutex> lock(threads_mutex);
          threads.insert(std::this_thread::get_id());
        }
        o.body(200us);
      },
      other_group);
  // The timer keeps the executor's one slot busy now and then (not always: a saturated
  // executor rightly leaves no slot for in-place delivery).
  auto timer = node->create_wall_timer(5ms, [&] { o.body(200us); });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  ASSERT_TRUE(wait_until([&] { return remote.pub->subscription_count() == 1 && sub->publisher_count() == 1; }));
  {
    SpinningThread spinner(exec);
    const std::thread::id spin_thread = spinner.thread_id();
    for (int i = 0; i < 200; ++i) {
      remote.pub->publish(text("m" + std::to_string(i)));
      std::this_thread::sleep_for(300us);
    }
    ASSERT_TRUE(wait_until([&] { return o.runs >= 200; }));
    std::lock_guard<std::mutex> lock(threads_mutex);
    ASSERT_FALSE(threads.empty());
    // The point of in-place delivery: samples were handled off the executor's thread.
    EXPECT_TRUE(threads.size() > 1 || !threads.count(spin_thread))
        << "every sample went through the executor thread";
  }
  EXPECT_EQ(o.max.load(), 1) << "two callbacks of a single-threaded executor ran at once";
}

TEST(InPlace, MutuallyExclusiveGroupHoldsAcrossThreads) {
  const std::string topic = unique_topic();
  Remote remote(topic);
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "exclusive_listener");
  auto group = node->create_callback_group(CallbackGroup::Type::MutuallyExclusive);
  SubscriptionOptions in_group;
  in_group.callback_group = group;
  Overlap o;
  auto sub = node->create_subscription<std_msgs::msg::String>(
      topic, QoS(100),
      [&](const std_msgs::msg::String&) { o.body(300us); },
      in_group);
  auto t1 = node->create_wall_timer(1ms, [&] { o.body(300us); }, group);
  auto t2 = node->create_wall_timer(1ms, [&] { o.body(300us); }, group);
  MultiThreadedExecutor exec(ctx, 4);
  exec.add_node(node);
  ASSERT_TRUE(wait_until([&] { return remote.pub->subscription_count() == 1 && sub->publisher_count() == 1; }));
  {
    SpinningThread spinner(exec);
    for (int i = 0; i < 200; ++i) {
      remote.pub->publish(text("m"));
      std::this_thread::sleep_for(300us);
    }
    ASSERT_TRUE(wait_until([&] { return o.runs >= 300; }));
  }
  EXPECT_EQ(o.max.load(), 1) << "a MutuallyExclusive group ran two callbacks at once";
}

TEST(InPlace, SubscriptionMayDropItselfFromItsCallback) {
  const std::string topic = unique_topic();
  Remote remote(topic);
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "one_shot");
  std::shared_ptr<Subscription<std_msgs::msg::String>> sub;
  std::atomic<int> got{0};
  sub = node->create_subscription<std_msgs::msg::String>(
      topic, QoS(100), [&](const std_msgs::msg::String&) {
        ++got;
        sub.reset();  // the last reference: the subscription dies once this callback returns
      });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  ASSERT_TRUE(wait_until([&] { return remote.pub->subscription_count() == 1; }));
  {
    SpinningThread spinner(exec);
    remote.pub->publish(text("once"));
    ASSERT_TRUE(wait_until([&] { return got > 0; }));
    // Gone from the graph: the reader was deleted (off the listener thread).
    EXPECT_TRUE(wait_until([&] { return remote.pub->subscription_count() == 0; }));
    remote.pub->publish(text("twice"));
    std::this_thread::sleep_for(100ms);
  }
  EXPECT_EQ(got.load(), 1);
}

TEST(InPlace, SpinReturnsOnlyAfterInPlaceCallbacksFinish) {
  const std::string topic = unique_topic();
  Remote remote(topic);
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "slow_listener");
  std::atomic<bool> started{false}, finished{false};
  auto sub = node->create_subscription<std_msgs::msg::String>(
      topic, QoS(100), [&](const std_msgs::msg::String&) {
        started = true;
        std::this_thread::sleep_for(300ms);
        finished = true;
      });
  SingleThreadedExecutor exec(ctx);
  exec.add_node(node);
  ASSERT_TRUE(wait_until([&] { return remote.pub->subscription_count() == 1 && sub->publisher_count() == 1; }));
  std::atomic<bool> spin_returned_before_finish{false};
  std::thread spinner([&] {
    exec.spin();
    spin_returned_before_finish = started && !finished;
  });
  remote.pub->publish(text("slow"));
  ASSERT_TRUE(wait_until([&] { return started.load(); }));
  exec.cancel();
  spinner.join();
  EXPECT_FALSE(spin_returned_before_finish.load());
  EXPECT_TRUE(finished.load());
}
