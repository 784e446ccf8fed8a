// One storage file of a bag (rosbag2's storage plugins): MCAP (`<bag>_<N>.mcap`, the default since
// Iron) or sqlite3 (`<bag>_<N>.db3`, Humble's). A reader opens whatever is readable and says
// what is not: a truncated MCAP, a damaged chunk or a missing table becomes a line in
// `problems()` and everything else is still read; only a file that is not a bag at all throws.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "afford_bag/bag_types.hpp"

namespace afford::bag {

struct StorageSummary {
  std::vector<TopicMetadata> topics;                     // in the order the file declares them
  std::map<std::string, std::uint64_t> message_counts;   // per topic name (0 for declared-only topics)
  std::uint64_t message_count = 0;
  std::int64_t starting_time = 0, ending_time = 0;       // ns, receive times of the first and last message
  std::vector<MessageDefinition> definitions;            // one per type, as embedded (may be empty)
  std::string ros_distro;                                // as the file records it, or empty
};

class StorageReader {
 public:
  virtual ~StorageReader() = default;
  virtual const std::filesystem::path& path() const = 0;
  virtual std::string storage_identifier() const = 0;    // "mcap" or "sqlite3"
  virtual const StorageSummary& summary() const = 0;
  // The next message in receive-time order (equal times in file order); false at the end.
  virtual bool read_next(BagMessage& out) = 0;
  virtual void rewind() = 0;
  // What could not be read, one line each, naming the place; empty for an intact file.
  virtual const std::vector<std::string>& problems() const = 0;
};

// By content (MCAP magic, SQLite header), not by extension. BagError when the file is missing,
// unreadable, or neither format.
std::unique_ptr<StorageReader> open_storage(const std::filesystem::path& file);

struct StorageOptions {
  std::string storage_id = "mcap";          // "mcap" or "sqlite3"
  // MCAP: chunk compression "", "lz4" or "zstd" (rosbag2's zstd_fast / zstd_small presets), level.
  std::string compression;
  int compression_level = 1;
  std::uint64_t chunk_size = 768 * 1024;    // libmcap's default; a chunk is closed when it is this big
  // A chunk is also closed once it spans this much receive time, so a killed recorder loses at
  // most this much (the "MCAP chunks closed at least once a second").
  std::int64_t max_chunk_duration_ns = 1'000'000'000;
  // sqlite3: WAL journal and synchronous=NORMAL (rosbag2's `resilient` preset) instead of the
  // write-optimised MEMORY/OFF; schema 4 (Iron+, definitions embedded) or 3 (Humble).
  bool resilient = true;
  int sqlite_schema_version = 4;
  std::string ros_distro;                   // written into the file (sqlite3 schema table)
};

class StorageWriter {
 public:
  virtual ~StorageWriter() = default;
  virtual const std::filesystem::path& path() const = 0;
  // Declares a topic before its first message; again with the same name is a no-op.
  virtual void create_topic(const TopicMetadata& topic, const MessageDefinition& definition) = 0;
  // BagError for a topic that was not created.
  virtual void write(const BagMessage& message) = 0;
  // Makes everything written so far durable as a complete unit (closes the open MCAP chunk,
  // commits the sqlite3 transaction).
  virtual void flush() = 0;
  // Finishes the file (MCAP summary and footer); `serialized_metadata` is the bag's metadata YAML
  // that rosbag2 (Jazzy) stores inside the file. Called by the destructor when not called.
  virtual void close(const std::string& serialized_metadata = {}) = 0;
  virtual std::uint64_t bytes_written() const = 0;
};

// The file must not exist. BagError when it cannot be created.
std::unique_ptr<StorageWriter> create_storage(const std::filesystem::path& file, const StorageOptions& options);

// ".mcap" / ".db3"; BagError for an unknown storage id.
std::string storage_extension(const std::string& storage_id);

}  // namespace afford::bag
