// `afford bag info | reindex | convert`: the storage side of `ros2 bag`, over afford_bag.
#include <algorithm>
#include <iostream>

#include "afford_bag/bag_error.hpp"
#include "afford_bag/bag_reader.hpp"
#include "afford_bag/bag_writer.hpp"
#include "afford_bag/mcap_layout.hpp"
#include "bag_verbs.hpp"
#include "guarded.hpp"
#include "verb_registry.hpp"

namespace bag_verb {

using namespace afford::bag;

void warn_all(const std::vector<std::string>& lines, const char* what) {
  for (const auto& l : lines) std::cerr << "[WARN] " << what << ": " << l << "\n";
}

void add_info(CLI::App& bag) {
  auto* cmd = bag.add_subcommand("info", "Print a bag's files, duration, start, message counts and topics, as `ros2 bag info`");
  static std::string path;
  static bool verbose = false;
  cmd->add_option("bag", path, "A bag folder (with metadata.yaml) or one .mcap / .db3 file")->required();
  cmd->add_flag("-v,--verbose", verbose, "Also check metadata.yaml against the files and show each MCAP file's layout");
  cmd->callback([] {
    afford::cli::guarded([] {
      BagReader reader(path);
      std::cout << format_info(reader.metadata());
      warn_all(reader.problems(), "damaged");
      if (!verbose) return;
      const auto disagree = reader.check_metadata();
      std::cout << "Check:             " << (disagree.empty() ? "metadata.yaml agrees with the files" : "see warnings") << "\n";
      warn_all(disagree, "metadata.yaml");
      std::cout << "Definitions:       " << reader.definitions().size() << " embedded\n";
      for (const auto& f : reader.files()) {
        if (f.extension() != ".mcap") continue;
        const McapLayout l = inspect_mcap(f);
        std::cout << "MCAP " << f.filename().string() << ": profile " << l.profile << ", library " << l.library << ", "
                  << l.chunk_count << " chunks";
        for (const auto& c : l.compressions) std::cout << " " << c;
        std::cout << (l.used_summary ? ", summary used" : ", scanned (no usable summary)") << "\n";
      }
    });
  });
}

void add_reindex(CLI::App& bag) {
  auto* cmd = bag.add_subcommand("reindex", "Rebuild a bag folder's metadata.yaml from its storage files, as `ros2 bag reindex`");
  static std::string folder;
  cmd->add_option("bag", folder, "The bag folder (files named <name>_<N>.mcap or <name>_<N>.db3)")->required();
  cmd->callback([] {
    afford::cli::guarded([] {
      std::vector<std::string> problems;
      const BagMetadata m = reindex(folder, &problems);
      warn_all(problems, "damaged (left out)");
      std::cout << "reindexed " << folder << ": " << m.relative_file_paths.size() << " files, " << m.message_count
                << " messages on " << m.topics_with_message_count.size() << " topics\n";
    });
  });
}

void add_convert(CLI::App& bag) {
  auto* cmd = bag.add_subcommand("convert", "Copy a bag into another storage (MCAP <-> sqlite3), optionally only some topics");
  static std::string input, output, storage = "mcap", compression;
  static std::vector<std::string> topics;
  static int schema = 4;
  cmd->add_option("input", input, "The bag to read (folder or file)")->required();
  cmd->add_option("-o,--output", output, "The new bag folder (must not exist)")->required();
  cmd->add_option("-s,--storage", storage, "Storage of the output")->check(CLI::IsMember({"mcap", "sqlite3"}))->capture_default_str();
  cmd->add_option("--compression", compression, "MCAP chunk compression")->check(CLI::IsMember({"", "lz4", "zstd"}));
  cmd->add_option("--sqlite-schema", schema, "sqlite3 schema: 4 (Iron+) or 3 (Humble)")->check(CLI::IsMember({3, 4}))->capture_default_str();
  cmd->add_option("--topics", topics, "Only these topics (default: all)");
  cmd->callback([] {
    afford::cli::guarded([] {
      BagReader reader(input);
      StorageOptions options;
      options.storage_id = storage;
      options.compression = compression;
      options.sqlite_schema_version = schema;
      options.ros_distro = reader.metadata().ros_distro;
      BagWriter writer(output, options);
      auto wanted = [](const std::string& t) { return topics.empty() || std::find(topics.begin(), topics.end(), t) != topics.end(); };
      for (const auto& t : reader.topics()) {
        if (!wanted(t.name)) continue;
        MessageDefinition d{t.type, "unknown", ""};
        for (const auto& def : reader.definitions())
          if (def.topic_type == t.type) d = def;
        writer.create_topic(t, d);
      }
      BagMessage m;
      std::uint64_t copied = 0;
      while (reader.read_next(m))
        if (wanted(m.topic)) writer.write(m), ++copied;
      writer.close();
      warn_all(reader.problems(), "damaged (not copied)");
      std::cout << "converted " << copied << " messages into " << output << " (" << storage << ")\n";
    });
  });
}

void add_bag(CLI::App& root) {
  auto* bag = root.add_subcommand("bag", "Bags compatible with rosbag2 (MCAP and sqlite3): record, play, info, reindex, convert");
  bag->require_subcommand(1);
  afford::cli::add_bag_record_play(*bag);
  add_info(*bag);
  add_reindex(*bag);
  add_convert(*bag);
}

AFFORD_REGISTER_VERB("bag", add_bag);

}  // namespace bag_verb
