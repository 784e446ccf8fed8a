// Service round trips between participants, client timeouts when the server is gone, async
// calls, and replies that reach only the client that asked.
#include <std_srvs/srv/Trigger.h>

#include "afford_runtime/testing.hpp"
#include "afford_runtime/test_watchdog.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
using afford::testing::scaled;
using std_srvs::srv::Trigger;

namespace {
constexpr int kDomain = 63;

struct Server {
  std::shared_ptr<Context> ctx = make_context(kDomain);
  std::shared_ptr<Node> node = std::make_shared<Node>(ctx, "server");
  std::atomic<int> calls{0};
  std::shared_ptr<Service<Trigger>> srv;
  Executor exec{ctx};
  std::thread spinner;
  explicit Server(const std::string& name) {
    srv = node->create_service<Trigger>(name, [this](const Trigger::Request&, Trigger::Response& r) {
      r.success(true);
      r.message("call " + std::to_string(++calls));
    });
    exec.add_node(node);
    spinner = std::thread([this] { exec.spin(); });
  }
  ~Server() { stop(); }
  void stop() {
    if (!spinner.joinable()) return;
    exec.cancel();
    spinner.join();
  }
};
}  // namespace

TEST(Services, RoundTripBetweenParticipants) {
  const std::string name = unique_topic();
  Server server(name);
  EXPECT_EQ(server.srv->service_name(), name);
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "caller");
  auto client = node->create_client<Trigger>(name);
  ASSERT_TRUE(client->wait_for_service(scaled(3s)));
  auto r1 = client->call(Trigger::Request(), scaled(2s));
  ASSERT_TRUE(r1.has_value());
  EXPECT_TRUE(r1->success());
  EXPECT_EQ(r1->message(), "call 1");
  auto r2 = client->call(Trigger::Request(), scaled(2s));
  ASSERT_TRUE(r2.has_value());
  EXPECT_EQ(r2->message(), "call 2");
  EXPECT_EQ(client->pending_count(), 0u);
}

TEST(Services, AsyncCallsEachGetTheirOwnReply) {
  const std::string name = unique_topic();
  Server server(name);
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "async_caller");
  auto a = node->create_client<Trigger>(name);
  auto b = node->create_client<Trigger>(name);  // a second client on the same service
  ASSERT_TRUE(a->wait_for_service(scaled(3s)));
  ASSERT_TRUE(b->wait_for_service(scaled(3s)));
  auto fa = a->async_send_request(Trigger::Request());
  auto fb = b->async_send_request(Trigger::Request());
  ASSERT_EQ(fa.wait_for(scaled(2s)), std::future_status::ready);
  ASSERT_EQ(fb.wait_for(scaled(2s)), std::future_status::ready);
  // Two calls were served; each client got exactly one distinct reply.
  EXPECT_NE(fa.get().message(), fb.get().message());
  EXPECT_EQ(server.calls.load(), 2);
  EXPECT_EQ(a->pending_count(), 0u);
  EXPECT_EQ(b->pending_count(), 0u);
}

TEST(Services, ClientTimesOutWhenTheServerIsGone) {
  const std::string name = unique_topic();
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "orphan");
  auto client = node->create_client<Trigger>(name);
  {
    Server server(name);
    ASSERT_TRUE(client->wait_for_service(scaled(3s)));
    ASSERT_TRUE(client->call(Trigger::Request(), scaled(2s)).has_value());
  }  // the server process is gone
  const auto t0 = std::chrono::steady_clock::now();
  auto r = client->call(Trigger::Request(), 300ms);
  const auto waited = std::chrono::steady_clock::now() - t0;
  EXPECT_FALSE(r.has_value());
  EXPECT_GE(waited, 300ms);
  EXPECT_LT(waited, 2s);
  EXPECT_EQ(client->pending_count(), 0u);  // the timed-out request is forgotten
  EXPECT_TRUE(wait_until([&] { return !client->service_is_ready(); }));
  EXPECT_FALSE(client->wait_for_service(100ms));
}

TEST(Services, ServerStoppedBeforeReplyingLeavesTheCallUnanswered) {
  const std::string name = unique_topic();
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "no_spin");
  // A service whose executor never spins: the request is received but never answered.
  auto srv_ctx = make_context(kDomain);
  auto srv_node = std::make_shared<Node>(srv_ctx, "idle_server");
  auto srv = srv_node->create_service<Trigger>(name, [](const Trigger::Request&, Trigger::Response& r) {
    r.success(true);
  });
  auto client = node->create_client<Trigger>(name);
  ASSERT_TRUE(client->wait_for_service(scaled(3s)));
  EXPECT_FALSE(client->call(Trigger::Request(), 200ms).has_value());
}
