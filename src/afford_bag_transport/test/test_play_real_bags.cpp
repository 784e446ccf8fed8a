// Every bag ROS 2 itself wrote (../shared/rosbag2: MCAP and sqlite3, single and split files,
// compressed, with service events) played through DDS into raw subscribers of another
// participant: each topic's messages arrive byte for byte as stored, in order, none before its
// time (the bag's receive times from the start, scaled by the rate) and none much after it.
#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <mutex>

#include "afford_bag/bag_reader.hpp"
#include "afford_bag/metadata.hpp"
#include "afford_bag_transport/player.hpp"
#include "afford_introspection/raw_endpoints.hpp"
#include "afford_runtime/testing.hpp"

namespace bt = afford::bag_transport;
namespace bag = afford::bag;
using namespace std::chrono_literals;
using afford::runtime::testing::unique_topic;
using afford::runtime::testing::wait_until;

namespace {

constexpr int kDomain = 215;
constexpr double kRate = 2.0;

std::filesystem::path rosbag2_dir() {
  if (const char* env = std::getenv("AFFORD_ROSBAG2_DIR"); env && *env) return env;
  return AFFORD_DEFAULT_ROSBAG2_DIR;
}

struct Arrival {
  std::vector<std::uint8_t> cdr;
  std::chrono::steady_clock::time_point at;
};

}  // namespace

TEST(PlayRealBags, EveryMessageArrivesIntactInOrderAtItsTime) {
  const auto root = rosbag2_dir();
  if (!std::filesystem::exists(root)) GTEST_SKIP() << "real rosbag2 bags missing: " << root << " (set AFFORD_ROSBAG2_DIR)";
  setenv("ROS_DOMAIN_ID", std::to_string(kDomain).c_str(), 1);
  std::vector<std::filesystem::path> bags;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().filename() == bag::kMetadataFile) bags.push_back(e.path().parent_path());
  std::sort(bags.begin(), bags.end());
  ASSERT_GE(bags.size(), 15u);
  auto session = afford::introspection::open_session(0ms);
  auto sinks = afford::introspection::open_session(0ms);  // the subscribers: another participant
  int played_bags = 0;
  for (const auto& path : bags) {
    SCOPED_TRACE(path.string());
    bag::BagReader reader(path);
    std::map<std::string, std::vector<bag::BagMessage>> expected;
    std::int64_t first = reader.metadata().starting_time;
    bag::BagMessage m;
    while (reader.read_next(m)) {
      first = std::min(first, m.recv_timestamp);
      expected[m.topic].push_back(m);
    }
    const bool cdr = std::all_of(reader.topics().begin(), reader.topics().end(), [](const auto& t) { return t.serialization_format == "cdr"; });
    bt::PlayOptions options;
    options.rate = kRate;
    options.wait_for_subscribers = 5s;
    if (!cdr) {  // wrong_rmw_test: rosbag2 refuses to play it too
      EXPECT_THROW(bt::Player(session, path, options), std::runtime_error);
      continue;
    }
    // Each topic under a name of this run, reliable and deep enough for the whole topic.
    const std::string prefix = unique_topic("real");
    std::mutex mutex;
    std::map<std::string, std::vector<Arrival>> got;
    std::vector<std::unique_ptr<afford::introspection::RawReader>> readers;
    for (const auto& t : reader.topics()) {
      options.remap[t.name] = prefix + t.name;
      options.qos_overrides[t.name] = afford::runtime::QoS(expected[t.name].size() + 1).reliable();
      readers.push_back(std::make_unique<afford::introspection::RawReader>(
          sinks, prefix + t.name, t.type, afford::runtime::QoS(expected[t.name].size() + 1).reliable(),
          [&, name = t.name](afford::introspection::RawSample&& s) {
            std::lock_guard<std::mutex> lock(mutex);
            got[name].push_back({std::move(s.cdr), std::chrono::steady_clock::now()});
          }));
    }
    bt::Player player(session, path, options);
    EXPECT_TRUE(player.problems().empty());
    const auto start = std::chrono::steady_clock::now();
    const bt::PlayStats stats = player.play();
    EXPECT_EQ(stats.published, reader.metadata().message_count);
    EXPECT_EQ(stats.refused, 0u);
    const auto arrived = [&] {
      std::lock_guard<std::mutex> lock(mutex);
      for (const auto& [topic, messages] : expected)
        if (got[topic].size() < messages.size()) return false;
      return true;
    };
    EXPECT_TRUE(wait_until(arrived, 10s));
    std::lock_guard<std::mutex> lock(mutex);
    // The player's time base is set once its subscribers are matched: lateness is measured from
    // the earliest arrival (the message at `first`, or later ones when it took a while).
    auto earliest = std::chrono::steady_clock::time_point::max();
    std::int64_t earliest_t = 0;
    for (const auto& [topic, messages] : expected)
      for (std::size_t i = 0; i < std::min(messages.size(), got[topic].size()); ++i)
        if (got[topic][i].at < earliest) earliest = got[topic][i].at, earliest_t = messages[i].recv_timestamp;
    for (const auto& [topic, messages] : expected) {
      SCOPED_TRACE(topic);
      ASSERT_EQ(got[topic].size(), messages.size());
      for (std::size_t i = 0; i < messages.size(); ++i) {
        EXPECT_EQ(got[topic][i].cdr, messages[i].data) << "message " << i;
        const auto scaled = [](std::int64_t ns) { return std::chrono::nanoseconds(static_cast<std::int64_t>(static_cast<double>(ns) / kRate)); };
        EXPECT_GE(got[topic][i].at, start + scaled(messages[i].recv_timestamp - first)) << "message " << i << " came before its time";
        EXPECT_LE(got[topic][i].at, earliest + scaled(messages[i].recv_timestamp - earliest_t) + 2s)
            << "message " << i << " came long after its time";
      }
    }
    ++played_bags;
  }
  EXPECT_GE(played_bags, 14);
}
