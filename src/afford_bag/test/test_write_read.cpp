// Bags afford writes read back message for message, in both storages, every MCAP compression,
// split by size and by duration; the MCAP files carry what a rosbag2 reader needs.
#include <algorithm>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/bag_reader.hpp"
#include "afford_bag/bag_writer.hpp"
#include "afford_bag/mcap_layout.hpp"
#include "bag_test_support.hpp"

namespace afford::bag {
namespace {

using testing::cdr_message;
using testing::TempDir;

constexpr const char* kStringDefinition = "string data\n";

std::vector<BagMessage> sample_messages(int n) {
  std::vector<BagMessage> out;
  for (int i = 0; i < n; ++i) {
    // Two topics, interleaved, at 30 Hz and 10 Hz; sizes vary so chunks fill unevenly.
    out.push_back(cdr_message("/camera/depth/image_raw", 1'700'000'000'000'000'000 + i * 33'333'333LL, 200 + 37 * (i % 11), i));
    if (i % 3 == 0) out.push_back(cdr_message("/skeleton", 1'700'000'000'000'000'000 + i * 33'333'333LL + 5, 64, 1000 + i));
  }
  return out;
}

std::vector<TopicMetadata> sample_topics() {
  return {{"/camera/depth/image_raw", "sensor_msgs/msg/Image", "cdr", "- history: keep_last\n  depth: 5\n", ""},
          {"/skeleton", "afford_msgs/msg/Skeleton", "cdr", "- history: keep_all\n", ""}};
}

void write_bag(const std::filesystem::path& uri, const StorageOptions& storage, const SplitOptions& split,
               const std::vector<BagMessage>& messages) {
  BagWriter writer(uri, storage, split);
  for (const auto& t : sample_topics()) writer.create_topic(t, {t.type, "ros2msg", kStringDefinition});
  for (const auto& m : messages) writer.write(m);
  writer.close();
}

void expect_same_messages(const std::filesystem::path& uri, const std::vector<BagMessage>& written) {
  BagReader reader(uri);
  EXPECT_TRUE(reader.problems().empty()) << reader.problems().front();
  EXPECT_TRUE(reader.check_metadata().empty()) << reader.check_metadata().front();
  EXPECT_EQ(reader.metadata().message_count, written.size());
  std::size_t i = 0;
  BagMessage m;
  while (reader.read_next(m)) {
    ASSERT_LT(i, written.size());
    EXPECT_EQ(m.topic, written[i].topic) << i;
    EXPECT_EQ(m.recv_timestamp, written[i].recv_timestamp) << i;
    EXPECT_EQ(m.data, written[i].data) << i;
    ++i;
  }
  EXPECT_EQ(i, written.size());
}

TEST(WriteRead, McapEveryCompressionRoundTrips) {
  const auto messages = sample_messages(300);
  for (const std::string compression : {"", "lz4", "zstd"}) {
    SCOPED_TRACE("compression '" + compression + "'");
    TempDir tmp;
    StorageOptions storage;
    storage.compression = compression;
    storage.chunk_size = 8 * 1024;  // several chunks
    write_bag(tmp.path / "bag", storage, {}, messages);
    expect_same_messages(tmp.path / "bag", messages);
    const McapLayout layout = inspect_mcap(tmp.path / "bag" / "bag_0.mcap");
    EXPECT_EQ(layout.profile, "ros2");
    EXPECT_TRUE(layout.used_summary);
    EXPECT_GT(layout.chunk_count, 5);
    EXPECT_EQ(layout.compressions, std::vector<std::string>{compression.empty() ? "none" : compression});
    EXPECT_EQ(layout.metadata_names, std::vector<std::string>{"rosbag2"});
  }
}

TEST(WriteRead, ChunksCloseAtLeastOncePerSecondOfData) {
  TempDir tmp;
  StorageOptions storage;
  storage.chunk_size = 1 << 30;  // never by size
  const auto messages = sample_messages(300);  // 10 s at 30 Hz
  write_bag(tmp.path / "bag", storage, {}, messages);
  const McapLayout layout = inspect_mcap(tmp.path / "bag" / "bag_0.mcap");
  EXPECT_GE(layout.chunk_count, 9);
  EXPECT_LE(layout.chunk_count, 11);
}

TEST(WriteRead, Sqlite3BothSchemasRoundTrip) {
  const auto messages = sample_messages(200);
  for (const int schema : {3, 4}) {
    for (const bool resilient : {false, true}) {
      SCOPED_TRACE("schema " + std::to_string(schema) + (resilient ? " resilient" : ""));
      TempDir tmp;
      StorageOptions storage;
      storage.storage_id = "sqlite3";
      storage.sqlite_schema_version = schema;
      storage.resilient = resilient;
      write_bag(tmp.path / "bag", storage, {}, messages);
      expect_same_messages(tmp.path / "bag", messages);
      BagReader reader(tmp.path / "bag");
      EXPECT_EQ(reader.definitions().size(), schema == 4 ? 2u : 0u);  // Humble embeds none
    }
  }
}

TEST(WriteRead, SplitsBySizeAndByDuration) {
  const auto messages = sample_messages(300);
  for (const char* id : {"mcap", "sqlite3"}) {
    SCOPED_TRACE(id);
    TempDir tmp;
    StorageOptions storage;
    storage.storage_id = id;
    storage.chunk_size = 4 * 1024;
    SplitOptions by_size;
    by_size.max_bagfile_size = 20 * 1024;
    write_bag(tmp.path / "size", storage, by_size, messages);
    expect_same_messages(tmp.path / "size", messages);
    EXPECT_GE(BagReader(tmp.path / "size").files().size(), 3u);
    SplitOptions by_time;
    by_time.max_bagfile_duration = 2'000'000'000;  // 2 s of a 10 s recording: 5 files
    write_bag(tmp.path / "time", storage, by_time, messages);
    expect_same_messages(tmp.path / "time", messages);
    const BagReader split(tmp.path / "time");
    EXPECT_EQ(split.files().size(), 5u);
    EXPECT_EQ(split.metadata().files.size(), 5u);
  }
}

TEST(WriteRead, MetadataRoundTripsInBothVersions) {
  BagMetadata m;
  m.storage_identifier = "mcap";
  m.starting_time = 1'699'345'836'270'074'454;  // above 2^53: must stay exact
  m.duration = 70'653'944;
  m.message_count = 3;
  m.relative_file_paths = {"x_0.mcap"};
  m.files = {{"x_0.mcap", m.starting_time, m.duration, 3}};
  m.topics_with_message_count = {{sample_topics()[0], 3}};
  m.topics_with_message_count[0].topic_metadata.offered_qos_profiles =
      "- history: keep_last\n  depth: 5\n  reliability: reliable";
  m.ros_distro = "jazzy";
  for (const int version : {5, 9}) {
    SCOPED_TRACE(version);
    const BagMetadata back = parse_metadata(format_metadata(m, version), "test");
    EXPECT_EQ(back.version, version);
    EXPECT_EQ(back.starting_time, m.starting_time);
    EXPECT_EQ(back.duration, m.duration);
    EXPECT_EQ(back.files.size(), 1u);
    ASSERT_EQ(back.topics_with_message_count.size(), 1u);
    EXPECT_EQ(back.topics_with_message_count[0].topic_metadata.type, "sensor_msgs/msg/Image");
    EXPECT_NE(back.topics_with_message_count[0].topic_metadata.offered_qos_profiles.find("depth: 5"), std::string::npos);
    EXPECT_EQ(back.ros_distro, version >= 8 ? "jazzy" : "");
  }
}

TEST(WriteRead, RefusesAnExistingFolderAndTinySplits) {
  TempDir tmp;
  EXPECT_THROW(BagWriter(tmp.path, StorageOptions{}), BagError);
  SplitOptions tiny;
  tiny.max_bagfile_size = 100;
  EXPECT_THROW(BagWriter(tmp.path / "new", StorageOptions{}, tiny), BagError);
  StorageOptions unknown;
  unknown.storage_id = "rosbag1";
  EXPECT_THROW(BagWriter(tmp.path / "new2", unknown), BagError);
  BagWriter writer(tmp.path / "ok", StorageOptions{});
  EXPECT_THROW(writer.write(cdr_message("/never_created", 1, 4, 0)), BagError);
}

}  // namespace
}  // namespace afford::bag
