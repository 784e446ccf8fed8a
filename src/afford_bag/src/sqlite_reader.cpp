// Reading rosbag2's sqlite3 storage, every schema version it has written (rosbag2_storage_sqlite3
// sqlite_storage.cpp): v1/v2 (no `schema` table; v2 has topics.offered_qos_profiles), v3 (Humble:
// `schema`, `metadata`), v4 (Iron+: topics.type_description_hash, `message_definitions`).
// A file in a read-only folder whose journal is WAL cannot get its shared-memory file, so it is
// opened immutable (the WAL then must have been checkpointed, as rosbag2 does on close).
#include <algorithm>
#include <set>

#include <sqlite3.h>

#include "afford_bag/bag_error.hpp"
#include "sqlite_reader.hpp"

namespace afford::bag::detail {

namespace {

std::string column_text(sqlite3_stmt* s, int i) {
  const auto* p = sqlite3_column_text(s, i);
  return p ? reinterpret_cast<const char*>(p) : "";
}

}  // namespace

SqliteReader::SqliteReader(std::filesystem::path file) : path_(std::move(file)) {
  try {
    open();
    read_topics();
    read_definitions();
    read_counts();
    rewind();
  } catch (...) {
    // A constructor that throws runs no destructor: close what sqlite3 opened (it allocates a
    // connection even for a file it refuses).
    if (next_) sqlite3_finalize(next_), next_ = nullptr;
    if (db_) sqlite3_close(db_), db_ = nullptr;
    throw;
  }
}

SqliteReader::~SqliteReader() {
  if (next_) sqlite3_finalize(next_);
  if (db_) sqlite3_close(db_);
}

void SqliteReader::open() {
  auto try_open = [&](const std::string& uri) {
    if (db_) sqlite3_close(db_), db_ = nullptr;
    if (sqlite3_open_v2(uri.c_str(), &db_, SQLITE_OPEN_READONLY | SQLITE_OPEN_URI, nullptr) != SQLITE_OK) return false;
    sqlite3_stmt* probe = nullptr;
    const bool ok = sqlite3_prepare_v2(db_, "SELECT name FROM sqlite_master", -1, &probe, nullptr) == SQLITE_OK &&
                    sqlite3_step(probe) != SQLITE_ERROR;
    const int code = sqlite3_errcode(db_);
    sqlite3_finalize(probe);
    if (code == SQLITE_NOTADB) throw BagError(path_, "not an SQLite database");
    return ok && code != SQLITE_CANTOPEN && code != SQLITE_READONLY;
  };
  const std::string uri = "file:" + path_.string();
  if (try_open(uri + "?mode=ro")) return;
  if (try_open(uri + "?immutable=1")) {
    if (std::filesystem::exists(path_.string() + "-wal"))
      problems_.push_back("opened immutable (read-only folder): messages still in " + path_.filename().string() +
                          "-wal are not read");
    return;
  }
  throw BagError(path_, std::string("cannot open as SQLite: ") + sqlite3_errmsg(db_));
}

bool SqliteReader::has_table(const std::string& name) {
  sqlite3_stmt* s = nullptr;
  sqlite3_prepare_v2(db_, "SELECT 1 FROM sqlite_master WHERE type='table' AND name=?", -1, &s, nullptr);
  sqlite3_bind_text(s, 1, name.c_str(), -1, SQLITE_TRANSIENT);
  const bool found = sqlite3_step(s) == SQLITE_ROW;
  sqlite3_finalize(s);
  return found;
}

std::set<std::string> SqliteReader::columns(const std::string& table) {
  std::set<std::string> out;
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, ("PRAGMA table_info(" + table + ")").c_str(), -1, &s, nullptr) == SQLITE_OK)
    while (sqlite3_step(s) == SQLITE_ROW) out.insert(column_text(s, 1));
  sqlite3_finalize(s);
  return out;
}

