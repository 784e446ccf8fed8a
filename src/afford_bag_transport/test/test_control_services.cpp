// rosbag2's player and recorder services, called by real clients (afford_runtime Client<Srv>
// on another participant) on the names rosbag2 serves them: pause, resume, toggle, play_next,
// burst, seek and rate change what a subscriber receives; in snapshot mode each
// /rosbag2_recorder/snapshot call writes what the cache held, and only that. Also the player's
// --playback-duration and --clock-topics.
#include <rosbag2_interfaces/srv/Burst.h>
#include <rosgraph_msgs/msg/Clock.h>
#include <rosbag2_interfaces/srv/GetRate.h>
#include <rosbag2_interfaces/srv/IsPaused.h>
#include <rosbag2_interfaces/srv/Pause.h>
#include <rosbag2_interfaces/srv/PlayNext.h>
#include <rosbag2_interfaces/srv/Resume.h>
#include <rosbag2_interfaces/srv/Seek.h>
#include <rosbag2_interfaces/srv/SetRate.h>
#include <rosbag2_interfaces/srv/Snapshot.h>
#include <rosbag2_interfaces/srv/TogglePaused.h>
#include <std_msgs/msg/String.h>

#include <mutex>

#include "afford_bag/bag_reader.hpp"
#include "afford_bag/bag_writer.hpp"
#include "afford_bag_transport/control_services.hpp"
#include "afford_bag_transport/player.hpp"
#include "afford_bag_transport/recorder.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/temp_dir.hpp"
#include "afford_test_support/wait_until.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
namespace bt = afford::bag_transport;
namespace bag = afford::bag;
namespace srv = rosbag2_interfaces::srv;
using afford::testing::TempDir;
using afford::testing::scaled;

namespace {

constexpr int kPlayerDomain = 212, kRecorderDomain = 213;
constexpr std::int64_t kSecond = 1'000'000'000;

// std_msgs/String CDR.
std::vector<std::uint8_t> string_cdr(const std::string& s) {
  std::vector<std::uint8_t> d(8 + s.size() + 1, 0);  // encapsulation, length, text, NUL
  d[1] = 1;
  d[4] = static_cast<std::uint8_t>(s.size() + 1);
  std::copy(s.begin(), s.end(), d.begin() + 8);
  return d;
}

// A typed call with a 5 s discovery and reply wait; fails the test when there is no reply.
template <class Srv>
typename Srv::Response call(Node& node, const std::string& name, const typename Srv::Request& request = {}) {
  auto client = node.create_client<Srv>(name);
  EXPECT_TRUE(client->wait_for_service(scaled(5s))) << "no service " << name;
  auto reply = client->call(request, 5s);
  EXPECT_TRUE(reply.has_value()) << "no reply from " << name;
  return reply ? *reply : typename Srv::Response{};
}

struct Received {
  std::mutex m;
  std::vector<std::string> texts;
  std::size_t size() {
    std::lock_guard<std::mutex> lock(m);
    return texts.size();
  }
  std::vector<std::string> all() {
    std::lock_guard<std::mutex> lock(m);
    return texts;
  }
};

}  // namespace

