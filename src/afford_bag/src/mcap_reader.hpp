// The MCAP storage reader (see mcap_reader.cpp for how it reads).
#pragma once

#include <fstream>
#include <map>
#include <optional>
#include <queue>
#include <set>

#include "afford_bag/mcap_layout.hpp"
#include "afford_bag/storage.hpp"
#include "byte_io.hpp"
#include "mcap_records.hpp"

namespace afford::bag::detail {

class McapReader final : public StorageReader {
 public:
  explicit McapReader(std::filesystem::path file);

  const std::filesystem::path& path() const override { return path_; }
  std::string storage_identifier() const override { return "mcap"; }
  const StorageSummary& summary() const override { return summary_; }
  bool read_next(BagMessage& out) override;
  void rewind() override;
  const std::vector<std::string>& problems() const override { return problems_; }
  McapLayout layout() const;

 private:
  struct Record {
    Op op{};
    std::uint64_t offset = 0, end = 0;
    std::vector<std::uint8_t> body;
  };
  struct Pending {
    BagMessage message;
    std::uint64_t order = 0;  // file order, for equal times
  };
  struct Later {
    bool operator()(const Pending& a, const Pending& b) const {
      return a.message.recv_timestamp != b.message.recv_timestamp ? a.message.recv_timestamp > b.message.recv_timestamp
                                                                  : a.order > b.order;
    }
  };

  bool read_exact(std::uint64_t offset, std::uint8_t* out, std::uint64_t n);
  std::optional<Record> read_record(std::uint64_t offset, std::string* why);
  void read_header();
  bool read_summary();
  void scan();
  void scan_chunk_records(const std::vector<std::uint8_t>& records);
  void count_message(std::uint16_t channel, std::uint64_t log_time);
  void add_schema(McapSchema s);
  void add_channel(McapChannel c);
  void handle_metadata(ByteReader& r);
  void build_summary();
  void load(const McapChunkRef& ref);
  void push_pending(ByteReader& body, std::uint64_t order);

  std::filesystem::path path_;
  std::ifstream in_;
  std::uint64_t file_size_ = 0, data_start_ = 8;
  std::string profile_, library_, ros_distro_;
  bool has_footer_ = false, used_summary_ = false;
  std::map<std::uint16_t, McapSchema> schemas_;
  std::map<std::uint16_t, McapChannel> channels_;
  std::vector<std::uint16_t> channel_order_;
  std::vector<std::string> metadata_names_;
  std::vector<McapChunkRef> chunks_;
  McapStatistics stats_;
  StorageSummary summary_;
  std::vector<std::string> problems_;
  std::size_t next_chunk_ = 0;
  std::priority_queue<Pending, std::vector<Pending>, Later> pending_;
  int unknown_channel_messages_ = 0;
  std::set<std::string> compressions_;
};

}  // namespace afford::bag::detail
