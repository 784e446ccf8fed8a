// A whole bag, as `ros2 bag play` and `ros2 bag info` open it (rosbag2_cpp SequentialReader,
// Info): a folder with metadata.yaml and the storage files it lists, read one after the other,
// or a single storage file (its metadata then comes from the file itself).
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "afford_bag/metadata.hpp"
#include "afford_bag/storage.hpp"

namespace afford::bag {

class BagReader {
 public:
  // BagError when `bag` is neither a storage file nor a folder with metadata.yaml, or a file the
  // metadata lists is missing or not a bag file. Damage inside a file is in problems().
  explicit BagReader(const std::filesystem::path& bag);
  ~BagReader();
  BagReader(BagReader&&) noexcept;
  BagReader& operator=(BagReader&&) noexcept;

  const BagMetadata& metadata() const { return metadata_; }
  // Every topic of every file, first declaration wins, in file order.
  const std::vector<TopicMetadata>& topics() const { return topics_; }
  const std::vector<MessageDefinition>& definitions() const { return definitions_; }
  const std::vector<std::filesystem::path>& files() const { return files_; }

  // The next message: file after file, each in receive-time order. False at the end.
  bool read_next(BagMessage& out);
  void rewind();
  // Each file's problems, prefixed with its name.
  std::vector<std::string> problems() const;
  // Where metadata.yaml disagrees with the storage files (message counts per topic and in all,
  // topics and types, start and duration), one line each; empty when they agree.
  std::vector<std::string> check_metadata() const;

 private:
  std::filesystem::path bag_;
  BagMetadata metadata_;
  std::vector<std::filesystem::path> files_;
  std::vector<std::unique_ptr<StorageReader>> readers_;
  std::vector<TopicMetadata> topics_;
  std::vector<MessageDefinition> definitions_;
  std::size_t current_ = 0;
};

// The metadata rosbag2 would write for these storage files (counts, topics, times from the files
// themselves): what `reindex` writes and what a single file's info shows. `bag_folder` makes the
// paths relative.
BagMetadata metadata_from_storage(const std::vector<std::unique_ptr<StorageReader>>& readers,
                                  const std::filesystem::path& bag_folder);

// The storage files of a bag folder that `ros2 bag reindex` would take: names `<x>_<N>.<ext>`,
// sorted by N (rosbag2_cpp reindexer.cpp), of one storage kind (".mcap" or ".db3", whichever the
// folder holds; BagError when it holds both or neither).
std::vector<std::filesystem::path> storage_files_of(const std::filesystem::path& bag_folder);

// Rebuilds metadata.yaml from the storage files; returns it. Problems found are appended to
// `problems` (the damaged parts are left out of the counts).
BagMetadata reindex(const std::filesystem::path& bag_folder, std::vector<std::string>* problems = nullptr);

// `ros2 bag info`'s text for `metadata` (rosbag2_py format_bag_metadata.cpp).
std::string format_info(const BagMetadata& metadata);

}  // namespace afford::bag