TEST(PlayerServices, RosbagServicesControlWhatIsPlayed) {
  setenv("ROS_DOMAIN_ID", std::to_string(kPlayerDomain).c_str(), 1);
  TempDir tmp;
  const std::string topic = unique_topic("controlled");
  {
    bag::BagWriter writer(tmp.path / "bag", bag::StorageOptions{});
    writer.create_topic({topic, "std_msgs/msg/String", "cdr", "", ""});
    for (int i = 0; i < 6; ++i) {  // m<i> at bag time i+1 s
      bag::BagMessage msg;
      msg.topic = topic;
      msg.recv_timestamp = msg.send_timestamp = (i + 1) * kSecond;
      msg.data = string_cdr("m" + std::to_string(i));
      writer.write(msg);
    }
  }
  auto ctx = make_context(kPlayerDomain);
  auto node = std::make_shared<Node>(ctx, "player_controller");
  Received got;
  auto sub = node->create_subscription<std_msgs::msg::String>(topic, QoS(100).reliable(), [&](const std_msgs::msg::String& s) {
    std::lock_guard<std::mutex> lock(got.m);
    got.texts.push_back(s.data());
  });
  Executor exec(ctx);
  exec.add_node(node);
  SpinningThread spin(exec);

  auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
  bt::PlayOptions options;
  options.start_paused = true;
  options.wait_for_subscribers = 5s;
  bt::Player player(session, tmp.path / "bag", options);
  bt::PlayStats stats;
  std::thread play([&] { stats = player.play(); });
  {
    const bt::PlayerServices services(session.ctx, player);
    EXPECT_EQ(services.node_name(), "/rosbag2_player");
    const std::string p = "/rosbag2_player/";

    EXPECT_TRUE(call<srv::IsPaused>(*node, p + "is_paused").paused());
    EXPECT_EQ(call<srv::GetRate>(*node, p + "get_rate").rate(), 1.0);
    std::this_thread::sleep_for(200ms);
    EXPECT_EQ(got.size(), 0u) << "paused: nothing is played";

    EXPECT_TRUE(call<srv::PlayNext>(*node, p + "play_next").success());
    ASSERT_TRUE(wait_until([&] { return got.size() == 1; }));
    srv::Burst::Request burst;
    burst.num_messages(2);
    EXPECT_EQ(call<srv::Burst>(*node, p + "burst", burst).actually_burst(), 2u);
    ASSERT_TRUE(wait_until([&] { return got.size() == 3; }));

    // Seek forward past m3, then back before the bag's start (clamped to it).
    srv::Seek::Request seek;
    seek.time().sec(5);  // m4's time
    EXPECT_TRUE(call<srv::Seek>(*node, p + "seek", seek).success());
    EXPECT_TRUE(call<srv::PlayNext>(*node, p + "play_next").success());
    ASSERT_TRUE(wait_until([&] { return got.size() == 4; }));
    EXPECT_EQ(player.now(), 5 * kSecond);
    seek.time().sec(0);
    EXPECT_TRUE(call<srv::Seek>(*node, p + "seek", seek).success());
    EXPECT_TRUE(call<srv::PlayNext>(*node, p + "play_next").success());
    ASSERT_TRUE(wait_until([&] { return got.size() == 5; }));

    srv::SetRate::Request rate;
    rate.rate(0);
    EXPECT_FALSE(call<srv::SetRate>(*node, p + "set_rate", rate).success()) << "rate 0 is refused, as rosbag2";
    rate.rate(-2);
    EXPECT_FALSE(call<srv::SetRate>(*node, p + "set_rate", rate).success());
    EXPECT_EQ(call<srv::GetRate>(*node, p + "get_rate").rate(), 1.0);
    rate.rate(2.0);
    EXPECT_TRUE(call<srv::SetRate>(*node, p + "set_rate", rate).success());
    EXPECT_EQ(call<srv::GetRate>(*node, p + "get_rate").rate(), 2.0);

    // Resumed at rate 2, m1 (1 s of bag time after m0) comes after about 0.5 s; paused as soon
    // as it came, m2 (another 0.5 s on) must not come until resumed.
    call<srv::Resume>(*node, p + "resume");
    EXPECT_FALSE(call<srv::IsPaused>(*node, p + "is_paused").paused());
    ASSERT_TRUE(wait_until([&] { return got.size() == 6; }));
    call<srv::Pause>(*node, p + "pause");
    EXPECT_TRUE(call<srv::IsPaused>(*node, p + "is_paused").paused());
    std::this_thread::sleep_for(1200ms);
    EXPECT_EQ(got.size(), 6u) << "paused: m2 held";
    EXPECT_TRUE(call<srv::PlayNext>(*node, p + "play_next").success()) << "paused again, so play_next works";
    ASSERT_TRUE(wait_until([&] { return got.size() == 7; }));

    rate.rate(50);
    EXPECT_TRUE(call<srv::SetRate>(*node, p + "set_rate", rate).success());
    call<srv::TogglePaused>(*node, p + "toggle_paused");
    EXPECT_FALSE(call<srv::IsPaused>(*node, p + "is_paused").paused());
    EXPECT_FALSE(call<srv::PlayNext>(*node, p + "play_next").success()) << "not paused: play_next refuses";
    ASSERT_TRUE(wait_until([&] { return got.size() == 10; })) << got.size() << " received";
    play.join();
    EXPECT_EQ(call<srv::Burst>(*node, p + "burst", burst).actually_burst(), 0u) << "the bag is played: nothing to burst";
  }
  spin.join();
  const std::vector<std::string> expected = {"m0", "m1", "m2", "m4", "m0", "m1", "m2", "m3", "m4", "m5"};
  EXPECT_EQ(got.all(), expected);
  EXPECT_EQ(stats.published, expected.size());
}

