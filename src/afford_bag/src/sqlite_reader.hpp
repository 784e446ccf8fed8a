// The sqlite3 storage reader (see sqlite_reader.cpp).
#pragma once

#include <map>
#include <set>

#include "afford_bag/storage.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace afford::bag::detail {

class SqliteReader final : public StorageReader {
 public:
  explicit SqliteReader(std::filesystem::path file);
  ~SqliteReader() override;
  SqliteReader(const SqliteReader&) = delete;
  SqliteReader& operator=(const SqliteReader&) = delete;

  const std::filesystem::path& path() const override { return path_; }
  std::string storage_identifier() const override { return "sqlite3"; }
  const StorageSummary& summary() const override { return summary_; }
  bool read_next(BagMessage& out) override;
  void rewind() override;
  const std::vector<std::string>& problems() const override { return problems_; }
  int schema_version() const { return schema_version_; }

 private:
  void open();
  bool has_table(const std::string& name);
  std::set<std::string> columns(const std::string& table);
  void read_topics();
  void read_definitions();
  void read_counts();

  std::filesystem::path path_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* next_ = nullptr;
  int schema_version_ = 0;
  std::map<std::int64_t, std::string> topic_names_;
  StorageSummary summary_;
  std::vector<std::string> problems_;
};

}  // namespace afford::bag::detail
