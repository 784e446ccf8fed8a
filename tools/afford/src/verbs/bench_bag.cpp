// `afford bench bag`: recording an RGB-D camera rig and the pipeline's topics through real
// participants (afford_bag_transport/bench.hpp): messages lost, the recorder's CPU per MB, the
// bag writer against cp on the same disk, playback at the maximum rate.
#include <iostream>

#include <afford_bag_transport/bench.hpp>

#include "verb_registry.hpp"
#include "verbs/bench.hpp"

namespace bench_bag_verb {

using afford::cli::ExitError;

void add_bench_bag(CLI::App& root) {
  auto* cmd = afford::cli::bench_command(root)->add_subcommand(
      "bag",
      "Record RGB-D cameras (640x480 color + depth + camera_info, 30 Hz) and the pipeline's small topics "
      "from another process: messages lost (goal 0), recorder CPU s per MB, bag writer MB/s against cp "
      "of the same bytes, playback at the maximum rate in MB/s");
  static afford::bag_transport::bench::Options o;
  static std::string work_dir;
  cmd->add_option("--cameras", o.cameras, "RGB-D cameras (2: four image topics)")->check(CLI::Range(1, 8))->capture_default_str();
  cmd->add_option("--seconds", o.seconds, "Seconds of recording")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--hz", o.hz, "Frames per second of every topic")->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("-s,--storage", o.storage, "Storage")->check(CLI::IsMember({"mcap", "sqlite3"}))->capture_default_str();
  cmd->add_option("--work-dir", work_dir, "Where the bags are written (default: a temporary folder); the disk cp is timed on");
  cmd->add_flag("--keep", o.keep, "Keep the bags");
  cmd->add_option("--rounds", o.rounds, "The write measurements take turns this many times (medians)")
      ->check(CLI::PositiveNumber)->capture_default_str();
  cmd->add_option("--domain", o.domain_id, "DDS domain (default: $ROS_DOMAIN_ID)");
  cmd->callback([] {
    o.work_dir = work_dir;
    try {
      afford::bag_transport::bench::run(o, std::cout);
    } catch (const std::exception& e) {
      throw ExitError{1, std::string("bench bag: ") + e.what()};
    }
  });
}

AFFORD_REGISTER_VERB("bench bag", add_bench_bag);

}  // namespace bench_bag_verb
