// A recorder killed with SIGKILL during a 30 Hz three-topic recording: after `afford bag
// reindex`, the bag opens and holds every message published up to 1 s before the kill.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <map>
#include <set>
#include <thread>

#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>
#include <std_msgs/msg/String.h>

#include "afford_bag/bag_reader.hpp"
#include "afford_runtime/node.hpp"
#include "afford_test_support/run_command.hpp"

using namespace std::chrono_literals;
using afford::runtime::Context;
using afford::runtime::Node;
using afford::runtime::QoS;

namespace {

constexpr int kDomain = 232;

pid_t start_recorder(const std::filesystem::path& bag) {
  const pid_t pid = fork();
  if (pid == 0) {
    setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
    setenv("AFFORD_IDL_PATH", AFFORD_INTERFACES_DIR, 1);
    execl(AFFORD_BIN, AFFORD_BIN, "bag", "record", "-a", "-o", bag.c_str(), "--polling-interval", "50",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  return pid;
}

}  // namespace

TEST(RecorderKilled, ReindexRecoversAllButTheLastSecond) {
  const auto dir = std::filesystem::temp_directory_path() / ("afford_killed_" + std::to_string(getpid()));
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  const auto bag = dir / "bag";

  Context::Options co;
  co.domain_id = kDomain;
  auto ctx = Context::create(co);
  auto node = std::make_shared<Node>(ctx, "killed_recorder_source");
  const std::string prefix = "/killed_" + std::to_string(getpid());
  auto text = node->create_publisher<std_msgs::msg::String>(prefix + "/text", QoS(100).reliable());
  auto image = node->create_publisher<sensor_msgs::msg::Image>(prefix + "/image", QoS(100).reliable());
  auto info = node->create_publisher<sensor_msgs::msg::CameraInfo>(prefix + "/camera_info", QoS(100).reliable());

  const pid_t recorder = start_recorder(bag);
  ASSERT_GT(recorder, 0);
  const auto until = std::chrono::steady_clock::now() + 20s;
  while ((text->subscription_count() == 0 || image->subscription_count() == 0 || info->subscription_count() == 0) &&
         std::chrono::steady_clock::now() < until)
    std::this_thread::sleep_for(20ms);
  ASSERT_GT(text->subscription_count() * image->subscription_count() * info->subscription_count(), 0u)
      << "the recorder never subscribed to all three topics";

  // 4 s at 30 Hz; each message carries its index. Kill the recorder at the end, mid-stream.
  std::map<int, std::chrono::steady_clock::time_point> sent;
  const auto start = std::chrono::steady_clock::now();
  for (int i = 0; i < 120; ++i) {
    std_msgs::msg::String s;
    s.data(std::to_string(i));
    text->publish(s);
    sensor_msgs::msg::Image im;
    im.width(64), im.height(48), im.encoding("rgb8"), im.step(64 * 3);
    im.data(std::vector<uint8_t>(64 * 48 * 3, static_cast<uint8_t>(i)));
    im.header().frame_id(std::to_string(i));
    image->publish(im);
    sensor_msgs::msg::CameraInfo ci;
    ci.header().frame_id(std::to_string(i));
    info->publish(ci);
    sent[i] = std::chrono::steady_clock::now();
    std::this_thread::sleep_until(start + (i + 1) * 33333us);
  }
  const auto killed_at = std::chrono::steady_clock::now();
  ASSERT_EQ(kill(recorder, SIGKILL), 0);
  int status = 0;
  waitpid(recorder, &status, 0);
  ASSERT_TRUE(WIFSIGNALED(status));
  EXPECT_FALSE(std::filesystem::exists(bag / "metadata.yaml"));  // killed before close

  const auto reindexed = afford::testing::run_command(std::string(AFFORD_BIN) + " bag reindex " + bag.string());
  ASSERT_EQ(reindexed.code, 0) << reindexed.out;
  afford::bag::BagReader reader(bag);
  std::map<std::string, std::set<int>> got;
  afford::bag::BagMessage m;
  while (reader.read_next(m)) {
    // Every topic's CDR ends its first string field (data / header.frame_id) with the index:
    // find it by the topic's layout.
    std::size_t at = 4;
    if (m.topic != prefix + "/text") at += 8;  // header.stamp (int32 sec, uint32 nanosec)
    const uint32_t n = m.data[at] | m.data[at + 1] << 8 | m.data[at + 2] << 16 | m.data[at + 3] << 24;
    got[m.topic].insert(std::stoi(std::string(m.data.begin() + at + 4, m.data.begin() + at + 4 + n - 1)));
  }
  int must_have = 0;
  for (const auto& [i, t] : sent) {
    if (killed_at - t < 1s) continue;  // the last second may be lost
    ++must_have;
    for (const auto* topic : {"/text", "/image", "/camera_info"})
      EXPECT_TRUE(got[prefix + topic].count(i)) << prefix + topic << " message " << i << " lost";
  }
  EXPECT_GE(must_have, 80);
  std::cout << "recovered " << got[prefix + "/text"].size() << " of 120 text messages; " << must_have
            << " published more than 1 s before the kill were required\n";
  std::filesystem::remove_all(dir);
}
