// Recording live topics into a bag, as `ros2 bag record` (rosbag2_transport Recorder): topics
// named, matched by a regex, or all, minus exclusions; new topics picked up as they appear; each
// subscribed with the QoS its publishers offer (reliable and transient-local only when every
// publisher is, as rosbag2's adapt_request_to_offers), the offers stored as rosbag2 stores them,
// the type's full definition embedded. Samples are queued on the DDS listener thread and written
// by a thread of the recorder's own, so a slow disk never blocks DDS; the bag is flushed (MCAP
// chunk closed, sqlite3 transaction committed) every flush_interval (half a second).
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "afford_bag/bag_writer.hpp"
#include "afford_introspection/tools.hpp"

namespace afford::bag_transport {

struct RecordOptions {
  std::filesystem::path uri;                 // the new bag folder
  bag::StorageOptions storage;
  bag::SplitOptions split;
  std::vector<std::string> topics;           // exact names ("/camera/color/image_raw")
  bool all = false;                          // every topic (but hidden ones and exclusions)
  std::string regex;                         // topics matching this ECMAScript regex too
  std::string exclude_regex;                 // never these
  std::vector<std::string> exclude_topics;
  bool include_hidden = false;               // topics with a "/_" part
  std::chrono::milliseconds discovery_interval{100};  // rosbag2's --polling-interval
  // The open chunk or transaction is made durable this often, so a recorder killed with SIGKILL
  // loses at most this much (plus the samples still queued).
  std::chrono::milliseconds flush_interval{500};
  // rosbag2's --snapshot-mode: messages are kept in a SnapshotCache (afford_bag/snapshot_cache.hpp)
  // of at most max_cache_size bytes (rosbag2's default: 100 MiB) and max_cache_duration seconds
  // (0: no bound; not both 0) and written only by take_snapshot(); what is cached at stop() is
  // not written (as rosbag2). Outside snapshot mode the two bounds do nothing here (rosbag2's
  // write cache is the recorder's queue, which never drops).
  bool snapshot_mode = false;
  std::uint64_t max_cache_size = 100 * 1024 * 1024;
  std::uint32_t max_cache_duration = 0;
};

struct RecordStats {
  std::uint64_t messages = 0, bytes = 0;    // written to the bag
  std::uint64_t received = 0;                // taken from DDS
  // Snapshot mode: snapshots written, messages pushed out of the cache (or refused by it), held now.
  std::uint64_t snapshots = 0, evicted = 0, cached = 0;
  std::map<std::string, std::uint64_t> per_topic;
  std::size_t max_queue = 0;                 // most samples waiting for the writer at once
  std::vector<std::string> problems;         // topics that could not be recorded, and why
  // Writing failed (a full disk, an unwritable folder): nothing more is written; the reason is
  // the last of `problems`. The recording should end (afford bag record then exits with 1).
  bool write_failed = false;
};

class Recorder {
 public:
  // BagError when the bag cannot be created; std::invalid_argument for a bad regex, nothing to
  // record, or snapshot mode with both cache bounds 0.
  Recorder(introspection::Session& session, RecordOptions options);
  ~Recorder();  // stop()
  Recorder(const Recorder&) = delete;
  Recorder& operator=(const Recorder&) = delete;

  // Subscribes to what matches now and keeps discovering until stop().
  void start();
  // Unsubscribes, writes every queued sample, closes the bag (metadata.yaml). Idempotent. Throws
  // BagError when closing fails (e.g. the disk is full: no metadata.yaml; `afford bag reindex`
  // rebuilds it from what reached the disk); the bag counts as closed all the same.
  void stop();
  // Snapshot mode: writes what the cache holds (everything received until now that is within its
  // bounds) and flushes it, before returning; false outside snapshot mode, before start(), after
  // stop() or once writing failed.
  bool take_snapshot();
  bool snapshot_mode() const;
  RecordStats stats() const;
  std::vector<std::string> recorded_topics() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace afford::bag_transport
