// The sqlite3 storage writer (see sqlite_writer.cpp).
#pragma once

#include <map>
#include <set>

#include "afford_bag/storage.hpp"

struct sqlite3;
struct sqlite3_stmt;

namespace afford::bag::detail {

class SqliteWriter final : public StorageWriter {
 public:
  SqliteWriter(std::filesystem::path file, const StorageOptions& options);
  ~SqliteWriter() override;
  SqliteWriter(const SqliteWriter&) = delete;
  SqliteWriter& operator=(const SqliteWriter&) = delete;

  const std::filesystem::path& path() const override { return path_; }
  void create_topic(const TopicMetadata& topic, const MessageDefinition& definition) override;
  void write(const BagMessage& message) override;
  void flush() override;
  void close(const std::string& serialized_metadata) override;
  std::uint64_t bytes_written() const override { return bytes_; }

 private:
  void exec(const char* sql);
  sqlite3_stmt* prepare(const char* sql);
  void step_and_finalize(sqlite3_stmt* s);

  std::filesystem::path path_;
  StorageOptions options_;
  sqlite3* db_ = nullptr;
  sqlite3_stmt* insert_message_ = nullptr;
  std::map<std::string, std::int64_t> topic_ids_;
  std::set<std::string> defined_types_;
  bool in_transaction_ = false, closed_ = false;
  std::int64_t transaction_start_ = 0;
  std::uint64_t bytes_ = 0;
};

}  // namespace afford::bag::detail
