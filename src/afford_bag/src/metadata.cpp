#include "afford_bag/metadata.hpp"

#include <fstream>
#include <sstream>

#include <yaml-cpp/yaml.h>

#include "afford_bag/bag_error.hpp"
#include "afford_files/atomic_write.hpp"

namespace afford::bag {

namespace {

constexpr const char* kTopKey = "rosbag2_bagfile_information";

template <typename T>
T required(const YAML::Node& node, const char* key, const std::filesystem::path& name) {
  const YAML::Node v = node[key];
  if (!v) throw BagError(name, std::string("metadata has no \"") + key + "\"");
  try {
    return v.as<T>();
  } catch (const YAML::Exception& e) {
    throw BagError(name, std::string("metadata field \"") + key + "\": " + e.what());
  }
}

template <typename T>
T optional(const YAML::Node& node, const char* key, T fallback) {
  const YAML::Node v = node[key];
  return v && !v.IsNull() ? v.as<T>() : fallback;
}

std::int64_t nanoseconds(const YAML::Node& node, const char* key, const char* inner, const std::filesystem::path& name) {
  const YAML::Node v = node[key];
  if (!v) throw BagError(name, std::string("metadata has no \"") + key + "\"");
  return required<std::int64_t>(v, inner, name);
}

TopicMetadata parse_topic(const YAML::Node& node, int version, const std::filesystem::path& name) {
  TopicMetadata t;
  t.name = required<std::string>(node, "name", name);
  t.type = required<std::string>(node, "type", name);
  t.serialization_format = required<std::string>(node, "serialization_format", name);
  if (const YAML::Node q = node["offered_qos_profiles"]; q && !q.IsNull()) {
    // Up to version 8 a YAML string holding the sequence; in 9 the sequence itself.
    t.offered_qos_profiles = q.IsScalar() ? q.as<std::string>() : YAML::Dump(q);
  }
  if (version >= 7) t.type_description_hash = optional<std::string>(node, "type_description_hash", "");
  return t;
}

}  // namespace

BagMetadata parse_metadata(const std::string& text, const std::filesystem::path& name) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw BagError(name, std::string("metadata is not YAML: ") + e.what());
  }
  // A document that is not a map (a scalar, a list) has no top key: yaml-cpp would throw its own
  // anonymous error for the lookup (found by fuzz_bag_metadata).
  if (!root.IsMap()) throw BagError(name, "metadata is not a map of rosbag2 fields");
  const YAML::Node m = root[kTopKey] ? root[kTopKey] : root;
  if (!m.IsMap()) throw BagError(name, "metadata is not a map of rosbag2 fields");
  try {
    BagMetadata b;
    b.version = required<int>(m, "version", name);
    b.storage_identifier = required<std::string>(m, "storage_identifier", name);
    b.duration = nanoseconds(m, "duration", "nanoseconds", name);
    b.starting_time = nanoseconds(m, "starting_time", "nanoseconds_since_epoch", name);
    b.message_count = required<std::uint64_t>(m, "message_count", name);
    for (const auto& item : m["topics_with_message_count"]) {
      TopicInformation t;
      t.topic_metadata = parse_topic(item["topic_metadata"], b.version, name);
      t.message_count = required<std::uint64_t>(item, "message_count", name);
      b.topics_with_message_count.push_back(std::move(t));
    }
    b.compression_format = optional<std::string>(m, "compression_format", "");
    b.compression_mode = optional<std::string>(m, "compression_mode", "");
    for (const auto& p : m["relative_file_paths"]) b.relative_file_paths.push_back(p.as<std::string>());
    for (const auto& f : m["files"]) {
      FileInformation fi;
      fi.path = required<std::string>(f, "path", name);
      fi.starting_time = nanoseconds(f, "starting_time", "nanoseconds_since_epoch", name);
      fi.duration = nanoseconds(f, "duration", "nanoseconds", name);
      fi.message_count = required<std::uint64_t>(f, "message_count", name);
      b.files.push_back(std::move(fi));
    }
    if (const YAML::Node c = m["custom_data"]; c && c.IsMap())
      for (const auto& kv : c) b.custom_data[kv.first.as<std::string>()] = kv.second.as<std::string>();
    b.ros_distro = optional<std::string>(m, "ros_distro", "");
    return b;
  } catch (const YAML::Exception& e) {
    throw BagError(name, std::string("malformed metadata: ") + e.what());
  }
}

BagMetadata read_metadata(const std::filesystem::path& bag_folder) {
  const auto file = bag_folder / kMetadataFile;
  std::ifstream in(file);
  if (!in) throw BagError(file, "cannot open (a bag folder holds metadata.yaml; `afford bag reindex` rebuilds it)");
  std::stringstream text;
  text << in.rdbuf();
  return parse_metadata(text.str(), file);
}

