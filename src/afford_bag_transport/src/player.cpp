#include "afford_bag_transport/player.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

#include "afford_bag/bag_reader.hpp"
#include "afford_bag/qos_profiles.hpp"
#include "afford_introspection/raw_endpoints.hpp"

#include <yaml-cpp/yaml.h>

namespace afford::bag_transport {

namespace {

using Clock = std::chrono::steady_clock;

// rosbag2's publisher_qos_for_topic: the recorded offers when they agree, history reset to
// keep_last(10); the default QoS when they disagree or were not recorded.
runtime::QoS qos_for(const bag::TopicMetadata& t) {
  runtime::QoS q = runtime::QoS::default_profile();
  const auto offers = bag::parse_qos_profiles(t.offered_qos_profiles);
  if (offers.empty()) return q;
  const auto& first = offers.front();
  const bool agree = std::all_of(offers.begin(), offers.end(), [&](const bag::QosProfile& o) {
    return o.reliability == first.reliability && o.durability == first.durability;
  });
  if (!agree) return q;
  if (first.reliability == "best_effort") q.best_effort();
  if (first.durability == "transient_local") q.transient_local();
  return q;
}

// rosgraph_msgs/msg/Clock in CDR: encapsulation, builtin_interfaces/Time {int32 sec, uint32 nanosec}.
std::vector<std::uint8_t> clock_message(std::int64_t ns) {
  std::vector<std::uint8_t> out = {0x00, 0x01, 0x00, 0x00};
  const auto sec = static_cast<std::uint32_t>(static_cast<std::int32_t>(ns / 1'000'000'000));
  const auto nsec = static_cast<std::uint32_t>(ns % 1'000'000'000);
  for (const std::uint32_t v : {sec, nsec})
    for (int i = 0; i < 4; ++i) out.push_back(static_cast<std::uint8_t>(v >> (8 * i)));
  return out;
}

}  // namespace

std::map<std::string, runtime::QoS> read_qos_overrides(const std::filesystem::path& file) {
  YAML::Node root;
  try {
    root = YAML::LoadFile(file.string());
  } catch (const YAML::Exception& e) {
    throw std::runtime_error(file.string() + ": not a readable YAML file: " + e.what());
  }
  if (!root.IsMap()) throw std::runtime_error(file.string() + ": expected a map of topic name to QoS");
  std::map<std::string, runtime::QoS> out;
  for (const auto& entry : root) {
    const std::string topic = entry.first.as<std::string>();
    runtime::QoS q = runtime::QoS::default_profile();
    try {
      const YAML::Node n = entry.second;
      if (n["history"]) q.history = runtime::history_from_string(n["history"].as<std::string>());
      if (n["depth"]) q.depth = n["depth"].as<std::size_t>();
      if (n["reliability"]) q.reliability = runtime::reliability_from_string(n["reliability"].as<std::string>());
      if (n["durability"]) q.durability = runtime::durability_from_string(n["durability"].as<std::string>());
    } catch (const std::exception& e) {
      throw std::runtime_error(file.string() + ": topic " + topic + ": " + e.what());
    }
    out[topic] = q;
  }
  return out;
}

struct Player::Impl {
  introspection::Session& session;
  PlayOptions options;
  bag::BagReader reader;
  std::map<std::string, std::unique_ptr<introspection::RawWriter>> writers;  // by recorded name
  std::unique_ptr<introspection::RawWriter> clock;

  mutable std::mutex mutex;
  std::condition_variable wake;
  bool paused = false, stopped = false;
  int steps = 0;                       // play_next() requests not yet served
  Clock::duration paused_for{};        // time spent paused in this pass
  Clock::time_point paused_at{};
  std::int64_t bag_now = 0;            // bag time of the last published message (for /clock)

  Impl(introspection::Session& s, const std::filesystem::path& bag, PlayOptions o)
      : session(s), options(std::move(o)), reader(bag), paused(options.start_paused) {
    if (paused) paused_at = Clock::now();
    const auto selected = [&](const std::string& t) {
      return options.topics.empty() || std::find(options.topics.begin(), options.topics.end(), t) != options.topics.end();
    };
    std::set<std::string> formats;
    for (const auto& t : reader.topics())
      if (selected(t.name)) formats.insert(t.serialization_format);
    if (formats.size() > 1) throw std::runtime_error("topics with different serialization formats in one bag cannot be played");
    if (!formats.empty() && *formats.begin() != "cdr")
      throw std::runtime_error("serialization format \"" + *formats.begin() + "\": only cdr can be published");
    // The largest sample of each topic sizes its writer (one pass over the bag).
    std::map<std::string, std::size_t> largest;
    bag::BagMessage m;
    while (reader.read_next(m)) largest[m.topic] = std::max(largest[m.topic], m.data.size());
    reader.rewind();
    for (const auto& t : reader.topics()) {
      if (!selected(t.name)) continue;
      const auto remapped = options.remap.count(t.name) ? options.remap.at(t.name) : t.name;
      const auto q = options.qos_overrides.count(t.name) ? options.qos_overrides.at(t.name) : qos_for(t);
      const auto size = static_cast<std::uint32_t>(std::max<std::size_t>(largest[t.name] + 64, 64 * 1024));
      writers[t.name] = std::make_unique<introspection::RawWriter>(session, remapped, t.type, q, size);
    }
    if (options.clock_hz > 0)
      clock = std::make_unique<introspection::RawWriter>(session, "/clock", "rosgraph_msgs/msg/Clock",
                                                         runtime::QoS(1).reliable());
  }

  void wait_for_subscribers() {
    const auto until = Clock::now() + options.wait_for_subscribers;
    for (const auto& [name, w] : writers)
      while (w->subscription_count() == 0 && Clock::now() < until && !stopped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  // Waits until `due` (shifted by pauses) or a step; false when stopped.
  bool wait_until(Clock::time_point due) {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stopped) {
      if (paused) {
        if (steps > 0) {
          --steps;
          return true;
        }
        wake.wait(lock);
        continue;
      }
      const auto shifted = due + paused_for;
      if (options.rate <= 0 || Clock::now() >= shifted) return true;
      wake.wait_until(lock, shifted);
    }
    return false;
  }

  void run_clock() {
    const auto period = std::chrono::duration<double>(1.0 / options.clock_hz);
    while (true) {
      std::int64_t now;
      {
        std::unique_lock<std::mutex> lock(mutex);
        if (wake.wait_for(lock, period, [&] { return stopped; })) return;
        now = bag_now;
      }
      auto msg = clock_message(now);
      clock->write(msg);
    }
  }
};

Player::Player(introspection::Session& session, const std::filesystem::path& bag, PlayOptions options)
    : impl_(std::make_unique<Impl>(session, bag, std::move(options))) {}

Player::~Player() { stop(); }

PlayStats Player::play() {
  Impl& p = *impl_;
  PlayStats stats;
  p.wait_for_subscribers();
  std::thread clock_thread;
  if (p.clock) clock_thread = std::thread([&p] { p.run_clock(); });
  const std::int64_t start = p.reader.metadata().starting_time + p.options.start_offset_ns;
  do {
    const auto base = Clock::now();
    {
      std::lock_guard<std::mutex> lock(p.mutex);
      p.paused_for = {};
      if (p.paused) p.paused_at = base;
    }
    bag::BagMessage m;
    while (p.reader.read_next(m)) {
      const auto w = p.writers.find(m.topic);
      if (w == p.writers.end() || m.recv_timestamp < start) continue;
      const auto offset = std::chrono::nanoseconds(static_cast<std::int64_t>((m.recv_timestamp - start) / std::max(p.options.rate, 1e-9)));
      if (!p.wait_until(base + std::chrono::duration_cast<Clock::duration>(offset))) break;
      if (w->second->write(m.data)) {
        ++stats.published;
        ++stats.per_topic[m.topic];
      } else {
        ++stats.refused;
      }
      std::lock_guard<std::mutex> lock(p.mutex);
      p.bag_now = m.recv_timestamp;
    }
    ++stats.loops;
    p.reader.rewind();
  } while (p.options.loop && !p.stopped);
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    p.stopped = true;
  }
  p.wake.notify_all();
  if (clock_thread.joinable()) clock_thread.join();
  return stats;
}

void Player::pause() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->paused) return;
  impl_->paused = true;
  impl_->paused_at = Clock::now();
}

void Player::resume() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (!impl_->paused) return;
    impl_->paused = false;
    impl_->paused_for += Clock::now() - impl_->paused_at;
  }
  impl_->wake.notify_all();
}

void Player::toggle_paused() {
  if (is_paused()) resume(); else pause();
}

bool Player::is_paused() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->paused;
}

bool Player::play_next() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (!impl_->paused || impl_->stopped) return false;
    ++impl_->steps;
  }
  impl_->wake.notify_all();
  return true;
}

void Player::stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->stopped = true;
  }
  impl_->wake.notify_all();
}

std::vector<std::string> Player::problems() const { return impl_->reader.problems(); }

}  // namespace afford::bag_transport
