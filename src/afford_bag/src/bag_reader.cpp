#include "afford_bag/bag_reader.hpp"

#include <algorithm>
#include <map>
#include <regex>

#include "afford_bag/bag_error.hpp"

namespace afford::bag {

namespace {

void merge_topics(const StorageReader& r, std::vector<TopicMetadata>& topics, std::vector<MessageDefinition>& defs) {
  for (const auto& t : r.summary().topics)
    if (std::none_of(topics.begin(), topics.end(), [&](const TopicMetadata& x) { return x.name == t.name; }))
      topics.push_back(t);
  for (const auto& d : r.summary().definitions)
    if (std::none_of(defs.begin(), defs.end(), [&](const MessageDefinition& x) { return x.topic_type == d.topic_type; }))
      defs.push_back(d);
}

std::uint64_t sizes(const std::vector<std::filesystem::path>& files) {
  std::uint64_t total = 0;
  for (const auto& f : files) {
    std::error_code ec;
    const auto s = std::filesystem::file_size(f, ec);
    if (!ec) total += s;
  }
  return total;
}

}  // namespace

BagReader::BagReader(const std::filesystem::path& bag) : bag_(bag) {
  if (std::filesystem::is_directory(bag)) {
    metadata_ = read_metadata(bag);
    if (metadata_.relative_file_paths.empty() && metadata_.message_count > 0)
      throw BagError(bag / kMetadataFile, "lists no storage files but " + std::to_string(metadata_.message_count) + " messages");
    for (const auto& rel : metadata_.relative_file_paths) {
      // Up to version 3 the paths carried the bag folder's name in front (rosbag2 resolve_relative_paths).
      std::filesystem::path p = bag / rel;
      if (!std::filesystem::exists(p) && metadata_.version <= 3) p = bag.parent_path() / rel;
      files_.push_back(p);
      readers_.push_back(open_storage(p));
    }
  } else {
    files_.push_back(bag);
    readers_.push_back(open_storage(bag));
    metadata_ = metadata_from_storage(readers_, bag.parent_path());
  }
  metadata_.bag_size = sizes(files_);
  for (const auto& r : readers_) merge_topics(*r, topics_, definitions_);
}

BagReader::~BagReader() = default;
BagReader::BagReader(BagReader&&) noexcept = default;
BagReader& BagReader::operator=(BagReader&&) noexcept = default;

bool BagReader::read_next(BagMessage& out) {
  for (; current_ < readers_.size(); ++current_)
    if (readers_[current_]->read_next(out)) return true;
  return false;
}

void BagReader::rewind() {
  for (auto& r : readers_) r->rewind();
  current_ = 0;
}

std::vector<std::string> BagReader::problems() const {
  std::vector<std::string> out;
  for (const auto& r : readers_)
    for (const auto& p : r->problems()) out.push_back(r->path().filename().string() + ": " + p);
  return out;
}

std::vector<std::string> BagReader::check_metadata() const {
  std::vector<std::string> out;
  const BagMetadata actual = metadata_from_storage(readers_, bag_);
  if (actual.message_count != metadata_.message_count)
    out.push_back("metadata.yaml says " + std::to_string(metadata_.message_count) + " messages, the files hold " +
                  std::to_string(actual.message_count));
  if (actual.message_count > 0 && (actual.starting_time != metadata_.starting_time || actual.duration != metadata_.duration))
    out.push_back("metadata.yaml says start " + std::to_string(metadata_.starting_time) + " ns, duration " +
                  std::to_string(metadata_.duration) + " ns; the files' messages start at " +
                  std::to_string(actual.starting_time) + " ns and span " + std::to_string(actual.duration) + " ns");
  std::map<std::string, const TopicInformation*> listed;
  for (const auto& t : metadata_.topics_with_message_count) listed[t.topic_metadata.name] = &t;
  for (const auto& t : actual.topics_with_message_count) {
    const auto it = listed.find(t.topic_metadata.name);
    if (it == listed.end()) {
      if (t.message_count > 0)
        out.push_back("topic " + t.topic_metadata.name + " (" + std::to_string(t.message_count) +
                      " messages) is not in metadata.yaml");
      continue;
    }
    if (it->second->message_count != t.message_count)
      out.push_back("topic " + t.topic_metadata.name + ": metadata.yaml says " + std::to_string(it->second->message_count) +
                    " messages, the files hold " + std::to_string(t.message_count));
    if (!t.topic_metadata.type.empty() && it->second->topic_metadata.type != t.topic_metadata.type)
      out.push_back("topic " + t.topic_metadata.name + ": metadata.yaml says type " + it->second->topic_metadata.type +
                    ", the files say " + t.topic_metadata.type);
  }
  return out;
}

BagMetadata metadata_from_storage(const std::vector<std::unique_ptr<StorageReader>>& readers,
                                  const std::filesystem::path& bag_folder) {
  BagMetadata m;
  bool any = false;
  std::int64_t end = 0;
  std::map<std::string, std::size_t> topic_index;
  for (const auto& r : readers) {
    const StorageSummary& s = r->summary();
    if (m.storage_identifier.empty()) m.storage_identifier = r->storage_identifier();
    const auto rel = std::filesystem::relative(r->path(), bag_folder).generic_string();
    m.relative_file_paths.push_back(rel);
    m.files.push_back({rel, s.starting_time, s.ending_time - s.starting_time, s.message_count});
    for (const auto& t : s.topics) {
      auto [it, added] = topic_index.emplace(t.name, m.topics_with_message_count.size());
      if (added) m.topics_with_message_count.push_back({t, 0});
      const auto c = s.message_counts.find(t.name);
      m.topics_with_message_count[it->second].message_count += c == s.message_counts.end() ? 0 : c->second;
    }
    m.message_count += s.message_count;
    if (s.message_count > 0) {
      m.starting_time = any ? std::min(m.starting_time, s.starting_time) : s.starting_time;
      end = any ? std::max(end, s.ending_time) : s.ending_time;
      any = true;
    }
    if (!s.ros_distro.empty()) m.ros_distro = s.ros_distro;
  }
  m.duration = end - m.starting_time;
  return m;
}

std::vector<std::filesystem::path> storage_files_of(const std::filesystem::path& folder) {
  if (!std::filesystem::is_directory(folder)) throw BagError(folder, "not a folder");
  const std::regex pattern(R"(.+_(\d+)\.(mcap|db3))");
  std::vector<std::pair<long, std::filesystem::path>> found;
  std::string ext;
  for (const auto& e : std::filesystem::directory_iterator(folder)) {
    std::smatch m;
    const std::string name = e.path().filename().string();
    if (!e.is_regular_file() || !std::regex_match(name, m, pattern)) continue;
    if (!ext.empty() && ext != m[2]) throw BagError(folder, "holds both .mcap and .db3 storage files");
    ext = m[2];
    found.emplace_back(std::stol(m[1]), e.path());
  }
  if (found.empty()) throw BagError(folder, "holds no storage files named <name>_<N>.mcap or <name>_<N>.db3");
  std::sort(found.begin(), found.end());
  std::vector<std::filesystem::path> out;
  for (auto& f : found) out.push_back(std::move(f.second));
  return out;
}

BagMetadata reindex(const std::filesystem::path& folder, std::vector<std::string>* problems) {
  std::vector<std::unique_ptr<StorageReader>> readers;
  for (const auto& f : storage_files_of(folder)) readers.push_back(open_storage(f));
  BagMetadata m = metadata_from_storage(readers, folder);
  if (problems)
    for (const auto& r : readers)
      for (const auto& p : r->problems()) problems->push_back(r->path().filename().string() + ": " + p);
  write_metadata(m, folder);
  return m;
}

}  // namespace afford::bag
