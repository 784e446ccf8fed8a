// The benchmark behind `afford bench bag`: a camera rig recorded through real participants. A
// child process (forked before any DDS entity exists) publishes `cameras` RGB-D cameras at 30 Hz
// (each a 640x480 rgb8 color image, a 640x480 16UC1 depth image and a CameraInfo) and the
// pipeline's small per-frame topics (afford_msgs Skeleton and ObjectDetectionArray), reliable,
// for `seconds`; this process records them with a Recorder and measures:
// - messages lost: published (counted by the publisher) against those in the bag (goal 0);
// - the recording process's CPU time (getrusage: DDS reception, queueing and writing) per MB
//   written;
// - the bag writer's throughput, writing the recorded messages again from memory into a new bag
//   of the same storage, against the same payloads written with plain std::ofstream calls and
//   against `cp` of the recorded bag's file, on the same disk, each timed until its files are
//   fsynced (after a sync, so that no phase pays for another's dirty pages);
// - playback at the maximum rate (Player, rate 0) into subscribers in the child, with the bag's
//   QoS (keep_last 10, as rosbag2) and with keep_all: MB/s of bag data published, how many arrived.
#pragma once

#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>

namespace afford::bag_transport::bench {

struct Options {
  int cameras = 2;
  double seconds = 5;
  double hz = 30;
  std::string storage = "mcap";          // or sqlite3
  std::filesystem::path work_dir;        // bags are written here (default: a temporary folder), then removed
  int domain_id = -1;                    // -1: $ROS_DOMAIN_ID
  bool keep = false;                     // keep the bags
  int rounds = 3;                        // the write phases take turns this many times (medians)
};

struct Result {
  std::uint64_t published = 0, refused = 0, recorded = 0, lost = 0;
  double published_mb = 0, bag_mb = 0;
  double recorder_cpu_s = 0, cpu_s_per_mb = 0;
  double record_wall_s = 0;
  std::size_t max_queue = 0;
  double writer_mb_s = 0, plain_write_mb_s = 0, cp_mb_s = 0;   // same bytes, same disk
  double playback_mb_s = 0, playback_keep_all_mb_s = 0;
  std::uint64_t played = 0, play_received = 0, played_keep_all = 0, play_keep_all_received = 0;
};

// Throws std::runtime_error when the child cannot be started or the recording fails.
Result run(const Options& options, std::ostream& out);

}  // namespace afford::bag_transport::bench
