// Writing MCAP as rosbag2's MCAP plugin does (profile "ros2", `cdr` channels with
// `offered_qos_profiles` and `topic_type_hash` metadata, `ros2msg` schemas, a `rosbag2` metadata
// record), chunked and indexed as libmcap writes by default: each chunk followed by its message
// indexes; on close the data end, a summary (schemas, channels, statistics, metadata and chunk
// indexes), summary offsets and the footer. Two choices for crash safety: schema and channel
// records go outside chunks, straight to the file, and every closed chunk is flushed, so a
// killed recorder leaves a file whose scan (`afford bag reindex`) loses only the open chunk, at
// most `max_chunk_duration_ns` of data.
#include <cerrno>
#include <cstring>
#include <fstream>
#include <map>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/storage.hpp"
#include "byte_io.hpp"
#include "compression.hpp"
#include "mcap_records.hpp"
#include "mcap_writer.hpp"

namespace afford::bag::detail {

namespace {

ByteWriter record(Op op, const ByteWriter& body) {
  ByteWriter r;
  r.put<std::uint8_t>(static_cast<std::uint8_t>(op)).put<std::uint64_t>(body.size()).raw(body.buffer());
  return r;
}

ByteWriter schema_body(const McapSchema& s) {
  ByteWriter b;
  b.put<std::uint16_t>(s.id).string(s.name).string(s.encoding).string(s.data);
  return b;
}

ByteWriter channel_body(const McapChannel& c) {
  ByteWriter b;
  b.put<std::uint16_t>(c.id).put<std::uint16_t>(c.schema_id).string(c.topic).string(c.message_encoding).string_map(c.metadata);
  return b;
}

}  // namespace

McapWriter::McapWriter(std::filesystem::path file, const StorageOptions& options)
    : path_(std::move(file)), options_(options) {
  if (!known_compression(options_.compression))
    throw BagError(path_, "unknown MCAP chunk compression \"" + options_.compression + "\" (\"\", \"lz4\" or \"zstd\")");
  if (std::filesystem::exists(path_)) throw BagError(path_, "already exists");
  out_.open(path_, std::ios::binary | std::ios::trunc);
  if (!out_) throw BagError(path_, "cannot create");
  emit(kMcapMagic, sizeof kMcapMagic);
  ByteWriter header;
  header.string("ros2").string("afford_bag");
  emit(record(Op::Header, header));
  out_.flush();
}

McapWriter::~McapWriter() {
  try {
    if (!closed_) close({});
  } catch (...) {
  }
}

void McapWriter::emit(const std::uint8_t* data, std::size_t n) {
  errno = 0;
  out_.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(n));
  // The stream keeps no reason; the failed write(2) left it in errno (ENOSPC for a full disk).
  if (!out_)
    throw BagError(path_, "write failed at byte " + std::to_string(offset_) + ": " +
                              (errno ? std::strerror(errno) : "unknown reason (disk full?)"));
  offset_ += n;
}

void McapWriter::emit(const ByteWriter& w) { emit(w.buffer().data(), w.size()); }

void McapWriter::create_topic(const TopicMetadata& topic, const MessageDefinition& definition) {
  if (channel_of_.count(topic.name)) return;
  auto schema = schema_of_.find(topic.type);
  if (schema == schema_of_.end()) {
    McapSchema s;
    s.id = static_cast<std::uint16_t>(schemas_.size() + 1);
    s.name = topic.type;
    // rosbag2 writes "unknown" with empty data when it has no definition; MCAP says an empty
    // encoding means no schema, which every reader accepts.
    s.encoding = definition.text.empty() ? "" : definition.encoding;
    s.data = definition.text;
    emit(record(Op::Schema, schema_body(s)));
    schema = schema_of_.emplace(topic.type, s.id).first;
    schemas_.push_back(std::move(s));
  }
  McapChannel c;
  c.id = static_cast<std::uint16_t>(channels_.size() + 1);
  c.schema_id = schema->second;
  c.topic = topic.name;
  c.message_encoding = topic.serialization_format;
  c.metadata = {{"offered_qos_profiles", topic.offered_qos_profiles}, {"topic_type_hash", topic.type_description_hash}};
  emit(record(Op::Channel, channel_body(c)));
  channel_of_[topic.name] = c.id;
  channels_.push_back(std::move(c));
  out_.flush();
}

