// `afford bag record` and `afford bag play`: the DDS side of `ros2 bag`, over
// afford_bag_transport. Both stop cleanly on Ctrl-C / SIGTERM (the bag is closed, metadata.yaml
// written); play takes keyboard controls on a terminal (space: pause / resume, s: step) and
// serves rosbag2's /rosbag2_player/* services; record in snapshot mode serves
// /rosbag2_recorder/snapshot.
#include <poll.h>
#include <signal.h>
#include <termios.h>
#include <unistd.h>

#include <atomic>
#include <ctime>
#include <iostream>
#include <thread>

#include "afford_bag_transport/control_services.hpp"
#include "afford_bag_transport/player.hpp"
#include "afford_bag_transport/recorder.hpp"
#include "bag_verbs.hpp"
#include "guarded.hpp"

namespace afford::cli {

namespace bag_record_play_verb {

std::atomic<bool> g_stop{false};
extern "C" void on_stop(int) { g_stop.store(true); }

void stop_on_signals() {
  g_stop = false;
  struct sigaction sa {};
  sa.sa_handler = on_stop;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string default_bag_name() {
  const std::time_t now = std::time(nullptr);
  std::tm local{};
  localtime_r(&now, &local);
  char buf[64];
  std::strftime(buf, sizeof buf, "rosbag2_%Y_%m_%d-%H_%M_%S", &local);
  return buf;
}

// rosbag2's storage presets (ros2 bag record --storage-preset-profile).
void apply_preset(const std::string& preset, bag::StorageOptions& s) {
  if (preset == "zstd_fast") s.compression = "zstd", s.compression_level = 1;
  else if (preset == "zstd_small") s.compression = "zstd", s.compression_level = 19, s.chunk_size = 4 * 1024 * 1024;
  else if (preset == "lz4") s.compression = "lz4";
  else if (preset == "resilient") s.resilient = true;
  else if (preset == "none") s.resilient = false;
}

// Space toggles pause, 's' steps; only when stdin is a terminal. Restores the terminal on exit.
struct KeyboardControls {
  bool active = isatty(STDIN_FILENO);
  termios saved{};
  KeyboardControls() {
    if (!active) return;
    tcgetattr(STDIN_FILENO, &saved);
    termios raw = saved;
    raw.c_lflag &= ~static_cast<tcflag_t>(ICANON | ECHO);
    tcsetattr(STDIN_FILENO, TCSANOW, &raw);
    std::cerr << "[play] keys: space = pause / resume, s = play next message while paused\n";
  }
  ~KeyboardControls() {
    if (active) tcsetattr(STDIN_FILENO, TCSANOW, &saved);
  }
  void poll_once(bag_transport::Player& player) const {
    if (!active) return;
    pollfd fd{STDIN_FILENO, POLLIN, 0};
    if (poll(&fd, 1, 50) <= 0) return;
    char c = 0;
    if (read(STDIN_FILENO, &c, 1) != 1) return;
    if (c == ' ') {
      player.toggle_paused();
      std::cerr << (player.is_paused() ? "[play] paused\n" : "[play] resumed\n");
    } else if (c == 's') {
      player.play_next();
    }
  }
};

void add_record(CLI::App& bag) {
  auto* cmd = bag.add_subcommand("record", "Record live topics into a new bag (MCAP or sqlite3), as `ros2 bag record`; Ctrl-C stops");
  auto o = std::make_shared<bag_transport::RecordOptions>();
  auto output = std::make_shared<std::string>();
  auto preset = std::make_shared<std::string>("none");
  auto max_duration_s = std::make_shared<double>(0);
  auto polling_ms = std::make_shared<int>(100);
  cmd->add_option("topics", o->topics, "Topics to record (absolute names)");
  cmd->add_flag("-a,--all", o->all, "Record every topic (hidden ones only with --include-hidden-topics)");
  cmd->add_option("-e,--regex", o->regex, "Also record topics matching this regular expression");
  cmd->add_option("-x,--exclude-regex", o->exclude_regex, "Never record topics matching this regular expression");
  cmd->add_option("--exclude-topics", o->exclude_topics, "Never record these topics");
  cmd->add_flag("--include-hidden-topics", o->include_hidden, "Also record topics with a /_ part");
  cmd->add_option("-o,--output", *output, "The new bag folder (default rosbag2_<date>-<time>)");
  cmd->add_option("-s,--storage", o->storage.storage_id, "Storage")->check(CLI::IsMember({"mcap", "sqlite3"}))->capture_default_str();
  cmd->add_option("--storage-preset-profile", *preset, "none, zstd_fast, zstd_small, lz4 (MCAP chunk compression) or resilient (sqlite3 WAL)")
      ->check(CLI::IsMember({"none", "zstd_fast", "zstd_small", "lz4", "resilient"}))->capture_default_str();
  cmd->add_option("-b,--max-bag-size", o->split.max_bagfile_size, "Split the bag at this many bytes (0: never; at least 1024)");
  cmd->add_option("-d,--max-bag-duration", *max_duration_s, "Split the bag after this many seconds (0: never)");
  cmd->add_option("--polling-interval", *polling_ms, "Milliseconds between looks for new topics")->capture_default_str();
  cmd->add_flag("--snapshot-mode", o->snapshot_mode,
                "Keep messages in memory and write them only when /rosbag2_recorder/snapshot is called (rosbag2_interfaces/srv/Snapshot)");
  cmd->add_option("--max-cache-size", o->max_cache_size, "Snapshot mode: the most bytes of messages kept (0: no size bound)")->capture_default_str();
  cmd->add_option("--max-cache-duration", o->max_cache_duration, "Snapshot mode: the most seconds of messages kept (0: no time bound)")->capture_default_str();
  cmd->callback([o, output, preset, max_duration_s, polling_ms] {
    guarded([&] {
      o->uri = output->empty() ? default_bag_name() : *output;
      apply_preset(*preset, o->storage);
      o->split.max_bagfile_duration = static_cast<std::int64_t>(*max_duration_s * 1e9);
      o->discovery_interval = std::chrono::milliseconds(*polling_ms);
      auto session = introspection::open_session(std::chrono::milliseconds(0));
      bag_transport::Recorder recorder(session, *o);
      stop_on_signals();
      recorder.start();
      const bag_transport::RecorderServices services(session.ctx, recorder);
      std::cerr << "[record] recording into " << o->uri.string()
                << (o->snapshot_mode ? " in snapshot mode (call " + services.node_name() + "/snapshot to write)" : std::string())
                << "; Ctrl-C to stop\n";
      auto last_report = std::chrono::steady_clock::now();
      bool write_failed = false;
      while (!g_stop && session.ctx->ok() && !(write_failed = recorder.stats().write_failed)) {
        std::this_thread::sleep_for(std::chrono::milliseconds(50));
        if (std::chrono::steady_clock::now() - last_report > std::chrono::seconds(5)) {
          const auto s = recorder.stats();
          std::cerr << "[record] " << s.messages << " messages, " << s.bytes / (1024 * 1024) << " MiB on "
                    << recorder.recorded_topics().size() << " topics"
                    << (o->snapshot_mode ? ", " + std::to_string(s.cached) + " cached" : std::string()) << "\n";
          last_report = std::chrono::steady_clock::now();
        }
      }
      // A failed write (a full disk, an unwritable folder) ends the recording with status 1 and
      // the reason; what reached the disk stays (`afford bag info` reads it, or says to reindex).
      std::string close_error;
      try {
        recorder.stop();
      } catch (const std::exception& e) {
        close_error = e.what();
      }
      const auto s = recorder.stats();
      if (write_failed || !close_error.empty()) {
        const std::string why = write_failed ? s.problems.back() : "closing the bag failed: " + close_error;
        throw ExitError{1, "bag record: " + o->uri.string() + ": " + why + " (" + std::to_string(s.messages) +
                               " messages recorded before; those in whole chunks are on disk" +
                               (close_error.empty() || !write_failed ? "" : "; closing failed too: " + close_error) +
                               "; with room again, afford bag reindex rebuilds metadata.yaml from them)"};
      }
      for (const auto& p : s.problems) std::cerr << "[WARN] " << p << "\n";
      std::cout << "recorded " << s.messages << " messages into " << o->uri.string();
      if (o->snapshot_mode) std::cout << " in " << s.snapshots << " snapshots (" << s.cached << " cached messages not written)";
      std::cout << "\n";
    });
  });
}

void add_play(CLI::App& bag) {
  auto* cmd = bag.add_subcommand("play", "Publish a bag's messages at their recorded times, as `ros2 bag play`");
  auto path = std::make_shared<std::string>();
  auto o = std::make_shared<bag_transport::PlayOptions>();
  auto offset_s = std::make_shared<double>(0);
  auto remaps = std::make_shared<std::vector<std::string>>();
  auto overrides = std::make_shared<std::string>();
  auto wait_s = std::make_shared<double>(0);
  auto duration_s = std::make_shared<double>(-1);
  cmd->add_option("bag", *path, "A bag folder or one .mcap / .db3 file")->required();
  cmd->add_option("-r,--rate", o->rate, "Rate multiplier (0: as fast as it goes)")->capture_default_str();
  cmd->add_flag("-l,--loop", o->loop, "Play again from the start when done");
  cmd->add_option("--start-offset", *offset_s, "Start this many seconds into the bag");
  cmd->add_option("--topics", o->topics, "Only these topics");
  cmd->add_option("-m,--remap", *remaps, "Publish a topic under another name: /from:=/to");
  cmd->add_option("--clock", o->clock_hz, "Publish /clock (rosgraph_msgs/msg/Clock) at this rate in Hz");
  cmd->add_option("--clock-topics", o->clock_topics, "Publish /clock just before each message of these topics");
  cmd->add_flag("--clock-topics-all", o->clock_topics_all, "Publish /clock just before each message");
  cmd->add_option("--playback-duration", *duration_s,
                  "Stop at this many seconds of bag time after the start (negative: play to the end)")->capture_default_str();
  cmd->add_option("--qos-profile-overrides-path", *overrides, "YAML: topic -> {history, depth, reliability, durability}");
  cmd->add_flag("-p,--start-paused", o->start_paused, "Start paused (space resumes, s steps)");
  cmd->add_option("--wait-for-subscribers", *wait_s, "Seconds to wait for a subscriber of each topic before playing");
  auto acked_ms = std::make_shared<int>(static_cast<int>(o->wait_for_all_acked.count()));
  cmd->add_option("--wait-for-all-acked", *acked_ms,
                  "Milliseconds to wait after the last message until every reliable reader has acknowledged all "
                  "(0: as long as it takes; negative: do not wait, as rosbag2's default)")
      ->capture_default_str();
  cmd->callback([path, o, offset_s, remaps, overrides, wait_s, duration_s, acked_ms] {
    guarded([&] {
      o->playback_duration_ns = *duration_s < 0 ? -1 : static_cast<std::int64_t>(*duration_s * 1e9);
      o->start_offset_ns = static_cast<std::int64_t>(*offset_s * 1e9);
      o->wait_for_subscribers = std::chrono::milliseconds(static_cast<int>(*wait_s * 1000));
      o->wait_for_all_acked = std::chrono::milliseconds(*acked_ms);
      for (const auto& r : *remaps) {
        const auto at = r.find(":=");
        if (at == std::string::npos || at == 0 || at + 2 == r.size())
          throw ExitError{2, "--remap '" + r + "': expected /from:=/to"};
        o->remap[r.substr(0, at)] = r.substr(at + 2);
      }
      if (!overrides->empty()) o->qos_overrides = bag_transport::read_qos_overrides(*overrides);
      auto session = introspection::open_session(std::chrono::milliseconds(0));
      bag_transport::Player player(session, *path, *o);
      for (const auto& p : player.problems()) std::cerr << "[WARN] damaged: " << p << "\n";
      const bag_transport::PlayerServices services(session.ctx, player);
      stop_on_signals();
      bag_transport::PlayStats stats;
      std::thread playing([&] { stats = player.play(); g_stop = true; });
      {
        const KeyboardControls keys;
        while (!g_stop) {
          keys.poll_once(player);
          if (!keys.active) std::this_thread::sleep_for(std::chrono::milliseconds(50));
        }
      }
      player.stop();
      playing.join();
      std::cout << "played " << stats.published << " messages" << (stats.refused ? ", " + std::to_string(stats.refused) + " refused" : "")
                << "\n";
      for (const auto& t : stats.unacknowledged)
        std::cerr << "[WARN] " << t << ": not every reader acknowledged what was played within --wait-for-all-acked "
                  << *acked_ms << " ms (a reader slower than the player may lose the end)\n";
    });
  });
}

}  // namespace bag_record_play_verb

void add_bag_record_play(CLI::App& bag) {
  using namespace bag_record_play_verb;
  add_record(bag);
  add_play(bag);
}

}  // namespace afford::cli
