// afford_components::SubscriberGate: holds a source's stream back until its consumers are there.
// Counting a reader on the writer's side is not enough: a reader in another process matches on
// its own side a round trip later (with DDS Security, after the crypto token exchange), and a
// volatile reader misses what was written before. So the counts the source waits for must have
// held for `grace` seconds before the first message; after that the gate follows the counts alone
// (a consumer that leaves holds the stream until one is back).
#pragma once

#include <chrono>
#include <optional>

namespace afford_components {

class SubscriberGate {
 public:
  using Clock = std::chrono::steady_clock;

  // `grace` in seconds (>= 0; 0: open as soon as the counts are met).
  explicit SubscriberGate(double grace = 0.5) : grace_(grace) {}

  // Whether the stream may go on, given whether the subscriber counts are met now.
  bool open(bool enough, Clock::time_point now = Clock::now()) {
    if (!enough) {
      if (!settled_) since_.reset();
      return false;
    }
    if (!settled_) {
      if (!since_) since_ = now;
      settled_ = now - *since_ >= std::chrono::duration<double>(grace_);
    }
    return settled_;
  }

  // A new stream (rewound, reconfigured) waits for its grace again.
  void reset(double grace) {
    grace_ = grace;
    settled_ = false;
    since_.reset();
  }

 private:
  double grace_;
  bool settled_ = false;
  std::optional<Clock::time_point> since_;
};

}  // namespace afford_components
