// Writing rosbag2's sqlite3 storage with its exact DDL (rosbag2_storage_sqlite3
// sqlite_storage.cpp `initialize()`): schema 4 (Iron+, with `message_definitions` and
// topics.type_description_hash) or 3 (Humble). Messages are inserted in transactions of up to a
// second of receive time (rosbag2 commits per write batch); `resilient` selects rosbag2's
// resilient preset (WAL journal, synchronous=NORMAL), so a killed recorder loses at most the
// open transaction.
#include <sqlite3.h>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/storage.hpp"
#include "sqlite_writer.hpp"

namespace afford::bag::detail {

namespace {

constexpr const char* kDdlV4[] = {
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL)",
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,metadata TEXT NOT NULL)",
    "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,serialization_format TEXT NOT "
    "NULL,offered_qos_profiles TEXT NOT NULL,type_description_hash TEXT NOT NULL)",
    "CREATE TABLE message_definitions(id INTEGER PRIMARY KEY,topic_type TEXT NOT NULL,encoding TEXT NOT "
    "NULL,encoded_message_definition TEXT NOT NULL,type_description_hash TEXT NOT NULL)",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, data BLOB NOT NULL)",
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC)",
};
constexpr const char* kDdlV3[] = {
    "CREATE TABLE schema(schema_version INTEGER PRIMARY KEY,ros_distro TEXT NOT NULL)",
    "CREATE TABLE metadata(id INTEGER PRIMARY KEY,metadata_version INTEGER NOT NULL,metadata TEXT NOT NULL)",
    "CREATE TABLE topics(id INTEGER PRIMARY KEY,name TEXT NOT NULL,type TEXT NOT NULL,serialization_format TEXT NOT "
    "NULL,offered_qos_profiles TEXT NOT NULL)",
    "CREATE TABLE messages(id INTEGER PRIMARY KEY,topic_id INTEGER NOT NULL,timestamp INTEGER NOT NULL, data BLOB NOT NULL)",
    "CREATE INDEX timestamp_idx ON messages (timestamp ASC)",
};

}  // namespace

SqliteWriter::SqliteWriter(std::filesystem::path file, const StorageOptions& options)
    : path_(std::move(file)), options_(options) {
  if (options_.sqlite_schema_version != 3 && options_.sqlite_schema_version != 4)
    throw BagError(path_, "sqlite3 schema version " + std::to_string(options_.sqlite_schema_version) +
                              " (afford_bag writes 3, Humble's, and 4, Iron's and later)");
  if (std::filesystem::exists(path_)) throw BagError(path_, "already exists");
  if (sqlite3_open_v2(path_.c_str(), &db_, SQLITE_OPEN_READWRITE | SQLITE_OPEN_CREATE, nullptr) != SQLITE_OK)
    throw BagError(path_, std::string("cannot create: ") + (db_ ? sqlite3_errmsg(db_) : "out of memory"));
  exec(options_.resilient ? "PRAGMA journal_mode=WAL" : "PRAGMA journal_mode=MEMORY");
  exec(options_.resilient ? "PRAGMA synchronous=NORMAL" : "PRAGMA synchronous=OFF");
  if (options_.sqlite_schema_version == 4)
    for (const char* sql : kDdlV4) exec(sql);
  else
    for (const char* sql : kDdlV3) exec(sql);
  sqlite3_stmt* s = prepare("INSERT INTO schema (schema_version, ros_distro) VALUES (?, ?)");
  sqlite3_bind_int(s, 1, options_.sqlite_schema_version);
  sqlite3_bind_text(s, 2, options_.ros_distro.c_str(), -1, SQLITE_TRANSIENT);
  step_and_finalize(s);
  insert_message_ = prepare("INSERT INTO messages (topic_id, timestamp, data) VALUES (?, ?, ?)");
}

SqliteWriter::~SqliteWriter() {
  try {
    if (!closed_) close({});
  } catch (...) {
  }
  if (insert_message_) sqlite3_finalize(insert_message_);
  if (db_) sqlite3_close(db_);
}

void SqliteWriter::exec(const char* sql) {
  char* error = nullptr;
  if (sqlite3_exec(db_, sql, nullptr, nullptr, &error) != SQLITE_OK) {
    const std::string what = error ? error : "unknown error";
    sqlite3_free(error);
    throw BagError(path_, std::string(sql).substr(0, 40) + "...: " + what);
  }
}

