#include "afford_bag_transport/player.hpp"

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <optional>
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
  std::set<std::string> clock_topics;
  std::int64_t earliest = 0;           // the bag's starting_time, or its first message if earlier
  std::int64_t start = 0;              // earliest + start offset: where each pass begins
  std::int64_t play_until = -1;        // last bag time played (-1: to the end)

  mutable std::mutex mutex;
  std::condition_variable wake;
  // The clock (rosbag2's TimeControllerClock): bag time `bag_ref` at steady time `steady_ref`,
  // advancing `rate` times as fast; frozen while paused; rate 0: bag time is the last message's.
  std::int64_t bag_ref = 0;
  Clock::time_point steady_ref = Clock::now();
  double rate = 1.0;
  bool paused = false, stopped = false;
  // Requests of other threads, served by the play() thread in this order.
  std::optional<std::int64_t> seek_to;
  bool step_pending = false, step_result = false;
  std::mutex step_callers;             // one play_next() at a time
  PlayStats stats;

  Impl(introspection::Session& s, const std::filesystem::path& bag, PlayOptions o)
      : session(s), options(std::move(o)), reader(bag), rate(std::max(options.rate, 0.0)), paused(options.start_paused) {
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
    earliest = reader.metadata().starting_time;
    bag::BagMessage m;
    while (reader.read_next(m)) {
      largest[m.topic] = std::max(largest[m.topic], m.data.size());
      earliest = std::min(earliest, m.recv_timestamp);
    }
    reader.rewind();
    for (const auto& t : reader.topics()) {
      if (!selected(t.name)) continue;
      const auto remapped = options.remap.count(t.name) ? options.remap.at(t.name) : t.name;
      const auto q = options.qos_overrides.count(t.name) ? options.qos_overrides.at(t.name) : qos_for(t);
      const auto size = static_cast<std::uint32_t>(std::max<std::size_t>(largest[t.name] + 64, 64 * 1024));
      writers[t.name] = std::make_unique<introspection::RawWriter>(session, remapped, t.type, q, size);
    }
    clock_topics.insert(options.clock_topics.begin(), options.clock_topics.end());
    if (options.clock_hz > 0 || options.clock_topics_all || !clock_topics.empty())
      clock = std::make_unique<introspection::RawWriter>(session, "/clock", "rosgraph_msgs/msg/Clock",
                                                         runtime::QoS(1).reliable());
    // rosbag2 ignores a negative start offset; the duration counts from the offset start, and 0
    // plays nothing (rosbag2's configure_play_until_timestamp). A metadata.yaml whose
    // starting_time is later than the first message (rosbag2's own wbag fixtures) would make
    // rosbag2 skip the messages before it; here playback starts at the first message.
    start = earliest + std::max<std::int64_t>(options.start_offset_ns, 0);
    if (options.playback_duration_ns >= 0) play_until = options.playback_duration_ns == 0 ? 0 : start + options.playback_duration_ns;
    bag_ref = start;
  }

  // Bag time now; the caller holds `mutex`.
  std::int64_t now_locked() const {
    if (paused || rate <= 0) return bag_ref;
    return bag_ref + static_cast<std::int64_t>(static_cast<double>(std::chrono::duration_cast<std::chrono::nanoseconds>(Clock::now() - steady_ref).count()) * rate);
  }
  void jump_locked(std::int64_t t) {
    bag_ref = t;
    steady_ref = Clock::now();
  }

  void wait_for_subscribers() {
    const auto until = Clock::now() + options.wait_for_subscribers;
    for (const auto& [name, w] : writers)
      while (w->subscription_count() == 0 && Clock::now() < until && !stopped) std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }

  void publish_clock(std::int64_t t) {
    auto msg = clock_message(t);
    clock->write(msg);
  }

  // Publishes `m` (with /clock first when its topic triggers one); counts it.
  void publish(bag::BagMessage& m, introspection::RawWriter& w) {
    if (clock && (options.clock_topics_all || clock_topics.count(m.topic))) publish_clock(m.recv_timestamp);
    const bool ok = w.write(m.data);
    std::lock_guard<std::mutex> lock(mutex);
    if (ok) {
      ++stats.published;
      ++stats.per_topic[m.topic];
    } else {
      ++stats.refused;
    }
  }

  // The next message to play from the reader (of a played topic, not past play_until); false at the end.
  bool next(bag::BagMessage& m, introspection::RawWriter*& w) {
    while (reader.read_next(m)) {
      if (play_until >= 0 && (play_until == 0 || m.recv_timestamp > play_until)) return false;
      const auto it = writers.find(m.topic);
      if (it == writers.end()) continue;
      w = it->second.get();
      return true;
    }
    return false;
  }

  // Rewinds and reads up to the first message at or after `t` into `m`.
  bool position(std::int64_t t, bag::BagMessage& m, introspection::RawWriter*& w) {
    reader.rewind();
    while (next(m, w))
      if (m.recv_timestamp >= t) return true;
    return false;
  }

  // One pass over the bag, from `start`. False when stopped.
  bool play_pass() {
    bag::BagMessage m;
    introspection::RawWriter* w = nullptr;
    bool have = position(start, m, w);
    {
      std::lock_guard<std::mutex> lock(mutex);
      jump_locked(start);
    }
    std::unique_lock<std::mutex> lock(mutex);
    while (!stopped) {
      if (seek_to) {
        const std::int64_t t = std::max(*seek_to, earliest);
        seek_to.reset();
        lock.unlock();
        have = position(t, m, w);
        lock.lock();
        jump_locked(t);
        continue;
      }
      if (step_pending) {
        if (!paused || !have) {
          step_pending = false;
          step_result = false;
          wake.notify_all();
          if (!have) break;
          continue;
        }
        lock.unlock();
        publish(m, *w);
        const std::int64_t t = m.recv_timestamp;
        have = next(m, w);
        lock.lock();
        jump_locked(t);
        step_pending = false;
        step_result = true;
        wake.notify_all();
        continue;
      }
      if (!have) break;
      if (paused) {
        wake.wait(lock);
        continue;
      }
      if (rate > 0) {
        const auto due = steady_ref + std::chrono::duration_cast<Clock::duration>(
                                          std::chrono::duration<double, std::nano>(static_cast<double>(m.recv_timestamp - bag_ref) / rate));
        if (Clock::now() < due) {
          wake.wait_until(lock, due);
          continue;  // a request may have come, or the rate changed
        }
      }
      lock.unlock();
      publish(m, *w);
      const std::int64_t t = m.recv_timestamp;
      have = next(m, w);
      lock.lock();
      if (rate <= 0) jump_locked(t);
    }
    return !stopped;
  }

  void run_clock() {
    const auto period = std::chrono::duration<double>(1.0 / options.clock_hz);
    while (true) {
      std::int64_t t;
      {
        std::unique_lock<std::mutex> lock(mutex);
        if (wake.wait_for(lock, period, [&] { return stopped; })) return;
        t = now_locked();
      }
      publish_clock(t);
    }
  }

  // One budget for all writers: a reader that stays behind on one topic does not multiply it.
  void wait_for_all_acked() {
    if (options.wait_for_all_acked.count() < 0) return;
    const auto forever = options.wait_for_all_acked.count() == 0;
    const auto until = Clock::now() + options.wait_for_all_acked;
    for (const auto& [name, w] : writers) {
      const auto left = forever ? std::chrono::nanoseconds(std::chrono::hours(24 * 365))
                                : std::max(std::chrono::nanoseconds(0), std::chrono::duration_cast<std::chrono::nanoseconds>(until - Clock::now()));
      if (!w->wait_for_all_acked(left)) {
        std::lock_guard<std::mutex> lock(mutex);
        stats.unacknowledged.push_back(name);
      }
    }
  }
};

