// The MCAP storage writer (see mcap_writer.cpp).
#pragma once

#include <fstream>
#include <map>
#include <vector>

#include "afford_bag/storage.hpp"
#include "byte_io.hpp"
#include "mcap_records.hpp"

namespace afford::bag::detail {

class McapWriter final : public StorageWriter {
 public:
  McapWriter(std::filesystem::path file, const StorageOptions& options);
  ~McapWriter() override;

  const std::filesystem::path& path() const override { return path_; }
  void create_topic(const TopicMetadata& topic, const MessageDefinition& definition) override;
  void write(const BagMessage& message) override;
  void flush() override;
  void close(const std::string& serialized_metadata) override;
  std::uint64_t bytes_written() const override { return offset_ + chunk_.size(); }

 private:
  struct ChunkIndexEntry {
    std::uint64_t start = 0, end = 0, offset = 0, length = 0;
    std::map<std::uint16_t, std::uint64_t> message_index_offsets;
    std::uint64_t message_index_length = 0, compressed_size = 0, uncompressed_size = 0;
  };
  void emit(const std::uint8_t* data, std::size_t n);
  void emit(const ByteWriter& w);
  void close_chunk();

  std::filesystem::path path_;
  StorageOptions options_;
  std::ofstream out_;
  std::uint64_t offset_ = 0;
  bool closed_ = false;
  std::vector<McapSchema> schemas_;
  std::vector<McapChannel> channels_;
  std::map<std::string, std::uint16_t> schema_of_, channel_of_;
  ByteWriter chunk_;
  std::uint64_t chunk_start_ = 0, chunk_end_ = 0;
  std::map<std::uint16_t, std::vector<std::pair<std::uint64_t, std::uint64_t>>> chunk_index_;
  std::vector<ChunkIndexEntry> chunk_indexes_;
  McapStatistics stats_;
};

}  // namespace afford::bag::detail
