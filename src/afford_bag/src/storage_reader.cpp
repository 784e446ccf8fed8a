#include <cstring>
#include <fstream>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/storage.hpp"
#include "mcap_reader.hpp"
#include "sqlite_reader.hpp"

namespace afford::bag {

std::unique_ptr<StorageReader> open_storage(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw BagError(file, std::filesystem::exists(file) ? "cannot open for reading" : "no such file");
  char head[16]{};
  in.read(head, sizeof head);
  const auto n = static_cast<std::size_t>(in.gcount());
  if (n >= 8 && std::memcmp(head, detail::kMcapMagic, 8) == 0) return std::make_unique<detail::McapReader>(file);
  if (n == 16 && std::memcmp(head, "SQLite format 3", 16) == 0) return std::make_unique<detail::SqliteReader>(file);
  throw BagError(file, "neither an MCAP file nor an SQLite database (the two storages rosbag2 writes)");
}

std::string storage_extension(const std::string& storage_id) {
  if (storage_id == "mcap") return ".mcap";
  if (storage_id == "sqlite3") return ".db3";
  throw BagError(storage_id, "unknown storage id (afford_bag writes \"mcap\" and \"sqlite3\")");
}

}  // namespace afford::bag
