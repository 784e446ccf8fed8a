// Playing a bag back onto live topics, as `ros2 bag play` (rosbag2_transport Player): messages
// released at their recorded receive times (from the bag's starting_time, plus --start-offset),
// scaled by the rate, optionally looped; chosen topics, remapped names; each topic published with
// the QoS its recording offered when every offer agrees (history reset to keep_last 10), else
// the default (reliable, volatile, keep_last 10), or an override; `/clock` published at a rate
// or before each message of chosen topics. Bag time runs on rosbag2's TimeControllerClock model:
// bag time `t0` at steady time `s0`, advancing `rate` times as fast, frozen while paused, jumped
// by a step or a seek. Pause, resume, toggle, step, burst, rate and seek work from any thread
// (the CLI's keyboard and the rosbag2_interfaces services of control_services.hpp); all
// publishing happens on the thread that runs play().
#pragma once

#include <atomic>
#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "afford_introspection/tools.hpp"
#include "afford_runtime/qos.hpp"

namespace afford::bag_transport {

struct PlayOptions {
  double rate = 1.0;                        // 0 or less: as fast as it goes
  bool loop = false;
  std::int64_t start_offset_ns = 0;         // skip messages before starting_time + this
  std::vector<std::string> topics;          // empty: all
  std::map<std::string, std::string> remap; // recorded name -> published name
  double clock_hz = 0;                      // > 0: publish rosgraph_msgs/msg/Clock on /clock
  // Publish /clock just before each message of these topics (rosbag2's --clock-topics), or of
  // every topic (--clock-topics-all); with or without clock_hz.
  std::vector<std::string> clock_topics;
  bool clock_topics_all = false;
  // Stop once a message is later than starting_time + start offset + this (rosbag2's
  // --playback-duration; negative: play to the end; 0: play nothing).
  std::int64_t playback_duration_ns = -1;
  std::map<std::string, runtime::QoS> qos_overrides;  // per recorded topic name
  bool start_paused = false;
  // Wait this long for each topic's first subscriber before playing (none: do not wait).
  std::chrono::milliseconds wait_for_subscribers{0};
  // After the last message, wait at most this long until every reliable reader has acknowledged
  // what was played (rosbag2's --wait-for-all-acked; 0: as long as it takes; negative: do not
  // wait). rosbag2 does not wait by default; we wait up to 5 s, because a player that exits with
  // samples unacknowledged loses the end of the bag for a reader slower than the player.
  std::chrono::milliseconds wait_for_all_acked{5000};
};

struct PlayStats {
  std::uint64_t published = 0, refused = 0;  // refused: the writer did not take the sample
  std::map<std::string, std::uint64_t> per_topic;
  int loops = 0;
  std::vector<std::string> unacknowledged;   // topics whose readers had not acknowledged all in time
};

// A `--qos-profile-overrides-path` file, as rosbag2 reads it: a map of topic name to
// {history, depth, reliability, durability}. std::runtime_error naming the file and the entry.
std::map<std::string, runtime::QoS> read_qos_overrides(const std::filesystem::path& file);

class Player {
 public:
  // BagError for a bag that cannot be opened; std::runtime_error for topics of different
  // serialization formats (rosbag2 refuses them too), a type whose IDL is not installed, or a
  // serialization format other than cdr.
  Player(introspection::Session& session, const std::filesystem::path& bag, PlayOptions options);
  ~Player();
  Player(const Player&) = delete;
  Player& operator=(const Player&) = delete;

  // Blocks until the bag (every loop) is played or stop() is called.
  PlayStats play();
  void pause();
  void resume();
  void toggle_paused();
  bool is_paused() const;
  // While paused: publishes the next message at once (waiting for play() to be running) and
  // moves bag time to it; false when not paused, at the end of the bag, or stopped.
  bool play_next();
  // play_next() up to `n` times; how many were published.
  std::size_t burst(std::size_t n);
  // false (and nothing changes) for a rate of 0 or less, as rosbag2.
  bool set_rate(double rate);
  double get_rate() const;  // 0 while playing as fast as it goes
  // Playback goes on from the first message at or after `bag_time_ns` (clamped to the bag's
  // starting_time), with bag time set to it; paused stays paused.
  void seek(std::int64_t bag_time_ns);
  // The bag time now (what /clock publishes).
  std::int64_t now() const;
  void stop();
  std::vector<std::string> problems() const;  // damage found in the bag's files

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afford::bag_transport
