#include "afford_bag/bag_writer.hpp"

#include <algorithm>

#include "afford_bag/bag_error.hpp"
#include "mcap_writer.hpp"
#include "sqlite_writer.hpp"

namespace afford::bag {

std::unique_ptr<StorageWriter> create_storage(const std::filesystem::path& file, const StorageOptions& options) {
  if (options.storage_id == "mcap") return std::make_unique<detail::McapWriter>(file, options);
  if (options.storage_id == "sqlite3") return std::make_unique<detail::SqliteWriter>(file, options);
  throw BagError(file, "unknown storage id \"" + options.storage_id + "\" (afford_bag writes \"mcap\" and \"sqlite3\")");
}

BagWriter::BagWriter(const std::filesystem::path& uri, StorageOptions storage, SplitOptions split)
    : uri_(uri), storage_(std::move(storage)), split_(split) {
  storage_extension(storage_.storage_id);  // refuses an unknown id before anything is created
  if (split_.max_bagfile_size != 0 && split_.max_bagfile_size < kMinimumSplitSize)
    throw BagError(uri, "split size " + std::to_string(split_.max_bagfile_size) + " bytes is below rosbag2's minimum of " +
                            std::to_string(kMinimumSplitSize));
  if (std::filesystem::exists(uri)) throw BagError(uri, "already exists (a bag is written into a new folder)");
  std::error_code ec;
  std::filesystem::create_directories(uri, ec);
  if (ec) throw BagError(uri, "cannot create the bag folder: " + ec.message());
  metadata_.storage_identifier = storage_.storage_id;
  metadata_.ros_distro = storage_.ros_distro;
  open_next_file();
}

BagWriter::~BagWriter() {
  try {
    close();
  } catch (...) {
  }
}

void BagWriter::open_next_file() {
  const std::string name = uri_.filename().string() + "_" + std::to_string(metadata_.relative_file_paths.size()) +
                           storage_extension(storage_.storage_id);
  file_ = create_storage(uri_ / name, storage_);
  metadata_.relative_file_paths.push_back(name);
  current_ = {name, 0, 0, 0};
  for (const auto& [topic, definition] : topics_) file_->create_topic(topic, definition);
}

void BagWriter::finish_file() {
  if (!file_) return;
  metadata_.files.push_back(current_);
  file_->close(format_metadata(metadata_, 9, false));
  file_.reset();
}

void BagWriter::create_topic(const TopicMetadata& topic, const MessageDefinition& definition) {
  if (topic_index_.count(topic.name)) return;
  topic_index_[topic.name] = topics_.size();
  topics_.emplace_back(topic, definition);
  metadata_.topics_with_message_count.push_back({topic, 0});
  file_->create_topic(topic, definition);
}

void BagWriter::write(const BagMessage& m) {
  if (closed_) throw BagError(uri_, "write after close");
  const auto topic = topic_index_.find(m.topic);
  if (topic == topic_index_.end()) throw BagError(uri_, "message on topic " + m.topic + ", which was never created");
  const bool split_by_size = split_.max_bagfile_size != 0 && file_->bytes_written() >= split_.max_bagfile_size;
  const bool split_by_time = split_.max_bagfile_duration != 0 && current_.message_count > 0 &&
                             m.recv_timestamp - current_.starting_time >= split_.max_bagfile_duration;
  if (split_by_size || split_by_time) {
    finish_file();
    open_next_file();
  }
  file_->write(m);
  if (current_.message_count == 0) current_.starting_time = m.recv_timestamp;
  current_.starting_time = std::min(current_.starting_time, m.recv_timestamp);
  ++current_.message_count;
  current_.duration = std::max(current_.duration, m.recv_timestamp - current_.starting_time);
  metadata_.starting_time = any_message_ ? std::min(metadata_.starting_time, m.recv_timestamp) : m.recv_timestamp;
  last_time_ = any_message_ ? std::max(last_time_, m.recv_timestamp) : m.recv_timestamp;
  any_message_ = true;
  metadata_.duration = last_time_ - metadata_.starting_time;
  ++metadata_.message_count;
  ++metadata_.topics_with_message_count[topic->second].message_count;
}

void BagWriter::flush() {
  if (file_) file_->flush();
}

void BagWriter::close() {
  if (closed_) return;
  closed_ = true;
  finish_file();
  write_metadata(metadata_, uri_);
}

}  // namespace afford::bag