sqlite3_stmt* SqliteWriter::prepare(const char* sql) {
  sqlite3_stmt* s = nullptr;
  if (sqlite3_prepare_v2(db_, sql, -1, &s, nullptr) != SQLITE_OK)
    throw BagError(path_, std::string("cannot prepare ") + sql + ": " + sqlite3_errmsg(db_));
  return s;
}

void SqliteWriter::step_and_finalize(sqlite3_stmt* s) {
  const int rc = sqlite3_step(s);
  sqlite3_finalize(s);
  if (rc != SQLITE_DONE) throw BagError(path_, std::string("write failed: ") + sqlite3_errmsg(db_));
}

void SqliteWriter::create_topic(const TopicMetadata& t, const MessageDefinition& d) {
  if (topic_ids_.count(t.name)) return;
  const bool v4 = options_.sqlite_schema_version == 4;
  sqlite3_stmt* s = prepare(v4 ? "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles, "
                                 "type_description_hash) VALUES (?, ?, ?, ?, ?)"
                               : "INSERT INTO topics (name, type, serialization_format, offered_qos_profiles) "
                                 "VALUES (?, ?, ?, ?)");
  sqlite3_bind_text(s, 1, t.name.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 2, t.type.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 3, t.serialization_format.c_str(), -1, SQLITE_TRANSIENT);
  sqlite3_bind_text(s, 4, t.offered_qos_profiles.c_str(), -1, SQLITE_TRANSIENT);
  if (v4) sqlite3_bind_text(s, 5, t.type_description_hash.c_str(), -1, SQLITE_TRANSIENT);
  step_and_finalize(s);
  topic_ids_[t.name] = sqlite3_last_insert_rowid(db_);
  if (v4 && !defined_types_.count(t.type)) {
    defined_types_.insert(t.type);
    sqlite3_stmt* m = prepare("INSERT INTO message_definitions (topic_type, encoding, encoded_message_definition, "
                              "type_description_hash) VALUES (?, ?, ?, ?)");
    sqlite3_bind_text(m, 1, t.type.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(m, 2, d.text.empty() ? "unknown" : d.encoding.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(m, 3, d.text.c_str(), -1, SQLITE_TRANSIENT);
    sqlite3_bind_text(m, 4, t.type_description_hash.c_str(), -1, SQLITE_TRANSIENT);
    step_and_finalize(m);
  }
}

void SqliteWriter::write(const BagMessage& m) {
  const auto id = topic_ids_.find(m.topic);
  if (id == topic_ids_.end()) throw BagError(path_, "message on topic " + m.topic + ", which was never created");
  if (!in_transaction_) {
    exec("BEGIN TRANSACTION");
    in_transaction_ = true;
    transaction_start_ = m.recv_timestamp;
  }
  sqlite3_reset(insert_message_);
  sqlite3_bind_int64(insert_message_, 1, id->second);
  sqlite3_bind_int64(insert_message_, 2, m.recv_timestamp);
  sqlite3_bind_blob(insert_message_, 3, m.data.data(), static_cast<int>(m.data.size()), SQLITE_STATIC);
  if (sqlite3_step(insert_message_) != SQLITE_DONE)
    throw BagError(path_, std::string("write failed: ") + sqlite3_errmsg(db_));
  bytes_ += m.data.size() + 24;
  if (m.recv_timestamp - transaction_start_ >= options_.max_chunk_duration_ns) flush();
}

void SqliteWriter::flush() {
  if (!in_transaction_) return;
  exec("COMMIT");
  in_transaction_ = false;
}

void SqliteWriter::close(const std::string& serialized_metadata) {
  if (closed_) return;
  closed_ = true;
  flush();
  if (!serialized_metadata.empty()) {
    sqlite3_stmt* s = prepare("INSERT INTO metadata (metadata_version, metadata) VALUES (?, ?)");
    sqlite3_bind_int(s, 1, options_.sqlite_schema_version == 4 ? 9 : 5);
    sqlite3_bind_text(s, 2, serialized_metadata.c_str(), -1, SQLITE_TRANSIENT);
    step_and_finalize(s);
  }
  // Fold the WAL back into the database, so the file alone is the bag (a reader in a read-only
  // folder opens it immutable and cannot see a WAL).
  if (options_.resilient) exec("PRAGMA wal_checkpoint(TRUNCATE)");
}

}  // namespace afford::bag::detail
