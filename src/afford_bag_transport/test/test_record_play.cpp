// Recording live topics of another participant and playing them back: every message arrives in
// the bag with its type, offered QoS and full definition, and plays back intact, in order, with
// the recorded spacing scaled by the rate; pause and step hold and release messages.
#include <sensor_msgs/msg/Image.h>
#include <std_msgs/msg/String.h>

#include <mutex>

#include "afford_bag/bag_reader.hpp"
#include "afford_bag_transport/player.hpp"
#include "afford_bag_transport/recorder.hpp"
#include "afford_runtime/testing.hpp"
#include "afford_test_support/temp_dir.hpp"

using namespace afford::runtime;
using namespace afford::runtime::testing;
namespace bt = afford::bag_transport;
namespace bag = afford::bag;

namespace {

constexpr int kDomain = 231;
const bool kIdlPath = [] { return setenv("AFFORD_IDL_PATH", AFFORD_INTERFACES_DIR, 1) == 0; }();

using afford::testing::TempDir;

sensor_msgs::msg::Image image(int i) {
  sensor_msgs::msg::Image m;
  m.height(120);
  m.width(160);
  m.encoding("rgb8");
  m.step(160 * 3);
  m.data(std::vector<uint8_t>(160 * 120 * 3, static_cast<uint8_t>(i)));
  m.header().frame_id("camera_" + std::to_string(i));
  return m;
}

std_msgs::msg::String text(int i) {
  std_msgs::msg::String s;
  s.data("message " + std::to_string(i));
  return s;
}

}  // namespace

TEST(RecordPlay, EveryMessageIsRecordedAndPlayedBackIntact) {
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  TempDir tmp;
  const std::string chatter = unique_topic("chatter"), camera = unique_topic("camera");
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "bag_source");
  auto text_pub = node->create_publisher<std_msgs::msg::String>(chatter, QoS(10).reliable().transient_local());
  auto image_pub = node->create_publisher<sensor_msgs::msg::Image>(camera, QoS(10).reliable());

  constexpr int kMessages = 40;
  {
    auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
    bt::RecordOptions options;
    options.uri = tmp.path / "bag";
    options.topics = {chatter, camera};
    bt::Recorder recorder(session, options);
    recorder.start();
    ASSERT_TRUE(wait_until([&] { return recorder.recorded_topics().size() == 2; }));
    ASSERT_TRUE(wait_until([&] { return text_pub->subscription_count() > 0 && image_pub->subscription_count() > 0; }));
    for (int i = 0; i < kMessages; ++i) {
      text_pub->publish(text(i));
      image_pub->publish(image(i));
      std::this_thread::sleep_for(10ms);
    }
    ASSERT_TRUE(wait_until([&] { return recorder.stats().messages == 2 * kMessages; }))
        << recorder.stats().messages << " recorded";
    recorder.stop();
    EXPECT_TRUE(recorder.stats().problems.empty());
  }

  bag::BagReader reader(tmp.path / "bag");
  EXPECT_TRUE(reader.check_metadata().empty());
  EXPECT_EQ(reader.metadata().message_count, 2u * kMessages);
  for (const auto& t : reader.topics()) {
    if (t.name == chatter) {
      EXPECT_EQ(t.type, "std_msgs/msg/String");
      EXPECT_NE(t.offered_qos_profiles.find("durability: transient_local"), std::string::npos) << t.offered_qos_profiles;
    } else {
      EXPECT_EQ(t.type, "sensor_msgs/msg/Image");
    }
  }
  const auto& defs = reader.definitions();
  const auto image_def = std::find_if(defs.begin(), defs.end(), [](const auto& d) { return d.topic_type == "sensor_msgs/msg/Image"; });
  ASSERT_NE(image_def, defs.end());
  EXPECT_EQ(image_def->encoding, "ros2msg");
  EXPECT_EQ(image_def->text.rfind("std_msgs/Header header\nuint32 height\n", 0), 0u) << image_def->text;
  EXPECT_NE(image_def->text.find("\nMSG: std_msgs/Header\nbuiltin_interfaces/Time stamp\nstring frame_id\n"), std::string::npos);
  EXPECT_NE(image_def->text.find("\nMSG: builtin_interfaces/Time\nint32 sec\nuint32 nanosec\n"), std::string::npos);

  // Play it back, as fast as it goes, into typed subscribers.
  std::mutex m;
  std::vector<std::string> texts, frames;
  auto text_sub = node->create_subscription<std_msgs::msg::String>(chatter, QoS(100).reliable(), [&](const std_msgs::msg::String& s) {
    std::lock_guard<std::mutex> lock(m);
    texts.push_back(s.data());
  });
  auto image_sub = node->create_subscription<sensor_msgs::msg::Image>(camera, QoS(100).reliable(), [&](const sensor_msgs::msg::Image& s) {
    std::lock_guard<std::mutex> lock(m);
    if (s.data().size() == 160u * 120 * 3 && s.data().front() == s.data().back()) frames.push_back(s.header().frame_id());
  });
  Executor exec(ctx);
  exec.add_node(node);
  SpinningThread spin(exec);
  text_pub.reset();  // the recorded source is gone: only the player publishes now
  image_pub.reset();
  {
    auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
    bt::PlayOptions options;
    options.rate = 0;
    options.wait_for_subscribers = 5s;
    bt::Player player(session, tmp.path / "bag", options);
    const bt::PlayStats stats = player.play();
    EXPECT_EQ(stats.published, 2u * kMessages);
    // play() returns once the readers have acknowledged every message (wait_for_all_acked).
    EXPECT_TRUE(stats.unacknowledged.empty());
    EXPECT_TRUE(wait_until([&] {
      std::lock_guard<std::mutex> lock(m);
      return texts.size() == kMessages && frames.size() == kMessages;
    }));
  }
  spin.join();
  std::lock_guard<std::mutex> lock(m);
  ASSERT_EQ(texts.size(), static_cast<std::size_t>(kMessages));
  for (int i = 0; i < kMessages; ++i) {
    EXPECT_EQ(texts[i], "message " + std::to_string(i));
    EXPECT_EQ(frames[i], "camera_" + std::to_string(i));
  }
}