void McapWriter::write(const BagMessage& m) {
  const auto channel = channel_of_.find(m.topic);
  if (channel == channel_of_.end()) throw BagError(path_, "message on topic " + m.topic + ", which was never created");
  const auto log_time = static_cast<std::uint64_t>(m.recv_timestamp);
  if (chunk_.size() == 0) chunk_start_ = chunk_end_ = log_time;
  chunk_start_ = std::min(chunk_start_, log_time);
  chunk_end_ = std::max(chunk_end_, log_time);
  chunk_index_[channel->second].emplace_back(log_time, chunk_.size());
  // The Message record straight into the chunk: the payload is copied once (camera images are
  // megabytes; a copy per layer was most of the writer's time).
  const std::uint64_t body_size = 2 + 4 + 8 + 8 + m.data.size();
  chunk_.put<std::uint8_t>(static_cast<std::uint8_t>(Op::Message)).put<std::uint64_t>(body_size)
      .put<std::uint16_t>(channel->second).put<std::uint32_t>(0).put<std::uint64_t>(log_time)
      .put<std::uint64_t>(static_cast<std::uint64_t>(m.send_timestamp)).raw(m.data);
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel->second];
  if (stats_.message_count == 1 || log_time < stats_.message_start_time) stats_.message_start_time = log_time;
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
  if (chunk_.size() >= options_.chunk_size ||
      static_cast<std::int64_t>(chunk_end_ - chunk_start_) >= options_.max_chunk_duration_ns)
    close_chunk();
}

void McapWriter::close_chunk() {
  if (chunk_.size() == 0) return;
  const auto& records = chunk_.buffer();
  // Uncompressed chunks are written from the chunk buffer itself, not from a copy.
  std::vector<std::uint8_t> compressed;
  if (!options_.compression.empty()) compressed = compress(options_.compression, records, options_.compression_level);
  const std::vector<std::uint8_t>& payload = options_.compression.empty() ? records : compressed;
  ByteWriter head;  // the Chunk record up to its payload
  head.put<std::uint64_t>(chunk_start_).put<std::uint64_t>(chunk_end_).put<std::uint64_t>(records.size())
      .put<std::uint32_t>(crc32(records.data(), records.size())).string(options_.compression)
      .put<std::uint64_t>(payload.size());
  ByteWriter prefix;
  prefix.put<std::uint8_t>(static_cast<std::uint8_t>(Op::Chunk)).put<std::uint64_t>(head.size() + payload.size());
  ChunkIndexEntry entry;
  entry.start = chunk_start_, entry.end = chunk_end_, entry.offset = offset_;
  entry.compressed_size = payload.size(), entry.uncompressed_size = records.size();
  entry.length = prefix.size() + head.size() + payload.size();
  emit(prefix);
  emit(head);
  emit(payload.data(), payload.size());
  const std::uint64_t indexes_start = offset_;
  for (const auto& [channel, entries] : chunk_index_) {
    ByteWriter index, tuples;
    for (const auto& [time, at] : entries) tuples.put<std::uint64_t>(time).put<std::uint64_t>(at);
    index.put<std::uint16_t>(channel).put<std::uint32_t>(static_cast<std::uint32_t>(tuples.size())).raw(tuples.buffer());
    entry.message_index_offsets[channel] = offset_;
    emit(record(Op::MessageIndex, index));
  }
  entry.message_index_length = offset_ - indexes_start;
  chunk_indexes_.push_back(std::move(entry));
  ++stats_.chunk_count;
  chunk_.buffer().clear();  // keeps its memory for the next chunk (no fresh pages to fault in)
  chunk_index_.clear();
  out_.flush();
}

void McapWriter::flush() {
  close_chunk();
  out_.flush();
}

