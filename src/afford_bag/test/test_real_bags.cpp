// Every bag under ../shared/rosbag2 (written by ROS 2's own recorder: MCAP and sqlite3, single
// and split, with service events, a wrong serialization format, an empty one) opens, and what its
// storage files hold agrees with its metadata.yaml.
#include <algorithm>
#include <fstream>
#include <map>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/bag_reader.hpp"
#include "afford_bag/mcap_layout.hpp"
#include "bag_test_support.hpp"

namespace afford::bag {
namespace {

std::vector<std::filesystem::path> bags_with_metadata(const std::filesystem::path& root) {
  std::vector<std::filesystem::path> out;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root))
    if (e.is_regular_file() && e.path().filename() == kMetadataFile) out.push_back(e.path().parent_path());
  std::sort(out.begin(), out.end());
  return out;
}

TEST(RealBags, EveryBagAgreesWithItsMetadata) {
  AFFORD_REQUIRE_ROSBAG2(root);
  const auto bags = bags_with_metadata(root);
  ASSERT_GE(bags.size(), 15u) << "expected the 15 bags with metadata.yaml of ../shared/rosbag2/README.md";
  for (const auto& bag : bags) {
    SCOPED_TRACE(bag.string());
    BagReader reader(bag);
    EXPECT_TRUE(reader.problems().empty()) << reader.problems().front();
    // Counts, topics and types agree everywhere. Start and duration disagree in three fixtures,
    // which the reader reports rather than fixes: both wbag bags (README: starting_time 2623 ns
    // is later than the first message, 1000 ns) and mcap/convert_a (starting_time 0, first
    // message at 1 ms).
    std::vector<std::string> lines = reader.check_metadata();
    const bool known_fault = bag.filename() == "wbag" || (bag.filename() == "convert_a" && bag.parent_path().filename() == "mcap");
    const auto times = std::find_if(lines.begin(), lines.end(), [](const std::string& l) { return l.find("says start") != std::string::npos; });
    EXPECT_EQ(times != lines.end(), known_fault) << (times != lines.end() ? *times : "start and duration agree");
    if (times != lines.end()) lines.erase(times);
    EXPECT_TRUE(lines.empty()) << lines.front();
    // Every message, in order within each file, on a declared topic, counted as the metadata says.
    std::map<std::string, std::uint64_t> counts;
    BagMessage m;
    std::uint64_t total = 0;
    while (reader.read_next(m)) {
      ++counts[m.topic];
      ++total;
      if (m.topic != "/rosout") {  // every rmw serialized message begins with its encapsulation header
        ASSERT_GE(m.data.size(), 4u);
      }
    }
    EXPECT_EQ(total, reader.metadata().message_count);
    for (const auto& t : reader.metadata().topics_with_message_count)
      EXPECT_EQ(counts[t.topic_metadata.name], t.message_count) << t.topic_metadata.name;
  }
}

TEST(RealBags, EachStorageFileIsInReceiveTimeOrder) {
  AFFORD_REQUIRE_ROSBAG2(root);
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".mcap" && e.path().extension() != ".db3") continue;
    SCOPED_TRACE(e.path().string());
    auto file = open_storage(e.path());
    BagMessage m;
    std::int64_t previous = std::numeric_limits<std::int64_t>::min();
    std::uint64_t n = 0;
    while (file->read_next(m)) {
      EXPECT_GE(m.recv_timestamp, previous);
      previous = m.recv_timestamp;
      ++n;
    }
    EXPECT_EQ(n, file->summary().message_count);
  }
}

TEST(RealBags, McapFilesAreRos2ProfileWithASummary) {
  AFFORD_REQUIRE_ROSBAG2(root);
  int files = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(root)) {
    if (e.path().extension() != ".mcap") continue;
    SCOPED_TRACE(e.path().string());
    const McapLayout layout = inspect_mcap(e.path());
    EXPECT_EQ(layout.profile, "ros2");
    EXPECT_TRUE(layout.has_footer);
    EXPECT_TRUE(layout.used_summary);
    ++files;
  }
  EXPECT_EQ(files, 14);  // the .mcap files listed in ../shared/rosbag2/README.md
}