TEST(RecorderServices, EachSnapshotWritesWhatTheCacheHeld) {
  setenv("ROS_DOMAIN_ID", std::to_string(kRecorderDomain).c_str(), 1);
  TempDir tmp;
  const std::string topic = unique_topic("snapshot");
  auto ctx = make_context(kRecorderDomain);
  auto node = std::make_shared<Node>(ctx, "snapshot_source");
  auto pub = node->create_publisher<std_msgs::msg::String>(topic, QoS(100).reliable());
  int next = 0;
  std::vector<std::chrono::steady_clock::time_point> sent;  // by number
  // Publishes `n` numbered messages 20 ms apart.
  auto publish = [&](int n) {
    for (int i = 0; i < n; ++i, ++next) {
      std_msgs::msg::String s;
      s.data(std::to_string(next));
      sent.push_back(std::chrono::steady_clock::now());
      pub->publish(s);
      std::this_thread::sleep_for(20ms);
    }
  };

  auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
  bt::RecordOptions options;
  options.uri = tmp.path / "bag";
  options.topics = {topic};
  options.snapshot_mode = true;
  options.max_cache_size = 0;      // bounded by time alone
  options.max_cache_duration = 1;  // s
  bt::Recorder recorder(session, options);
  EXPECT_FALSE(recorder.take_snapshot()) << "not started";
  recorder.start();
  const bt::RecorderServices services(session.ctx, recorder);
  ASSERT_TRUE(wait_until([&] { return pub->subscription_count() > 0; }));
  const std::string snapshot = "/rosbag2_recorder/snapshot";

  publish(125);  // 2.5 s: more than the cache keeps
  ASSERT_TRUE(wait_until([&] { return recorder.stats().received == 125u; }));
  EXPECT_EQ(recorder.stats().messages, 0u) << "nothing is written before a snapshot";
  EXPECT_TRUE(call<srv::Snapshot>(*node, snapshot).success());
  const auto first = recorder.stats().messages;
  EXPECT_GE(first, 10u);  // about 50 fit in 1 s (fewer when the machine is slow to publish)
  EXPECT_LT(first, 125u);
  EXPECT_EQ(recorder.stats().snapshots, 1u);

  publish(20);  // well inside the window: all of them
  ASSERT_TRUE(wait_until([&] { return recorder.stats().received == 145u; }));
  EXPECT_TRUE(call<srv::Snapshot>(*node, snapshot).success());
  EXPECT_EQ(recorder.stats().messages, first + 20) << "the second snapshot writes what came after the first, once";

  publish(10);  // never asked for: not written (rosbag2 does not write the cache at exit)
  ASSERT_TRUE(wait_until([&] { return recorder.stats().received == 155u; }));
  recorder.stop();
  EXPECT_FALSE(recorder.take_snapshot()) << "stopped";
  EXPECT_EQ(recorder.stats().messages, first + 20);
  EXPECT_TRUE(recorder.stats().problems.empty());

  bag::BagReader reader(tmp.path / "bag");
  EXPECT_TRUE(reader.check_metadata().empty());
  std::vector<int> numbers;
  std::vector<std::int64_t> times;
  bag::BagMessage m;
  while (reader.read_next(m)) {
    ASSERT_EQ(m.topic, topic);
    const std::string s(m.data.begin() + 8, m.data.end() - 1);
    numbers.push_back(std::stoi(s));
    times.push_back(m.recv_timestamp);
  }
  ASSERT_EQ(numbers.size(), first + 20);
  // First snapshot: the newest messages up to the last one published, spanning at most 1 s.
  EXPECT_EQ(numbers[first - 1], 124) << "the newest message is in the snapshot";
  EXPECT_EQ(numbers.front(), 125 - static_cast<int>(first)) << "no gap: the newest `first` messages";
  EXPECT_LE(times[first - 1] - times.front(), kSecond) << "the snapshot spans at most the window";
  // The message before the oldest kept was pushed out: it came more than 1 s before the newest
  // (sent times stand for receive times, within a delivery's jitter).
  const auto jitter = 100ms;
  EXPECT_GT(sent[124] - sent[numbers.front() - 1], 1s - jitter) << "messages older than the window are not in the bag";
  EXPECT_LE(sent[124] - sent[numbers.front()], 1s + jitter);
  for (std::size_t i = 1; i < numbers.size(); ++i) EXPECT_EQ(numbers[i], numbers[i - 1] + 1) << "at " << i;
  EXPECT_EQ(numbers.back(), 144);
}

