// metadata.yaml, as rosbag2 writes and reads it (rosbag2_storage/yaml.hpp): the bag's storage id,
// files, duration, start, counts and topics. Reading accepts every version rosbag2 has written
// (4 to 9: the QoS profiles as a YAML string up to 8, a sequence with string enums in 9);
// writing produces version 9 (Jazzy), or 5 (Humble) on request.
#pragma once

#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "afford_bag/bag_types.hpp"

namespace afford::bag {

struct TopicInformation {
  TopicMetadata topic_metadata;
  std::uint64_t message_count = 0;
};

struct FileInformation {
  std::string path;                    // relative to the bag folder
  std::int64_t starting_time = 0;      // ns since epoch
  std::int64_t duration = 0;           // ns
  std::uint64_t message_count = 0;
};

struct BagMetadata {
  int version = 9;
  std::uint64_t bag_size = 0;          // bytes of the storage files; never serialized (as rosbag2)
  std::string storage_identifier;      // "mcap" or "sqlite3"
  std::vector<std::string> relative_file_paths;
  std::vector<FileInformation> files;
  std::int64_t duration = 0;           // ns: last receive time - starting_time
  std::int64_t starting_time = 0;      // ns since epoch
  std::uint64_t message_count = 0;
  std::vector<TopicInformation> topics_with_message_count;
  std::string compression_format, compression_mode;
  std::map<std::string, std::string> custom_data;
  std::string ros_distro;
};

inline constexpr const char* kMetadataFile = "metadata.yaml";

// `text` with or without the top-level `rosbag2_bagfile_information` key. BagError naming
// `name_for_errors` for YAML that does not parse or lacks a required field.
BagMetadata parse_metadata(const std::string& text, const std::filesystem::path& name_for_errors);
BagMetadata read_metadata(const std::filesystem::path& bag_folder);
// `version` 9 or 5; `top_level_key` false gives the text rosbag2 embeds in MCAP/sqlite3 files.
std::string format_metadata(const BagMetadata& metadata, int version = 9, bool top_level_key = true);
// Written to a temporary name and renamed, so a reader never sees half a file.
void write_metadata(const BagMetadata& metadata, const std::filesystem::path& bag_folder, int version = 9);

// The `ros_distro` field of an embedded BagMetadata YAML, or "" (also for unparsable text).
std::string ros_distro_from_serialized_metadata(const std::string& text);

}  // namespace afford::bag
