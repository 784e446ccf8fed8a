// SnapshotCache keeps the newest messages within its byte and time bounds, as rosbag2's
// circular message cache: older ones are pushed out, oversized and out-of-order ones refused,
// and take() empties it.
#include <gtest/gtest.h>

#include "afford_bag/snapshot_cache.hpp"

using afford::bag::BagMessage;
using afford::bag::SnapshotCache;

namespace {

BagMessage message(std::int64_t t, std::size_t bytes) {
  BagMessage m;
  m.topic = "/t";
  m.recv_timestamp = m.send_timestamp = t;
  m.data.assign(bytes, static_cast<std::uint8_t>(t));
  return m;
}

std::vector<std::int64_t> times(const std::deque<BagMessage>& held) {
  std::vector<std::int64_t> out;
  for (const auto& m : held) out.push_back(m.recv_timestamp);
  return out;
}

}  // namespace

TEST(SnapshotCache, SizeBoundKeepsTheNewestThatFit) {
  SnapshotCache cache(250, 0);
  for (int t = 1; t <= 10; ++t) EXPECT_TRUE(cache.push(message(t, 100)));
  EXPECT_EQ(cache.bytes(), 200u);
  EXPECT_EQ(cache.evicted(), 8u);
  EXPECT_FALSE(cache.push(message(11, 251))) << "larger than the whole cache";
  EXPECT_TRUE(cache.push(message(12, 250)));
  EXPECT_EQ(times(cache.take()), (std::vector<std::int64_t>{12}));
  EXPECT_EQ(cache.size(), 0u);
  EXPECT_EQ(cache.bytes(), 0u);
}

TEST(SnapshotCache, DurationBoundKeepsTheNewestSpan) {
  SnapshotCache cache(0, 30);
  for (std::int64_t t = 0; t <= 100; t += 10) cache.push(message(t, 1000));
  EXPECT_EQ(times(cache.take()), (std::vector<std::int64_t>{70, 80, 90, 100})) << "newest - oldest <= 30";
  cache.push(message(200, 1));
  EXPECT_FALSE(cache.push(message(150, 1))) << "received before the oldest held";
  EXPECT_TRUE(cache.push(message(200, 1))) << "same time is fine";
  EXPECT_EQ(cache.size(), 2u);
}

TEST(SnapshotCache, BothBoundsAtOnceAndNeitherRefused) {
  SnapshotCache cache(300, 1000);
  for (std::int64_t t = 0; t < 10; ++t) cache.push(message(t, 100));
  EXPECT_EQ(times(cache.take()), (std::vector<std::int64_t>{7, 8, 9}));
  EXPECT_THROW(SnapshotCache(0, 0), std::invalid_argument);
}
