// OrderedPrefetch: every result once, in order, never more than `depth` ahead, an exception in its
// own place, and a prefetch dropped with its worker blocked does not hang.
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <random>
#include <stdexcept>
#include <thread>

#include "afford_streaming/ordered_prefetch.hpp"

using afford::streaming::OrderedPrefetch;

TEST(OrderedPrefetch, EveryResultOnceInOrderAndNeverMoreThanDepthAhead) {
  constexpr std::size_t kCount = 300, kDepth = 4;
  std::atomic<std::size_t> taken{0}, produced{0}, most_ahead{0};
  OrderedPrefetch<std::size_t> p(kCount, kDepth, [&](std::size_t i) {
    // Uneven work on both sides, so that sometimes the worker waits and sometimes the consumer.
    if (i % 7 == 0) std::this_thread::sleep_for(std::chrono::microseconds(300));
    const std::size_t ahead = i - taken.load();
    for (auto m = most_ahead.load(); ahead > m && !most_ahead.compare_exchange_weak(m, ahead);) {}
    ++produced;
    return i * 10;
  });
  std::mt19937 rng(3);
  for (std::size_t i = 0; i < kCount; ++i) {
    if (rng() % 5 == 0) std::this_thread::sleep_for(std::chrono::microseconds(500));
    ASSERT_EQ(p.take(), i * 10);
    ++taken;
    EXPECT_LE(p.ready(), kDepth);
  }
  EXPECT_EQ(produced.load(), kCount);
  EXPECT_EQ(p.taken(), kCount);
  EXPECT_LE(most_ahead.load(), kDepth);
  EXPECT_GE(most_ahead.load(), 1u);   // it did work ahead
  EXPECT_THROW(p.take(), std::out_of_range);
}

TEST(OrderedPrefetch, AnErrorIsRethrownInItsPlaceAndTheRestStillComes) {
  OrderedPrefetch<int> p(6, 2, [](std::size_t i) {
    if (i == 2 || i == 3) throw std::runtime_error("frame " + std::to_string(i) + " is bad");
    return static_cast<int>(i);
  });
  EXPECT_EQ(p.take(), 0);
  EXPECT_EQ(p.take(), 1);
  for (int bad : {2, 3}) {
    try {
      p.take();
      ADD_FAILURE() << "no error for " << bad;
    } catch (const std::runtime_error& e) {
      EXPECT_EQ(std::string(e.what()), "frame " + std::to_string(bad) + " is bad");
    }
  }
  EXPECT_EQ(p.take(), 4);
  EXPECT_EQ(p.take(), 5);
}

TEST(OrderedPrefetch, DroppedBeforeEverythingIsTakenStopsItsWorker) {
  std::atomic<std::size_t> produced{0};
  {
    OrderedPrefetch<int> p(1000, 3, [&](std::size_t) { return static_cast<int>(++produced); });
    EXPECT_EQ(p.take(), 1);
    while (p.ready() < 3) std::this_thread::yield();   // the worker now waits for room
  }
  EXPECT_LE(produced.load(), 4u);
}
