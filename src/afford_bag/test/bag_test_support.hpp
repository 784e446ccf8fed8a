// Shared by afford_bag's tests: where the real rosbag2 bags are, and
// messages that look like CDR (the 4-byte encapsulation header, then a payload).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>

#include "afford_bag/bag_types.hpp"
#include "afford_test_support/temp_dir.hpp"

namespace afford::bag::testing {

inline std::filesystem::path rosbag2_dir() {
  if (const char* env = std::getenv("AFFORD_ROSBAG2_DIR"); env && *env) return env;
  return AFFORD_DEFAULT_ROSBAG2_DIR;
}

using afford::testing::TempDir;

inline BagMessage cdr_message(const std::string& topic, std::int64_t t, std::size_t payload, std::uint32_t seed) {
  BagMessage m;
  m.topic = topic;
  m.recv_timestamp = t;
  m.send_timestamp = t - 1000;
  m.data = {0x00, 0x01, 0x00, 0x00};
  std::mt19937 rng(seed);
  for (std::size_t i = 0; i < payload; ++i) m.data.push_back(static_cast<std::uint8_t>(rng()));
  return m;
}

}  // namespace afford::bag::testing

#define AFFORD_REQUIRE_ROSBAG2(var)                                                           \
  const std::filesystem::path var = ::afford::bag::testing::rosbag2_dir();                    \
  if (!std::filesystem::exists(var))                                                          \
  GTEST_SKIP() << "real rosbag2 bags missing: " << var.string()                               \
               << " (set AFFORD_ROSBAG2_DIR or put them at ../shared/rosbag2)"