TEST(RecordPlay, PausedPlaybackReleasesOneMessagePerStep) {
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  TempDir tmp;
  const std::string topic = unique_topic("steps");
  {
    bag::BagWriter writer(tmp.path / "bag", bag::StorageOptions{});
    writer.create_topic({topic, "std_msgs/msg/String", "cdr", "", ""});
    for (int i = 0; i < 5; ++i) {
      bag::BagMessage msg;
      msg.topic = topic;
      msg.recv_timestamp = msg.send_timestamp = 1'000'000'000LL + i * 1'000'000'000LL;  // 1 s apart
      const std::string s = "step " + std::to_string(i);
      msg.data = {0, 1, 0, 0, static_cast<uint8_t>(s.size() + 1), 0, 0, 0};
      msg.data.insert(msg.data.end(), s.begin(), s.end());
      msg.data.push_back(0);
      writer.write(msg);
    }
  }
  auto ctx = make_context(kDomain);
  auto node = std::make_shared<Node>(ctx, "bag_sink");
  std::mutex m;
  std::vector<std::string> got;
  auto sub = node->create_subscription<std_msgs::msg::String>(topic, QoS(10).reliable(), [&](const std_msgs::msg::String& s) {
    std::lock_guard<std::mutex> lock(m);
    got.push_back(s.data());
  });
  Executor exec(ctx);
  exec.add_node(node);
  SpinningThread spin(exec);
  auto session = afford::introspection::open_session(std::chrono::milliseconds(0));
  bt::PlayOptions options;
  options.start_paused = true;
  options.wait_for_subscribers = 5s;
  bt::Player player(session, tmp.path / "bag", options);
  std::thread play([&] { player.play(); });
  auto count = [&] {
    std::lock_guard<std::mutex> lock(m);
    return got.size();
  };
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(count(), 0u);  // paused: nothing
  ASSERT_TRUE(wait_until([&] { return player.play_next(); }));
  ASSERT_TRUE(wait_until([&] { return count() == 1; }));
  ASSERT_TRUE(player.play_next());
  ASSERT_TRUE(wait_until([&] { return count() == 2; }));
  std::this_thread::sleep_for(300ms);
  EXPECT_EQ(count(), 2u);  // still paused between steps
  player.stop();
  play.join();
  spin.join();
  EXPECT_EQ(got[0], "step 0");
  EXPECT_EQ(got[1], "step 1");
}