namespace {

void emit_time(YAML::Emitter& e, const char* key, const char* inner, std::int64_t v) {
  e << YAML::Key << key << YAML::Value << YAML::BeginMap << YAML::Key << inner << YAML::Value << v << YAML::EndMap;
}

void emit_topic(YAML::Emitter& e, const TopicMetadata& t, int version) {
  e << YAML::BeginMap;
  e << YAML::Key << "name" << YAML::Value << t.name;
  e << YAML::Key << "type" << YAML::Value << t.type;
  e << YAML::Key << "serialization_format" << YAML::Value << t.serialization_format;
  e << YAML::Key << "offered_qos_profiles" << YAML::Value;
  // Version 9 nests the profiles as YAML; text that is not YAML (a damaged older bag's string)
  // is written as the string it was, which parse_metadata reads back unchanged.
  YAML::Node q(YAML::NodeType::Sequence);
  bool nested = version >= 9;
  if (nested && !t.offered_qos_profiles.empty()) {
    try {
      q = YAML::Load(t.offered_qos_profiles);
    } catch (const YAML::Exception&) {
      nested = false;
    }
  }
  if (nested) {
    e << q;
  } else {
    e << YAML::DoubleQuoted << t.offered_qos_profiles;
  }
  if (version >= 7) e << YAML::Key << "type_description_hash" << YAML::Value << t.type_description_hash;
  e << YAML::EndMap;
}

}  // namespace

std::string format_metadata(const BagMetadata& b, int version, bool top_level_key) {
  YAML::Emitter e;
  e << YAML::BeginMap;
  if (top_level_key) e << YAML::Key << kTopKey << YAML::Value << YAML::BeginMap;
  e << YAML::Key << "version" << YAML::Value << version;
  e << YAML::Key << "storage_identifier" << YAML::Value << b.storage_identifier;
  emit_time(e, "duration", "nanoseconds", b.duration);
  emit_time(e, "starting_time", "nanoseconds_since_epoch", b.starting_time);
  e << YAML::Key << "message_count" << YAML::Value << b.message_count;
  e << YAML::Key << "topics_with_message_count" << YAML::Value << YAML::BeginSeq;
  for (const auto& t : b.topics_with_message_count) {
    e << YAML::BeginMap << YAML::Key << "topic_metadata" << YAML::Value;
    emit_topic(e, t.topic_metadata, version);
    e << YAML::Key << "message_count" << YAML::Value << t.message_count << YAML::EndMap;
  }
  e << YAML::EndSeq;
  e << YAML::Key << "compression_format" << YAML::Value << YAML::DoubleQuoted << b.compression_format;
  e << YAML::Key << "compression_mode" << YAML::Value << YAML::DoubleQuoted << b.compression_mode;
  e << YAML::Key << "relative_file_paths" << YAML::Value << YAML::BeginSeq;
  for (const auto& p : b.relative_file_paths) e << p;
  e << YAML::EndSeq;
  e << YAML::Key << "files" << YAML::Value << YAML::BeginSeq;
  for (const auto& f : b.files) {
    e << YAML::BeginMap << YAML::Key << "path" << YAML::Value << f.path;
    emit_time(e, "starting_time", "nanoseconds_since_epoch", f.starting_time);
    emit_time(e, "duration", "nanoseconds", f.duration);
    e << YAML::Key << "message_count" << YAML::Value << f.message_count << YAML::EndMap;
  }
  e << YAML::EndSeq;
  if (version >= 6) {
    e << YAML::Key << "custom_data" << YAML::Value;
    if (b.custom_data.empty()) {
      e << YAML::Null;
    } else {
      e << YAML::BeginMap;
      for (const auto& [k, v] : b.custom_data) e << YAML::Key << k << YAML::Value << v;
      e << YAML::EndMap;
    }
  }
  if (version >= 8) e << YAML::Key << "ros_distro" << YAML::Value << YAML::DoubleQuoted << b.ros_distro;
  if (top_level_key) e << YAML::EndMap;
  e << YAML::EndMap;
  return std::string(e.c_str()) + "\n";
}

void write_metadata(const BagMetadata& metadata, const std::filesystem::path& bag_folder, int version) {
  const auto file = bag_folder / kMetadataFile;
  try {
    files::write_file_atomically(file, format_metadata(metadata, version));
  } catch (const files::FileWriteError& e) {
    throw BagError(file, "cannot write: " + e.reason());
  }
}

std::string ros_distro_from_serialized_metadata(const std::string& text) {
  try {
    const YAML::Node root = YAML::Load(text);
    const YAML::Node m = root[kTopKey] ? root[kTopKey] : root;
    return m.IsMap() && m["ros_distro"] ? m["ros_distro"].as<std::string>() : "";
  } catch (const YAML::Exception&) {
    return "";
  }
}

}  // namespace afford::bag
