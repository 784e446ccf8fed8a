// How an MCAP file is laid out, for `afford bag info --verbose` and for tests of the writer
// (ROS 2 profile, chunked, indexed, the rosbag2 metadata record).
#pragma once

#include <filesystem>
#include <string>
#include <vector>

namespace afford::bag {

struct McapLayout {
  std::string profile, library;          // Header record
  bool has_footer = false;               // false: truncated, or still being written
  bool used_summary = false;             // the summary section was complete and was used
  int chunk_count = 0;                   // chunks (or messages outside chunks) found
  std::vector<std::string> compressions; // of the chunks, as found (scanned files only)
  std::vector<std::string> metadata_names;  // Metadata records ("rosbag2")
};

McapLayout inspect_mcap(const std::filesystem::path& file);

}  // namespace afford::bag