void SqliteReader::read_topics() {
  if (has_table("schema")) {
    sqlite3_stmt* s = nullptr;
    if (sqlite3_prepare_v2(db_, "SELECT schema_version, ros_distro FROM schema", -1, &s, nullptr) == SQLITE_OK &&
        sqlite3_step(s) == SQLITE_ROW) {
      schema_version_ = sqlite3_column_int(s, 0);
      summary_.ros_distro = column_text(s, 1);
    }
    sqlite3_finalize(s);
  }
  if (!has_table("topics")) {
    problems_.push_back("no `topics` table: no message can be attributed to a topic");
    return;
  }
  const auto cols = columns("topics");
  if (schema_version_ == 0) schema_version_ = cols.count("offered_qos_profiles") ? 2 : 1;
  std::string sql = "SELECT id, name, type, serialization_format";
  sql += cols.count("offered_qos_profiles") ? ", offered_qos_profiles" : ", ''";
  sql += cols.count("type_description_hash") ? ", type_description_hash" : ", ''";
  sql += " FROM topics ORDER BY id";
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql.c_str(), -1, &s, nullptr) != SQLITE_OK) {
    problems_.push_back(std::string("`topics` table unreadable: ") + sqlite3_errmsg(db_));
    return;
  }
  while (sqlite3_step(s) == SQLITE_ROW) {
    TopicMetadata t{column_text(s, 1), column_text(s, 2), column_text(s, 3), column_text(s, 4), column_text(s, 5)};
    topic_names_[sqlite3_column_int64(s, 0)] = t.name;
    summary_.message_counts[t.name] = 0;
    summary_.topics.push_back(std::move(t));
  }
  sqlite3_finalize(s);
}

void SqliteReader::read_definitions() {
  if (!has_table("message_definitions")) return;  // schema < 4: Humble embeds no definitions
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, "SELECT topic_type, encoding, encoded_message_definition FROM message_definitions ORDER BY id",
                         -1, &s, nullptr) != SQLITE_OK) {
    problems_.push_back(std::string("`message_definitions` table unreadable: ") + sqlite3_errmsg(db_));
    return;
  }
  while (sqlite3_step(s) == SQLITE_ROW)
    summary_.definitions.push_back({column_text(s, 0), column_text(s, 1), column_text(s, 2)});
  sqlite3_finalize(s);
}

void SqliteReader::read_counts() {
  if (!has_table("messages")) {
    problems_.push_back("no `messages` table: the file holds no messages");
    return;
  }
  const char* sql = "SELECT topic_id, COUNT(*), MIN(timestamp), MAX(timestamp) FROM messages GROUP BY topic_id";
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK) {
    problems_.push_back(std::string("`messages` table unreadable: ") + sqlite3_errmsg(db_));
    return;
  }
  bool first = true;
  while (sqlite3_step(s) == SQLITE_ROW) {
    const auto topic = topic_names_.find(sqlite3_column_int64(s, 0));
    const auto count = static_cast<std::uint64_t>(sqlite3_column_int64(s, 1));
    if (topic == topic_names_.end()) {
      problems_.push_back(std::to_string(count) + " messages refer to topic id " +
                          std::to_string(sqlite3_column_int64(s, 0)) + ", which `topics` does not list; skipped");
      continue;
    }
    summary_.message_counts[topic->second] += count;
    summary_.message_count += count;
    const auto lo = sqlite3_column_int64(s, 2), hi = sqlite3_column_int64(s, 3);
    summary_.starting_time = first ? lo : std::min(summary_.starting_time, static_cast<std::int64_t>(lo));
    summary_.ending_time = first ? hi : std::max(summary_.ending_time, static_cast<std::int64_t>(hi));
    first = false;
  }
  sqlite3_finalize(s);
}

void SqliteReader::rewind() {
  if (next_) sqlite3_finalize(next_), next_ = nullptr;
  if (!has_table("messages")) return;
  sqlite3_prepare_v2(db_, "SELECT topic_id, timestamp, data FROM messages ORDER BY timestamp, id", -1, &next_, nullptr);
}

bool SqliteReader::read_next(BagMessage& out) {
  while (next_) {
    const int rc = sqlite3_step(next_);
    if (rc == SQLITE_DONE) return false;
    if (rc != SQLITE_ROW) {
      problems_.push_back(std::string("reading `messages` stopped: ") + sqlite3_errmsg(db_));
      sqlite3_finalize(next_), next_ = nullptr;
      return false;
    }
    const auto topic = topic_names_.find(sqlite3_column_int64(next_, 0));
    if (topic == topic_names_.end()) continue;  // counted in read_counts' problems
    out.topic = topic->second;
    out.recv_timestamp = out.send_timestamp = sqlite3_column_int64(next_, 1);
    const auto* blob = static_cast<const std::uint8_t*>(sqlite3_column_blob(next_, 2));
    out.data.assign(blob, blob + sqlite3_column_bytes(next_, 2));
    return true;
  }
  return false;
}

}  // namespace afford::bag::detail
