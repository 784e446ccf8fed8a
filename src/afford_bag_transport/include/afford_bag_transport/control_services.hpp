// The services rosbag2's player and recorder offer (rosbag2_interfaces), served for a Player or
// a Recorder by a node of their own on the session's context, named as rosbag2 names them:
// `/rosbag2_player/{pause, resume, toggle_paused, is_paused, play_next, burst, set_rate,
// get_rate, seek}` (rosbag2_transport player.cpp create_control_services) and, in snapshot mode,
// `/rosbag2_recorder/snapshot` (recorder.cpp). Each server spins its node on a thread of its
// own, so a call that waits (play_next, burst) never holds up the player or the DDS threads.
#pragma once

#include <memory>
#include <string>

#include "afford_runtime/context.hpp"

namespace afford::bag_transport {

class Player;
class Recorder;

class PlayerServices {
 public:
  // `player` must outlive this.
  PlayerServices(std::shared_ptr<runtime::Context> ctx, Player& player, const std::string& node_name = "rosbag2_player");
  ~PlayerServices();
  PlayerServices(const PlayerServices&) = delete;
  PlayerServices& operator=(const PlayerServices&) = delete;
  std::string node_name() const;  // fully qualified

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

class RecorderServices {
 public:
  // `recorder` must outlive this; ~/snapshot only when it records in snapshot mode (as rosbag2).
  RecorderServices(std::shared_ptr<runtime::Context> ctx, Recorder& recorder, const std::string& node_name = "rosbag2_recorder");
  ~RecorderServices();
  RecorderServices(const RecorderServices&) = delete;
  RecorderServices& operator=(const RecorderServices&) = delete;
  std::string node_name() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afford::bag_transport