void McapWriter::close(const std::string& serialized_metadata) {
  if (closed_) return;
  closed_ = true;
  close_chunk();
  std::uint64_t metadata_offset = 0, metadata_length = 0;
  if (!serialized_metadata.empty()) {
    ByteWriter m;
    m.string("rosbag2").string_map({{"serialized_metadata", serialized_metadata}});
    metadata_offset = offset_;
    const ByteWriter r = record(Op::Metadata, m);
    metadata_length = r.size();
    emit(r);
    stats_.metadata_count = 1;
  }
  ByteWriter data_end;
  data_end.put<std::uint32_t>(0);  // no data-section CRC
  emit(record(Op::DataEnd, data_end));

  // Summary: one group per record kind, each located by a Summary Offset record.
  ByteWriter summary;
  const std::uint64_t summary_start = offset_;
  std::vector<std::tuple<Op, std::uint64_t, std::uint64_t>> groups;
  auto group = [&](Op op, const std::vector<ByteWriter>& bodies) {
    if (bodies.empty()) return;
    const std::uint64_t start = summary_start + summary.size();
    for (const auto& b : bodies) summary.raw(record(op, b).buffer());
    groups.emplace_back(op, start, summary_start + summary.size() - start);
  };
  std::vector<ByteWriter> bodies;
  for (const auto& s : schemas_) bodies.push_back(schema_body(s));
  group(Op::Schema, bodies), bodies.clear();
  for (const auto& c : channels_) bodies.push_back(channel_body(c));
  group(Op::Channel, bodies), bodies.clear();
  stats_.schema_count = static_cast<std::uint16_t>(schemas_.size());
  stats_.channel_count = static_cast<std::uint32_t>(channels_.size());
  ByteWriter st;
  st.put<std::uint64_t>(stats_.message_count).put<std::uint16_t>(stats_.schema_count)
      .put<std::uint32_t>(stats_.channel_count).put<std::uint32_t>(0).put<std::uint32_t>(stats_.metadata_count)
      .put<std::uint32_t>(stats_.chunk_count).put<std::uint64_t>(stats_.message_start_time)
      .put<std::uint64_t>(stats_.message_end_time).int_map(stats_.channel_message_counts);
  group(Op::Statistics, {st});
  if (metadata_length > 0) {
    ByteWriter mi;
    mi.put<std::uint64_t>(metadata_offset).put<std::uint64_t>(metadata_length).string("rosbag2");
    group(Op::MetadataIndex, {mi});
  }
  for (const auto& c : chunk_indexes_) {
    ByteWriter b;
    b.put<std::uint64_t>(c.start).put<std::uint64_t>(c.end).put<std::uint64_t>(c.offset).put<std::uint64_t>(c.length)
        .int_map(c.message_index_offsets).put<std::uint64_t>(c.message_index_length).string(options_.compression)
        .put<std::uint64_t>(c.compressed_size).put<std::uint64_t>(c.uncompressed_size);
    bodies.push_back(std::move(b));
  }
  group(Op::ChunkIndex, bodies), bodies.clear();
  const std::uint64_t summary_offset_start = summary_start + summary.size();
  for (const auto& [op, start, length] : groups) {
    ByteWriter so;
    so.put<std::uint8_t>(static_cast<std::uint8_t>(op)).put<std::uint64_t>(start).put<std::uint64_t>(length);
    summary.raw(record(Op::SummaryOffset, so).buffer());
  }
  // The footer's CRC covers the summary, the summary offsets and the footer up to the CRC field.
  ByteWriter footer_prefix;
  footer_prefix.put<std::uint8_t>(static_cast<std::uint8_t>(Op::Footer)).put<std::uint64_t>(20)
      .put<std::uint64_t>(summary_start).put<std::uint64_t>(summary_offset_start);
  std::uint32_t crc = crc32(summary.buffer().data(), summary.size());
  crc = crc32(footer_prefix.buffer().data(), footer_prefix.size(), crc);
  emit(summary);
  footer_prefix.put<std::uint32_t>(crc);
  emit(footer_prefix);
  emit(kMcapMagic, sizeof kMcapMagic);
  out_.close();
  if (!out_) throw BagError(path_, "closing failed");
}

}  // namespace afford::bag::detail