Player::Player(introspection::Session& session, const std::filesystem::path& bag, PlayOptions options)
    : impl_(std::make_unique<Impl>(session, bag, std::move(options))) {}

Player::~Player() { stop(); }

PlayStats Player::play() {
  Impl& p = *impl_;
  p.wait_for_subscribers();
  std::thread clock_thread;
  if (p.clock && p.options.clock_hz > 0) clock_thread = std::thread([&p] { p.run_clock(); });
  int loops = 0;
  do {
    const bool more = p.play_pass();
    ++loops;
    if (!more) break;
  } while (p.options.loop);
  bool interrupted = false;   // stop() ends the play without waiting for the readers
  {
    std::lock_guard<std::mutex> lock(p.mutex);
    interrupted = p.stopped;
    p.stopped = true;
    p.stats.loops = loops;
  }
  p.wake.notify_all();
  if (clock_thread.joinable()) clock_thread.join();
  if (!interrupted) p.wait_for_all_acked();
  std::lock_guard<std::mutex> lock(p.mutex);
  return p.stats;
}

void Player::pause() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->paused) return;
  impl_->bag_ref = impl_->now_locked();
  impl_->paused = true;
}

void Player::resume() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (!impl_->paused) return;
    impl_->paused = false;
    impl_->steady_ref = Clock::now();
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
  Impl& p = *impl_;
  std::lock_guard<std::mutex> one_at_a_time(p.step_callers);
  std::unique_lock<std::mutex> lock(p.mutex);
  if (!p.paused || p.stopped) return false;
  p.step_pending = true;
  p.wake.notify_all();
  // Served by play() (which may not have started yet, as rosbag2's play_next waits for it).
  p.wake.wait(lock, [&] { return !p.step_pending || p.stopped; });
  if (p.step_pending) {
    p.step_pending = false;
    return false;
  }
  return p.step_result;
}

std::size_t Player::burst(std::size_t n) {
  std::size_t played = 0;
  while (played < n && play_next()) ++played;
  return played;
}

bool Player::set_rate(double rate) {
  if (!(rate > 0)) return false;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->jump_locked(impl_->now_locked());
    impl_->rate = rate;
  }
  impl_->wake.notify_all();
  return true;
}

double Player::get_rate() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->rate;
}

void Player::seek(std::int64_t bag_time_ns) {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->seek_to = bag_time_ns;
  }
  impl_->wake.notify_all();
}

std::int64_t Player::now() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->now_locked();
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