TEST(RecorderServices, NoSnapshotServiceOutsideSnapshotMode) {
  setenv("ROS_DOMAIN_ID", std::to_string(kRecorderDomain).c_str(), 1);
  TempDir tmp;
  auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
  bt::RecordOptions options;
  options.uri = tmp.path / "bag";
  options.topics = {unique_topic("plain")};
  bt::Recorder recorder(session, options);
  recorder.start();
  const bt::RecorderServices services(session.ctx, recorder);
  EXPECT_FALSE(recorder.take_snapshot());
  auto ctx = make_context(kRecorderDomain);
  auto node = std::make_shared<Node>(ctx, "snapshot_caller");
  auto client = node->create_client<srv::Snapshot>("/rosbag2_recorder/snapshot");
  EXPECT_FALSE(client->wait_for_service(1s));

  options.uri = tmp.path / "bag2";
  options.snapshot_mode = true;
  options.max_cache_size = 0;
  options.max_cache_duration = 0;
  EXPECT_THROW(bt::Recorder(session, options), std::invalid_argument);
  EXPECT_FALSE(std::filesystem::exists(tmp.path / "bag2")) << "refused before the bag is created";
}

// --playback-duration and --clock-topics, as Iron's player: the duration counts bag time from
// the start (0 plays nothing); /clock carries each chosen topic's message time just before it.
TEST(PlayOptions, PlaybackDurationAndClockTopics) {
  setenv("ROS_DOMAIN_ID", std::to_string(kPlayerDomain).c_str(), 1);
  TempDir tmp;
  const std::string ticks = unique_topic("ticks"), other = unique_topic("other");
  {
    bag::BagWriter writer(tmp.path / "bag", bag::StorageOptions{});
    writer.create_topic({ticks, "std_msgs/msg/String", "cdr", "", ""});
    writer.create_topic({other, "std_msgs/msg/String", "cdr", "", ""});
    for (int i = 0; i < 6; ++i) {  // ticks at 1, 2, ... 6 s; other half a second after each
      for (const auto& [topic, t] : {std::pair{ticks, (i + 1) * kSecond}, std::pair{other, (i + 1) * kSecond + kSecond / 2}}) {
        bag::BagMessage msg;
        msg.topic = topic;
        msg.recv_timestamp = msg.send_timestamp = t;
        msg.data = string_cdr("m" + std::to_string(i));
        writer.write(msg);
      }
    }
  }
  auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
  for (const auto& [duration, expected] : {std::pair<std::int64_t, std::uint64_t>{2 * kSecond + kSecond / 4, 5u},  // to 3.25 s
                                           std::pair<std::int64_t, std::uint64_t>{0, 0u}, std::pair<std::int64_t, std::uint64_t>{-1, 12u}}) {
    bt::PlayOptions options;
    options.rate = 0;
    options.playback_duration_ns = duration;
    bt::Player player(session, tmp.path / "bag", options);
    EXPECT_EQ(player.play().published, expected) << "duration " << duration;
  }

  auto ctx = make_context(kPlayerDomain);
  auto node = std::make_shared<Node>(ctx, "clock_listener");
  std::mutex m;
  std::vector<std::int64_t> clock;
  auto sub = node->create_subscription<rosgraph_msgs::msg::Clock>("/clock", QoS(100).reliable(), [&](const rosgraph_msgs::msg::Clock& c) {
    std::lock_guard<std::mutex> lock(m);
    clock.push_back(static_cast<std::int64_t>(c.clock().sec()) * kSecond + c.clock().nanosec());
  });
  Executor exec(ctx);
  exec.add_node(node);
  SpinningThread spin(exec);
  bt::PlayOptions options;
  options.start_paused = true;
  options.clock_topics = {ticks};
  bt::Player player(session, tmp.path / "bag", options);
  std::thread play([&] { player.play(); });
  const auto clocks = [&] {
    std::lock_guard<std::mutex> lock(m);
    return clock.size();
  };
  ASSERT_TRUE(wait_until([&] { return sub->publisher_count() > 0; }));
  std::this_thread::sleep_for(300ms);  // and the clock writer has seen the subscriber
  // Stepping through the first four messages (tick, other, tick, other): a /clock before each tick only.
  for (int i = 0; i < 4; ++i) {
    ASSERT_TRUE(player.play_next());
    if (i % 2 == 0) {
      ASSERT_TRUE(wait_until([&] { return clocks() == static_cast<std::size_t>(i / 2 + 1); }));
    }
  }
  std::this_thread::sleep_for(200ms);
  player.stop();
  play.join();
  spin.join();
  std::lock_guard<std::mutex> lock(m);
  EXPECT_EQ(clock, (std::vector<std::int64_t>{1 * kSecond, 2 * kSecond}));
}
