// Damaged bags: a clear error naming the file and what is wrong, and everything readable still read.
#include <fstream>

#include <sqlite3.h>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/bag_reader.hpp"
#include "afford_bag/bag_writer.hpp"
#include "afford_bag/metadata.hpp"
#include "bag_test_support.hpp"

namespace afford::bag {
namespace {

using testing::cdr_message;
using testing::TempDir;

// 10 s of one 30 Hz topic, chunks of about a second.
std::filesystem::path write_mcap(const std::filesystem::path& dir, const std::string& compression = "zstd") {
  StorageOptions storage;
  storage.compression = compression;
  storage.chunk_size = 1 << 30;
  BagWriter writer(dir / "bag", storage);
  writer.create_topic({"/skeleton", "afford_msgs/msg/Skeleton", "cdr", "", ""}, {});
  for (int i = 0; i < 300; ++i) writer.write(cdr_message("/skeleton", 1'000'000'000 + i * 33'333'333LL, 300, i));
  writer.close();
  return dir / "bag";
}

std::vector<char> read_all(const std::filesystem::path& f) {
  std::ifstream in(f, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), {}};
}

void write_all(const std::filesystem::path& f, const std::vector<char>& bytes) {
  std::ofstream out(f, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

std::uint64_t count(StorageReader& r) {
  BagMessage m;
  std::uint64_t n = 0;
  while (r.read_next(m)) ++n;
  return n;
}

TEST(Damaged, TruncatedMcapKeepsEveryCompleteChunk) {
  TempDir tmp;
  const auto bag = write_mcap(tmp.path);
  const auto file = bag / "bag_0.mcap";
  const auto bytes = read_all(file);
  for (const double keep : {0.25, 0.5, 0.9}) {
    SCOPED_TRACE(keep);
    std::vector<char> cut(bytes.begin(), bytes.begin() + static_cast<long>(bytes.size() * keep));
    write_all(tmp.path / "cut.mcap", cut);
    auto reader = open_storage(tmp.path / "cut.mcap");
    ASSERT_FALSE(reader->problems().empty());
    EXPECT_NE(reader->problems().front().find("truncated"), std::string::npos) << reader->problems().front();
    const auto n = count(*reader);
    EXPECT_EQ(n, reader->summary().message_count);
    // Chunks hold about a second (30 messages) and the bytes are spread evenly over them: at
    // most the cut chunk is lost, plus one chunk of slack for the uneven split.
    EXPECT_GE(static_cast<double>(n) + 60, 300 * keep) << n;
    EXPECT_GT(n, 0u);
    std::filesystem::remove(tmp.path / "cut.mcap");
  }
}

TEST(Damaged, ACorruptChunkIsNamedAndTheOthersAreRead) {
  TempDir tmp;
  const auto bag = write_mcap(tmp.path);
  const auto file = bag / "bag_0.mcap";
  auto bytes = read_all(file);
  // Overwrite bytes in the middle of the file: inside some chunk's compressed records.
  for (std::size_t i = bytes.size() / 2; i < bytes.size() / 2 + 64; ++i) bytes[i] = static_cast<char>(0xA5);
  write_all(file, bytes);
  BagReader reader(bag);
  BagMessage m;
  std::uint64_t n = 0;
  while (reader.read_next(m)) ++n;
  ASSERT_FALSE(reader.problems().empty());
  EXPECT_NE(reader.problems().front().find("bag_0.mcap: chunk at byte"), std::string::npos) << reader.problems().front();
  EXPECT_LT(n, 300u);
  EXPECT_GE(n, 300u - 2 * 31);  // one chunk lost (two if the damage straddles a boundary)
}

// A sqlite3 bag of one message on /a; its database file.
std::filesystem::path one_message_sqlite3_bag(const std::filesystem::path& bag) {
  StorageOptions storage;
  storage.storage_id = "sqlite3";
  {
    BagWriter writer(bag, storage);
    writer.create_topic({"/a", "std_msgs/msg/String", "cdr", "", ""}, {});
    writer.write(cdr_message("/a", 5, 8, 1));
  }
  return bag / "bag_0.db3";
}

TEST(Damaged, Sqlite3WithoutItsMessagesTable) {
  TempDir tmp;
  const auto file = one_message_sqlite3_bag(tmp.path / "bag");
  sqlite3* db = nullptr;
  ASSERT_EQ(sqlite3_open(file.c_str(), &db), SQLITE_OK);
  ASSERT_EQ(sqlite3_exec(db, "DROP TABLE messages", nullptr, nullptr, nullptr), SQLITE_OK);
  sqlite3_close(db);
  BagReader reader(tmp.path / "bag");
  ASSERT_FALSE(reader.problems().empty());
  EXPECT_NE(reader.problems().front().find("no `messages` table"), std::string::npos) << reader.problems().front();
  EXPECT_EQ(reader.topics().size(), 1u);  // the topics are still read
  const auto disagree = reader.check_metadata();
  ASSERT_FALSE(disagree.empty());
  EXPECT_NE(disagree.front().find("says 1 messages, the files hold 0"), std::string::npos) << disagree.front();
}

TEST(Damaged, MetadataThatDisagreesWithTheFiles) {
  TempDir tmp;
  const auto bag = write_mcap(tmp.path);
  BagMetadata m = read_metadata(bag);
  m.message_count = 299;
  m.topics_with_message_count[0].message_count = 301;
  m.topics_with_message_count[0].topic_metadata.type = "std_msgs/msg/String";
  write_metadata(m, bag);
  const auto lines = BagReader(bag).check_metadata();
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_NE(lines[0].find("says 299 messages, the files hold 300"), std::string::npos) << lines[0];
  EXPECT_NE(lines[1].find("/skeleton: metadata.yaml says 301"), std::string::npos) << lines[1];
  EXPECT_NE(lines[2].find("says type std_msgs/msg/String, the files say afford_msgs/msg/Skeleton"), std::string::npos)
      << lines[2];
}

TEST(Damaged, MalformedMetadataAndNonBagFilesNameTheFile) {
  TempDir tmp;
  std::filesystem::create_directories(tmp.path / "b");
  std::ofstream(tmp.path / "b" / "metadata.yaml") << "rosbag2_bagfile_information:\n  version: 5\n";
  try {
    BagReader reader(tmp.path / "b");
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("metadata.yaml: metadata has no \"storage_identifier\""), std::string::npos)
        << e.what();
  }
  std::ofstream(tmp.path / "notes.mcap") << "hello, not a bag";
  try {
    open_storage(tmp.path / "notes.mcap");
    FAIL();
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("notes.mcap: neither an MCAP file nor an SQLite database"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW(open_storage(tmp.path / "missing.db3"), BagError);
}

// Found by fuzz_bag_mcap (tools/fuzz.sh): a chunk whose uncompressed_size says petabytes made the
// reader allocate that much before decompressing (an abort, or the machine's memory). The size is
// now checked against what the compressed bytes can hold: the chunk is a problem, the others read.
TEST(Damaged, AChunkClaimingMoreThanItCanHoldIsRefusedBeforeAllocating) {
  for (const std::string compression : {"lz4", "zstd"}) {
    TempDir tmp;
    const auto bag = write_mcap(tmp.path, compression);
    const auto file = bag / "bag_0.mcap";
    auto bytes = read_all(file);
    // Walk the records after the magic (opcode, u64 length, body) to the first Chunk (0x06);
    // its body starts with start and end time (u64 each), then uncompressed_size (u64).
    std::size_t pos = 8;
    while (pos + 9 <= bytes.size() && bytes[pos] != 0x06) {
      std::uint64_t length = 0;
      for (int b = 7; b >= 0; --b) length = length << 8 | static_cast<unsigned char>(bytes[pos + 1 + b]);
      pos += 9 + length;
    }
    ASSERT_LT(pos + 9 + 24, bytes.size()) << "no chunk in the " << compression << " bag";
    const std::uint64_t huge = 0x2d00000000004fULL;
    for (int b = 0; b < 8; ++b) bytes[pos + 9 + 16 + b] = static_cast<char>(huge >> (8 * b));
    write_all(file, bytes);
    BagReader reader(bag);
    BagMessage m;
    std::uint64_t n = 0;
    while (reader.read_next(m)) ++n;
    ASSERT_FALSE(reader.problems().empty()) << compression;
    EXPECT_NE(reader.problems().front().find("bytes uncompressed, more than its"), std::string::npos)
        << reader.problems().front();
    EXPECT_LT(n, 300u) << compression;
    EXPECT_GT(n, 0u) << compression;  // the other chunks are still read
  }
}

// Found by fuzz_bag_sqlite (tools/fuzz.sh): a file with a valid SQLite header whose pages are
// missing. sqlite3 refuses it, the reader throws BagError naming it, and (what the fuzzer's leak
// check saw) the connection sqlite3 opened for it is closed although the constructor threw.
TEST(Damaged, Sqlite3HeaderWithoutItsPagesNamesTheFile) {
  TempDir tmp;
  const auto file = one_message_sqlite3_bag(tmp.path / "bag");
  std::filesystem::resize_file(file, 100);  // the database header alone
  try {
    open_storage(file);
    FAIL() << "a 100-byte SQLite file opened";
  } catch (const BagError& e) {
    EXPECT_NE(std::string(e.what()).find("bag_0.db3: cannot open as SQLite: database disk image is malformed"),
              std::string::npos) << e.what();
  }
}

// Found by fuzz_bag_metadata: a metadata.yaml that is a scalar or a list (not a map) threw
// yaml-cpp's "operator[] call on a scalar" without the file's name.
TEST(Damaged, MetadataThatIsNotAMapNamesTheFile) {
  for (const std::string text : {" 3172812520316964650\n  messadeadline:\\rosnb ag ", "- a\n- b\n", "just text"}) {
    try {
      parse_metadata(text, "x/metadata.yaml");
      FAIL() << text;
    } catch (const BagError& e) {
      EXPECT_NE(std::string(e.what()).find("x/metadata.yaml: metadata is not a map of rosbag2 fields"), std::string::npos)
          << e.what();
    }
  }
}

// Found by fuzz_bag_metadata: a version 5 metadata.yaml whose offered_qos_profiles string is not
// YAML made format_metadata (version 9 nests the profiles as YAML) throw yaml-cpp's anonymous
// parser error. The string is now written back as the string it was, and reads back unchanged.
TEST(Damaged, QosProfilesThatAreNotYamlAreKeptAsTheirText) {
  const std::string text =
      "rosbag2_bagfile_information:\n"
      "  version: 5\n"
      "  storage_identifier: sqlite3\n"
      "  duration: {nanoseconds: 10}\n"
      "  starting_time: {nanoseconds_since_epoch: 0}\n"
      "  message_count: 1\n"
      "  topics_with_message_count:\n"
      "    - topic_metadata:\n"
      "        name: /a\n"
      "        type: std_msgs/msg/String\n"
      "        serialization_format: cdr\n"
      "        offered_qos_profiles: \"- history: {\"\n"
      "      message_count: 1\n"
      "  relative_file_paths: [a_0.db3]\n";
  const BagMetadata metadata = parse_metadata(text, "metadata.yaml");
  ASSERT_EQ(metadata.topics_with_message_count.size(), 1u);
  const std::string printed = format_metadata(metadata);
  const BagMetadata back = parse_metadata(printed, "printed");
  ASSERT_EQ(back.topics_with_message_count.size(), 1u);
  EXPECT_EQ(back.topics_with_message_count[0].topic_metadata.offered_qos_profiles, "- history: {") << printed;
}

}  // namespace
}  // namespace afford::bag
