// MCAP's opcodes and the fields afford_bag uses (the MCAP specification, "Records"; the ros2
// profile of its appendix: channel metadata `offered_qos_profiles`, message encoding `cdr`).
#pragma once

#include <cstdint>
#include <map>
#include <string>
#include <vector>

namespace afford::bag::detail {

inline constexpr std::uint8_t kMcapMagic[8] = {0x89, 'M', 'C', 'A', 'P', '0', '\r', '\n'};
inline constexpr std::size_t kRecordPrefix = 1 + 8;          // opcode + uint64 length
inline constexpr std::size_t kFooterRecord = kRecordPrefix + 8 + 8 + 4;

enum class Op : std::uint8_t {
  Header = 0x01, Footer = 0x02, Schema = 0x03, Channel = 0x04, Message = 0x05, Chunk = 0x06,
  MessageIndex = 0x07, ChunkIndex = 0x08, Attachment = 0x09, AttachmentIndex = 0x0A,
  Statistics = 0x0B, Metadata = 0x0C, MetadataIndex = 0x0D, SummaryOffset = 0x0E, DataEnd = 0x0F,
};

struct McapSchema {
  std::uint16_t id = 0;
  std::string name, encoding;
  std::string data;
};

struct McapChannel {
  std::uint16_t id = 0, schema_id = 0;
  std::string topic, message_encoding;
  std::map<std::string, std::string> metadata;
};

struct McapChunkRef {            // where a chunk is, from the chunk index or a scan
  std::uint64_t offset = 0;      // of the chunk record
  std::uint64_t length = 0;      // of the whole record
  std::int64_t start_time = 0, end_time = 0;
};

struct McapStatistics {
  std::uint64_t message_count = 0;
  std::uint16_t schema_count = 0;
  std::uint32_t channel_count = 0, attachment_count = 0, metadata_count = 0, chunk_count = 0;
  std::uint64_t message_start_time = 0, message_end_time = 0;
  std::map<std::uint16_t, std::uint64_t> channel_message_counts;
};

}  // namespace afford::bag::detail