TEST(RealBags, TalkerMessagesAreStdMsgsStringsWithTheirDefinition) {
  AFFORD_REQUIRE_ROSBAG2(root);
  for (const char* storage : {"mcap", "sqlite3"}) {
    SCOPED_TRACE(storage);
    BagReader reader(root / "rosbag2_py/test/resources" / storage / "talker");
    BagMessage m;
    int strings = 0;
    while (reader.read_next(m)) {
      if (m.topic != "/topic") continue;
      // std_msgs/String in CDR: encapsulation 00 01 00 00, uint32 length (with the NUL), text.
      ASSERT_GE(m.data.size(), 9u);
      EXPECT_EQ(m.data[0], 0x00);
      EXPECT_EQ(m.data[1], 0x01);
      const std::uint32_t n = m.data[4] | m.data[5] << 8 | m.data[6] << 16 | m.data[7] << 24;
      ASSERT_EQ(m.data.size() >= 8 + n, true);
      const std::string text(m.data.begin() + 8, m.data.begin() + 8 + n - 1);
      EXPECT_EQ(text, "Hello, world! " + std::to_string(strings));  // the demo talker's text, in order
      ++strings;
    }
    EXPECT_EQ(strings, 10);
  }
  BagReader mcap(root / "rosbag2_py/test/resources/mcap/talker");
  const auto& defs = mcap.definitions();
  const auto it = std::find_if(defs.begin(), defs.end(), [](const MessageDefinition& d) { return d.topic_type == "std_msgs/msg/String"; });
  ASSERT_NE(it, defs.end());
  EXPECT_EQ(it->encoding, "ros2msg");
  EXPECT_NE(it->text.find("string data"), std::string::npos);
}

TEST(RealBags, ReindexRebuildsTheMissingMetadata) {
  AFFORD_REQUIRE_ROSBAG2(root);
  for (const char* storage : {"mcap", "sqlite3"}) {
    SCOPED_TRACE(storage);
    testing::TempDir tmp;
    const auto src = root / "rosbag2_py/test/resources" / storage / "reindex_test_bags_multiple_files";
    std::filesystem::copy(src, tmp.path / "bag");
    for (const auto& e : std::filesystem::directory_iterator(tmp.path / "bag"))
      std::filesystem::permissions(e.path(), std::filesystem::perms::owner_write, std::filesystem::perm_options::add);
    std::vector<std::string> problems;
    const BagMetadata m = reindex(tmp.path / "bag", &problems);
    EXPECT_TRUE(problems.empty()) << problems.front();
    EXPECT_EQ(m.relative_file_paths.size(), 3u);
    EXPECT_EQ(m.storage_identifier, storage);
    // The rebuilt metadata agrees with a count of the messages themselves.
    BagReader reader(tmp.path / "bag");
    EXPECT_TRUE(reader.check_metadata().empty());
    BagMessage msg;
    std::uint64_t n = 0;
    while (reader.read_next(msg)) ++n;
    EXPECT_EQ(n, m.message_count);
    EXPECT_GT(n, 0u);
  }
}

TEST(RealBags, AFolderWithoutMetadataIsAClearError) {
  AFFORD_REQUIRE_ROSBAG2(root);
  try {
    BagReader reader(root / "rosbag2_py/test/resources/mcap/reindex_test_bags_multiple_files");
    FAIL() << "opened a folder without metadata.yaml";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("metadata.yaml"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("reindex"), std::string::npos) << e.what();
  }
}

TEST(RealBags, InfoShowsTheMetadataAsRos2BagInfo) {
  AFFORD_REQUIRE_ROSBAG2(root);
  BagReader reader(root / "rosbag2_py/test/resources/mcap/talker");
  const std::string info = format_info(reader.metadata());
  EXPECT_NE(info.find("Files:             talker.mcap\n"), std::string::npos) << info;
  EXPECT_NE(info.find("Storage id:        mcap\n"), std::string::npos) << info;
  EXPECT_NE(info.find("Duration:          4.531s\n"), std::string::npos) << info;
  EXPECT_NE(info.find("Messages:          20\n"), std::string::npos) << info;
  EXPECT_NE(info.find("Topic: /topic | Type: std_msgs/msg/String | Count: 10 | Serialization Format: cdr"),
            std::string::npos) << info;
}

}  // namespace
}  // namespace afford::bag
