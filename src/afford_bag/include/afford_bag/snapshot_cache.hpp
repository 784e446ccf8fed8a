// The message cache of a recorder in snapshot mode, as rosbag2's MessageCacheCircularBuffer
// (rosbag2_cpp cache/message_cache_circular_buffer.cpp; the duration bound is rosbag2's
// --max-cache-duration, ros2/rosbag2#2289): the newest messages, at most `max_bytes` of payload
// and spanning at most `max_duration_ns` of receive time (0: no bound of that kind; one of the
// two must be set). A message pushes out the oldest ones until it fits; a message larger than
// the whole size bound, or received before the oldest one held, is refused.
#pragma once

#include <cstdint>
#include <deque>
#include <stdexcept>

#include "afford_bag/bag_types.hpp"

namespace afford::bag {

class SnapshotCache {
 public:
  SnapshotCache(std::uint64_t max_bytes, std::int64_t max_duration_ns) : max_bytes_(max_bytes), max_duration_(max_duration_ns) {
    if (max_bytes == 0 && max_duration_ns <= 0)
      throw std::invalid_argument("snapshot mode needs a cache size or a cache duration greater than 0");
  }

  // False when the message is refused (too large, or older than the oldest held).
  bool push(BagMessage message) {
    const std::uint64_t size = message.data.size();
    if (max_bytes_ > 0 && size > max_bytes_) return false;
    if (!messages_.empty() && message.recv_timestamp < messages_.front().recv_timestamp) return false;
    while (max_bytes_ > 0 && bytes_ + size > max_bytes_) pop_oldest();
    while (max_duration_ > 0 && !messages_.empty() && message.recv_timestamp - messages_.front().recv_timestamp > max_duration_)
      pop_oldest();
    bytes_ += size;
    messages_.push_back(std::move(message));
    return true;
  }

  // Hands over what is held, oldest first, and empties the cache (rosbag2 swaps its two buffers:
  // what one snapshot wrote is not written again by the next).
  std::deque<BagMessage> take() {
    std::deque<BagMessage> out;
    out.swap(messages_);
    bytes_ = 0;
    return out;
  }

  std::size_t size() const { return messages_.size(); }
  std::uint64_t bytes() const { return bytes_; }
  std::uint64_t evicted() const { return evicted_; }

 private:
  void pop_oldest() {
    bytes_ -= messages_.front().data.size();
    messages_.pop_front();
    ++evicted_;
  }

  std::uint64_t max_bytes_;
  std::int64_t max_duration_;
  std::deque<BagMessage> messages_;
  std::uint64_t bytes_ = 0, evicted_ = 0;
};

}  // namespace afford::bag
