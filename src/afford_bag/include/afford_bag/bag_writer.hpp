// A bag folder being written, as rosbag2's SequentialWriter: `<uri>/<name>_<N>.<ext>` storage
// files, split by size or duration, and metadata.yaml written at close (also embedded in each
// file, as Jazzy does). The recorder and `afford bag convert` write through this.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "afford_bag/metadata.hpp"
#include "afford_bag/storage.hpp"

namespace afford::bag {

struct SplitOptions {
  std::uint64_t max_bagfile_size = 0;       // bytes; 0 = never split by size (rosbag2: -b)
  std::int64_t max_bagfile_duration = 0;    // ns; 0 = never split by duration (rosbag2: -d, seconds)
};

inline constexpr std::uint64_t kMinimumSplitSize = 1024;  // rosbag2's get_minimum_split_file_size

class BagWriter {
 public:
  // `uri` must not exist (BagError otherwise, as rosbag2). Split sizes below 1024 bytes are refused.
  BagWriter(const std::filesystem::path& uri, StorageOptions storage, SplitOptions split = {});
  ~BagWriter();  // closes
  BagWriter(const BagWriter&) = delete;
  BagWriter& operator=(const BagWriter&) = delete;

  void create_topic(const TopicMetadata& topic, const MessageDefinition& definition = {});
  void write(const BagMessage& message);  // BagError for a topic never created
  void flush();
  // Finishes the open file and writes metadata.yaml; idempotent.
  void close();
  const BagMetadata& metadata() const { return metadata_; }
  const std::filesystem::path& uri() const { return uri_; }

 private:
  void open_next_file();
  void finish_file();

  std::filesystem::path uri_;
  StorageOptions storage_;
  SplitOptions split_;
  std::unique_ptr<StorageWriter> file_;
  BagMetadata metadata_;
  std::vector<std::pair<TopicMetadata, MessageDefinition>> topics_;
  std::map<std::string, std::size_t> topic_index_;
  FileInformation current_;
  bool any_message_ = false, closed_ = false;
  std::int64_t last_time_ = 0;
};

}  // namespace afford::bag
