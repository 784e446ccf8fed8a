// Reading MCAP files as rosbag2's MCAP plugin writes them, and any other valid MCAP: the summary
// section when it is complete (Statistics, chunk indexes), else a scan of the data section,
// which is also how a truncated file (a recorder killed mid-write) is recovered. Messages come
// out in log-time order by merging chunks as their start times come due, so memory holds only
// the chunks that overlap in time.
#include <algorithm>
#include <fstream>
#include <queue>

#include "afford_bag/bag_error.hpp"
#include "byte_io.hpp"
#include "compression.hpp"
#include "mcap_reader.hpp"
#include "afford_bag/metadata.hpp"

namespace afford::bag::detail {

namespace {

std::string at(std::uint64_t v) { return std::to_string(v); }

McapSchema parse_schema(ByteReader& r) {
  McapSchema s;
  s.id = r.read<std::uint16_t>();
  s.name = r.string();
  s.encoding = r.string();
  s.data = r.string();  // uint32-prefixed bytes: same layout as a string
  return s;
}

McapChannel parse_channel(ByteReader& r) {
  McapChannel c;
  c.id = r.read<std::uint16_t>();
  c.schema_id = r.read<std::uint16_t>();
  c.topic = r.string();
  c.message_encoding = r.string();
  c.metadata = r.string_map();
  return c;
}

McapStatistics parse_statistics(ByteReader& r) {
  McapStatistics s;
  s.message_count = r.read<std::uint64_t>();
  s.schema_count = r.read<std::uint16_t>();
  s.channel_count = r.read<std::uint32_t>();
  s.attachment_count = r.read<std::uint32_t>();
  s.metadata_count = r.read<std::uint32_t>();
  s.chunk_count = r.read<std::uint32_t>();
  s.message_start_time = r.read<std::uint64_t>();
  s.message_end_time = r.read<std::uint64_t>();
  s.channel_message_counts = r.int_map<std::uint16_t, std::uint64_t>();
  return s;
}

struct ChunkHeader {
  std::uint64_t start_time = 0, end_time = 0, uncompressed_size = 0;
  std::uint32_t crc = 0;
  std::string compression;
  const std::uint8_t* records = nullptr;
  std::size_t records_size = 0;
};

ChunkHeader parse_chunk(ByteReader& r) {
  ChunkHeader c;
  c.start_time = r.read<std::uint64_t>();
  c.end_time = r.read<std::uint64_t>();
  c.uncompressed_size = r.read<std::uint64_t>();
  c.crc = r.read<std::uint32_t>();
  c.compression = r.string();
  c.records_size = static_cast<std::size_t>(r.read<std::uint64_t>());
  c.records = r.view(c.records_size);
  return c;
}

}  // namespace

McapReader::McapReader(std::filesystem::path file) : path_(std::move(file)) {
  in_.open(path_, std::ios::binary);
  if (!in_) throw BagError(path_, "cannot open for reading");
  file_size_ = std::filesystem::file_size(path_);
  std::uint8_t magic[8]{};
  if (file_size_ < 8 || !in_.read(reinterpret_cast<char*>(magic), 8) || !std::equal(magic, magic + 8, kMcapMagic))
    throw BagError(path_, "not an MCAP file (no MCAP magic at the start)");
  read_header();
  if (!read_summary()) scan();
  std::sort(chunks_.begin(), chunks_.end(), [](const McapChunkRef& a, const McapChunkRef& b) {
    return a.start_time != b.start_time ? a.start_time < b.start_time : a.offset < b.offset;
  });
  build_summary();
}

bool McapReader::read_exact(std::uint64_t offset, std::uint8_t* out, std::uint64_t n) {
  if (offset > file_size_ || n > file_size_ - offset) return false;
  in_.clear();
  in_.seekg(static_cast<std::streamoff>(offset));
  return static_cast<bool>(in_.read(reinterpret_cast<char*>(out), static_cast<std::streamsize>(n)));
}

std::optional<McapReader::Record> McapReader::read_record(std::uint64_t offset, std::string* why) {
  std::uint8_t prefix[kRecordPrefix];
  if (!read_exact(offset, prefix, kRecordPrefix)) {
    if (why) *why = "truncated at byte " + at(offset) + " (a record's opcode and length are cut off)";
    return std::nullopt;
  }
  ByteReader p(prefix, kRecordPrefix);
  Record rec;
  rec.op = static_cast<Op>(p.read<std::uint8_t>());
  const auto length = p.read<std::uint64_t>();
  rec.offset = offset;
  rec.end = offset + kRecordPrefix + length;
  if (length > file_size_ - offset - kRecordPrefix) {
    if (why)
      *why = "truncated at byte " + at(offset) + ": a record (opcode " + std::to_string(int(rec.op)) + ") of " +
             at(length) + " bytes, the file has " + at(file_size_ - offset - kRecordPrefix) + " left";
    return std::nullopt;
  }
  rec.body.resize(length);
  if (!read_exact(offset + kRecordPrefix, rec.body.data(), length)) {
    if (why) *why = "read error at byte " + at(offset);
    return std::nullopt;
  }
  return rec;
}

void McapReader::read_header() {
  std::string why;
  auto rec = read_record(8, &why);
  if (!rec || rec->op != Op::Header) {
    problems_.push_back(rec ? "the first record is not a Header" : why);
    data_start_ = 8;
    return;
  }
  ByteReader r(rec->body);
  try {
    profile_ = r.string();
    library_ = r.string();
  } catch (const std::out_of_range& e) {
    problems_.push_back(std::string("malformed Header: ") + e.what());
  }
  data_start_ = rec->end;
}

void McapReader::add_schema(McapSchema s) {
  if (s.id != 0) schemas_.emplace(s.id, std::move(s));
}

void McapReader::add_channel(McapChannel c) {
  if (channels_.emplace(c.id, c).second) channel_order_.push_back(c.id);
}

void McapReader::handle_metadata(ByteReader& r) {
  const std::string name = r.string();
  const auto map = r.string_map();
  metadata_names_.push_back(name);
  if (name != "rosbag2") return;
  // Iron wrote {ROS_DISTRO: ...}; Jazzy+ writes {serialized_metadata: <BagMetadata YAML>}.
  if (auto it = map.find("ROS_DISTRO"); it != map.end()) ros_distro_ = it->second;
  if (auto it = map.find("serialized_metadata"); it != map.end()) {
    if (auto distro = ros_distro_from_serialized_metadata(it->second); !distro.empty()) ros_distro_ = distro;
  }
}

bool McapReader::read_summary() {
  if (file_size_ < 8 + kFooterRecord + 8) return false;
  const std::uint64_t footer_offset = file_size_ - 8 - kFooterRecord;
  std::uint8_t tail[kFooterRecord + 8];
  if (!read_exact(footer_offset, tail, sizeof tail) || !std::equal(tail + kFooterRecord, tail + sizeof tail, kMcapMagic))
    return false;  // no footer and magic at the end: truncated (or still being written)
  ByteReader f(tail, kFooterRecord);
  if (static_cast<Op>(f.read<std::uint8_t>()) != Op::Footer || f.read<std::uint64_t>() != 20) return false;
  const auto summary_start = f.read<std::uint64_t>();
  const auto summary_offset_start = f.read<std::uint64_t>();
  const auto summary_crc = f.read<std::uint32_t>();
  has_footer_ = true;
  if (summary_start == 0) return false;  // a valid file without a summary: scan it
  const std::uint64_t summary_end = summary_offset_start != 0 ? summary_offset_start : footer_offset;
  if (summary_start < data_start_ || summary_end > footer_offset || summary_start > summary_end) {
    problems_.push_back("the footer's summary offsets are outside the file; scanning the data section");
    return false;
  }
  std::vector<std::uint8_t> summary(footer_offset + kRecordPrefix + 16 - summary_start);
  if (!read_exact(summary_start, summary.data(), summary.size())) return false;
  if (summary_crc != 0 && crc32(summary.data(), summary.size()) != summary_crc) {
    problems_.push_back("summary CRC mismatch; scanning the data section instead");
    return false;
  }
  std::vector<McapChunkRef> chunk_index;
  std::optional<McapStatistics> stats;
  try {
    ByteReader r(summary.data(), static_cast<std::size_t>(summary_end - summary_start));
    while (!r.at_end()) {
      const auto op = static_cast<Op>(r.read<std::uint8_t>());
      const auto length = r.read<std::uint64_t>();
      ByteReader body(r.view(static_cast<std::size_t>(length)), static_cast<std::size_t>(length));
      switch (op) {
        case Op::Schema: add_schema(parse_schema(body)); break;
        case Op::Channel: add_channel(parse_channel(body)); break;
        case Op::Statistics: stats = parse_statistics(body); break;
        case Op::ChunkIndex: {
          McapChunkRef c;
          c.start_time = static_cast<std::int64_t>(body.read<std::uint64_t>());
          c.end_time = static_cast<std::int64_t>(body.read<std::uint64_t>());
          c.offset = body.read<std::uint64_t>();
          c.length = body.read<std::uint64_t>();
          chunk_index.push_back(c);
          break;
        }
        case Op::MetadataIndex: {
          const auto offset = body.read<std::uint64_t>();
          if (auto rec = read_record(offset, nullptr); rec && rec->op == Op::Metadata) {
            ByteReader m(rec->body);
            handle_metadata(m);
          }
          break;
        }
        default: break;  // attachment indexes, summary offsets: not needed
      }
    }
  } catch (const std::out_of_range& e) {
    problems_.push_back(std::string("malformed summary section (") + e.what() + "); scanning the data section");
    schemas_.clear(), channels_.clear(), channel_order_.clear(), metadata_names_.clear();
    return false;
  }
  // Only a summary that accounts for every message is used: Statistics present (rosbag2 needs it
  // too) and a chunk index for every chunk; messages outside chunks can only be found by a scan.
  if (!stats || stats->chunk_count != chunk_index.size() || (stats->message_count > 0 && chunk_index.empty())) {
    schemas_.clear(), channels_.clear(), channel_order_.clear(), metadata_names_.clear();
    return false;
  }
  stats_ = *stats;
  chunks_ = std::move(chunk_index);
  used_summary_ = true;
  return true;
}

void McapReader::count_message(std::uint16_t channel, std::uint64_t log_time) {
  ++stats_.message_count;
  ++stats_.channel_message_counts[channel];
  if (stats_.message_count == 1 || log_time < stats_.message_start_time) stats_.message_start_time = log_time;
  stats_.message_end_time = std::max(stats_.message_end_time, log_time);
}

void McapReader::scan_chunk_records(const std::vector<std::uint8_t>& records) {
  ByteReader r(records);
  while (!r.at_end()) {
    const auto op = static_cast<Op>(r.read<std::uint8_t>());
    const auto length = r.read<std::uint64_t>();
    ByteReader body(r.view(static_cast<std::size_t>(length)), static_cast<std::size_t>(length));
    if (op == Op::Schema) add_schema(parse_schema(body));
    else if (op == Op::Channel) add_channel(parse_channel(body));
    else if (op == Op::Message) {
      const auto channel = body.read<std::uint16_t>();
      body.read<std::uint32_t>();
      count_message(channel, body.read<std::uint64_t>());
    }
  }
}

void McapReader::scan() {
  stats_ = {};
  chunks_.clear();
  std::uint64_t pos = data_start_;
  while (pos < file_size_) {
    if (file_size_ - pos == 8) {  // the closing magic
      std::uint8_t magic[8];
      if (read_exact(pos, magic, 8) && std::equal(magic, magic + 8, kMcapMagic)) break;
    }
    std::string why;
    auto rec = read_record(pos, &why);
    if (!rec) {
      problems_.push_back(why + "; the rest of the file is ignored");
      break;
    }
    try {
      ByteReader body(rec->body);
      switch (rec->op) {
        case Op::Schema: add_schema(parse_schema(body)); break;
        case Op::Channel: add_channel(parse_channel(body)); break;
        case Op::Message: {
          const auto channel = body.read<std::uint16_t>();
          body.read<std::uint32_t>();
          const auto log_time = body.read<std::uint64_t>();
          count_message(channel, log_time);
          chunks_.push_back({pos, rec->end - pos, static_cast<std::int64_t>(log_time), static_cast<std::int64_t>(log_time)});
          break;
        }
        case Op::Chunk: {
          const ChunkHeader c = parse_chunk(body);
          try {
            scan_chunk_records(decompress(c.compression, c.records, c.records_size, c.uncompressed_size));
            chunks_.push_back({pos, rec->end - pos, static_cast<std::int64_t>(c.start_time), static_cast<std::int64_t>(c.end_time)});
          } catch (const std::exception& e) {
            problems_.push_back("chunk at byte " + at(pos) + ": " + e.what() + "; its messages are skipped");
          }
          break;
        }
        case Op::Metadata: handle_metadata(body); break;
        default: break;
      }
    } catch (const std::out_of_range& e) {
      problems_.push_back("malformed record (opcode " + std::to_string(int(rec->op)) + ") at byte " + at(pos) +
                          ": " + e.what() + "; skipped");
    }
    pos = rec->end;
    if (rec->op == Op::DataEnd || rec->op == Op::Footer) break;
  }
  stats_.chunk_count = static_cast<std::uint32_t>(chunks_.size());
}

void McapReader::build_summary() {
  for (const auto id : channel_order_) {
    const McapChannel& c = channels_.at(id);
    TopicMetadata t;
    t.name = c.topic;
    t.serialization_format = c.message_encoding;
    if (auto s = schemas_.find(c.schema_id); s != schemas_.end()) t.type = s->second.name;
    if (auto q = c.metadata.find("offered_qos_profiles"); q != c.metadata.end()) t.offered_qos_profiles = q->second;
    if (auto h = c.metadata.find("topic_type_hash"); h != c.metadata.end()) t.type_description_hash = h->second;
    if (std::none_of(summary_.topics.begin(), summary_.topics.end(), [&](const TopicMetadata& x) { return x.name == t.name; }))
      summary_.topics.push_back(t);
    summary_.message_counts[t.name] += stats_.channel_message_counts.count(id) ? stats_.channel_message_counts.at(id) : 0;
  }
  for (const auto& [id, s] : schemas_) {
    MessageDefinition d{s.name, s.encoding.empty() ? "unknown" : s.encoding, s.data};
    summary_.definitions.push_back(std::move(d));
  }
  summary_.message_count = stats_.message_count;
  summary_.starting_time = static_cast<std::int64_t>(stats_.message_start_time);
  summary_.ending_time = static_cast<std::int64_t>(stats_.message_end_time);
  summary_.ros_distro = ros_distro_;
}

void McapReader::load(const McapChunkRef& ref) {
  std::string why;
  auto rec = read_record(ref.offset, &why);
  if (!rec) {
    problems_.push_back(why);
    return;
  }
  try {
    ByteReader body(rec->body);
    if (rec->op == Op::Message) {
      push_pending(body, ref.offset << 20);
      return;
    }
    if (rec->op != Op::Chunk) {
      problems_.push_back("byte " + at(ref.offset) + " is not a chunk (opcode " + std::to_string(int(rec->op)) + ")");
      return;
    }
    const ChunkHeader c = parse_chunk(body);
    compressions_.insert(c.compression.empty() ? "none" : c.compression);
    const auto records = decompress(c.compression, c.records, c.records_size, c.uncompressed_size);
    if (c.crc != 0 && crc32(records.data(), records.size()) != c.crc)
      throw std::runtime_error("CRC mismatch of the uncompressed records");
    ByteReader r(records);
    std::uint64_t index = 0;
    while (!r.at_end()) {
      const auto op = static_cast<Op>(r.read<std::uint8_t>());
      const auto length = r.read<std::uint64_t>();
      ByteReader inner(r.view(static_cast<std::size_t>(length)), static_cast<std::size_t>(length));
      if (op == Op::Schema) add_schema(parse_schema(inner));
      else if (op == Op::Channel) add_channel(parse_channel(inner));
      else if (op == Op::Message) push_pending(inner, (ref.offset << 20) + ++index);
    }
  } catch (const std::exception& e) {
    problems_.push_back("chunk at byte " + at(ref.offset) + ": " + e.what() + "; its messages are skipped");
  }
}

void McapReader::push_pending(ByteReader& body, std::uint64_t order) {
  Pending p;
  const auto channel = body.read<std::uint16_t>();
  body.read<std::uint32_t>();  // sequence: rosbag2 writes 0
  p.message.recv_timestamp = static_cast<std::int64_t>(body.read<std::uint64_t>());
  p.message.send_timestamp = static_cast<std::int64_t>(body.read<std::uint64_t>());
  const std::size_t n = body.remaining();
  const auto* data = body.view(n);
  p.message.data.assign(data, data + n);
  auto c = channels_.find(channel);
  if (c == channels_.end()) {
    if (++unknown_channel_messages_ == 1)
      problems_.push_back("a message refers to channel " + std::to_string(channel) +
                          ", which the file never declares; such messages are skipped");
    return;
  }
  p.message.topic = c->second.topic;
  p.order = order;
  pending_.push(std::move(p));
}

bool McapReader::read_next(BagMessage& out) {
  while (true) {
    // Load every chunk that may hold a message earlier than the earliest one pending.
    while (next_chunk_ < chunks_.size() &&
           (pending_.empty() || chunks_[next_chunk_].start_time <= pending_.top().message.recv_timestamp))
      load(chunks_[next_chunk_++]);
    if (pending_.empty()) return false;
    out = std::move(const_cast<Pending&>(pending_.top()).message);
    pending_.pop();
    return true;
  }
}

void McapReader::rewind() {
  next_chunk_ = 0;
  pending_ = {};
}

McapLayout McapReader::layout() const {
  McapLayout l;
  l.profile = profile_;
  l.library = library_;
  l.has_footer = has_footer_;
  l.used_summary = used_summary_;
  l.chunk_count = static_cast<int>(chunks_.size());
  l.metadata_names = metadata_names_;
  l.compressions.assign(compressions_.begin(), compressions_.end());
  return l;
}

}  // namespace afford::bag::detail

namespace afford::bag {

McapLayout inspect_mcap(const std::filesystem::path& file) {
  detail::McapReader reader(file);
  BagMessage m;
  while (reader.read_next(m)) {
  }
  return reader.layout();
}

}  // namespace afford::bag
