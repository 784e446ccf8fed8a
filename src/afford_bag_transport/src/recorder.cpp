#include "afford_bag_transport/recorder.hpp"

#include <sys/resource.h>
#include <sys/syscall.h>
#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <mutex>
#include <optional>
#include <regex>
#include <set>
#include <stdexcept>
#include <thread>

#include "afford_bag/qos_profiles.hpp"
#include "afford_bag/snapshot_cache.hpp"
#include "afford_introspection/raw_endpoints.hpp"

namespace afford::bag_transport {

namespace {

constexpr int kWriterNiceness = 5;

bool hidden(const std::string& topic) { return topic.find("/_") != std::string::npos; }

// What the publishers of a topic offer, in rosbag2's stored form, and the QoS to request:
// reliable / transient-local only when every publisher offers it (else nothing would match).
struct Offers {
  std::vector<bag::QosProfile> stored;
  runtime::QoS request;
};

Offers offers_of(const introspection::TopicSummary& t) {
  Offers o;
  bool all_reliable = true, all_transient = true;
  int writers = 0;
  for (const auto& e : t.endpoints) {
    if (!e.is_writer) continue;
    ++writers;
    bag::QosProfile q;
    q.reliability = e.reliability == runtime::Reliability::BestEffort ? "best_effort" : "reliable";
    q.durability = e.durability == runtime::Durability::TransientLocal ? "transient_local" : "volatile";
    all_reliable = all_reliable && q.reliability == "reliable";
    all_transient = all_transient && q.durability == "transient_local";
    o.stored.push_back(q);
  }
  // Keep everything a reliable publisher sends: the recorder's history never drops (KEEP_ALL).
  o.request.keep_all();
  if (writers > 0 && all_reliable) o.request.reliable(); else o.request.best_effort();
  if (writers > 0 && all_transient) o.request.transient_local(); else o.request.durability_volatile();
  return o;
}

}  // namespace

struct Recorder::Impl {
  introspection::Session& session;
  RecordOptions options;
  std::optional<std::regex> include, exclude;
  bag::BagWriter writer;

  mutable std::mutex mutex;             // guards queue, stats, readers' map
  std::mutex write_mutex;               // guards writer: topics are created while messages are written
  std::condition_variable wake;
  std::condition_variable snapshot_written;
  std::vector<bag::BagMessage> queue;
  RecordStats stats;
  std::map<std::string, std::unique_ptr<introspection::RawReader>> readers;
  std::set<std::string> refused;        // topics tried and failed (not retried)
  bool running = false, stopping = false, readers_gone = false, closed = false;
  bool write_failed = false;
  std::optional<bag::SnapshotCache> cache;   // snapshot mode; only the writing thread touches it
  std::uint64_t snapshots_requested = 0;     // take_snapshot() calls; the writing thread serves them
  std::uint64_t served = 0;                  // ... up to this one
  std::thread discovery, writing;

  Impl(introspection::Session& s, RecordOptions o)
      : session(s), options(std::move(o)), writer(options.uri, options.storage, options.split) {
    if (options.snapshot_mode)
      cache.emplace(options.max_cache_size, static_cast<std::int64_t>(options.max_cache_duration) * 1'000'000'000);
    if (!options.regex.empty()) include.emplace(options.regex);
    if (!options.exclude_regex.empty()) exclude.emplace(options.exclude_regex);
  }

  bool wanted(const std::string& topic) const {
    if (std::find(options.exclude_topics.begin(), options.exclude_topics.end(), topic) != options.exclude_topics.end())
      return false;
    if (exclude && std::regex_search(topic, *exclude)) return false;
    if (std::find(options.topics.begin(), options.topics.end(), topic) != options.topics.end()) return true;
    if (include && std::regex_search(topic, *include)) return !hidden(topic) || options.include_hidden;
    return options.all && (!hidden(topic) || options.include_hidden);
  }

  void subscribe_new_topics() {
    std::vector<introspection::TopicSummary> found;
    try {
      found = introspection::topics(session);
    } catch (const std::exception&) {
      return;  // the graph is being torn down
    }
    for (const auto& t : found) {
      {
        std::lock_guard<std::mutex> lock(mutex);
        if (readers.count(t.name) || refused.count(t.name) || !wanted(t.name) || t.types.empty()) continue;
      }
      if (t.types.size() > 1) {
        refuse(t.name, "offered with " + std::to_string(t.types.size()) + " different types; not recorded");
        continue;
      }
      const bool has_writer = std::any_of(t.endpoints.begin(), t.endpoints.end(), [](const auto& e) { return e.is_writer; });
      if (!has_writer) continue;  // subscribed once a publisher appears, so its QoS is known
      const std::string type = t.types.front();
      const Offers offers = offers_of(t);
      bag::TopicMetadata meta{t.name, type, "cdr", bag::format_qos_profiles(offers.stored), ""};
      bag::MessageDefinition def{type, "ros2msg", ""};
      try {
        def.text = introspection::ros2msg_definition(type);
      } catch (const std::exception&) {
        def.encoding = "unknown";  // recorded all the same, as rosbag2 does, without a definition
      }
      try {
        {
          std::lock_guard<std::mutex> lock(write_mutex);
          writer.create_topic(meta, def);
        }
        auto reader = std::make_unique<introspection::RawReader>(
            session, t.name, type, offers.request, [this, name = t.name](introspection::RawSample&& s) {
              bag::BagMessage m;
              m.topic = name;
              m.recv_timestamp = s.received_timestamp_ns;
              m.send_timestamp = s.source_timestamp_ns;
              m.data = std::move(s.cdr);
              {
                std::lock_guard<std::mutex> lock(mutex);
                queue.push_back(std::move(m));
                ++stats.received;
                stats.max_queue = std::max(stats.max_queue, queue.size());
              }
              wake.notify_one();
            });
        std::lock_guard<std::mutex> lock(mutex);
        readers[t.name] = std::move(reader);
      } catch (const std::exception& e) {
        refuse(t.name, e.what());
      }
    }
  }

  void refuse(const std::string& topic, const std::string& why) {
    std::lock_guard<std::mutex> lock(mutex);
    if (refused.insert(topic).second) stats.problems.push_back(topic + ": " + why);
  }

  void discover_loop() {
    std::unique_lock<std::mutex> lock(mutex);
    while (!stopping) {
      lock.unlock();
      subscribe_new_topics();
      lock.lock();
      wake.wait_for(lock, options.discovery_interval, [&] { return stopping; });
    }
  }

  // Writes `batch`, flushing when flush_interval has passed (or `flush_now`); counts what was written.
  void write(const std::vector<bag::BagMessage>& batch, std::chrono::steady_clock::time_point& last_flush, bool flush_now) {
    if (write_failed) return;
    try {
      {
        std::lock_guard<std::mutex> guard(write_mutex);
        for (const auto& m : batch) writer.write(m);
        if (flush_now || std::chrono::steady_clock::now() - last_flush >= options.flush_interval) {
          writer.flush();
          last_flush = std::chrono::steady_clock::now();
        }
      }
      std::lock_guard<std::mutex> lock(mutex);
      for (const auto& m : batch) {
        ++stats.messages;
        stats.bytes += m.data.size();
        ++stats.per_topic[m.topic];
      }
    } catch (const std::exception& e) {
      std::lock_guard<std::mutex> guard(mutex);
      write_failed = true;  // e.g. disk full: say so once, keep draining so DDS is never blocked
      stats.write_failed = true;
      stats.problems.push_back(std::string("writing stopped: ") + e.what());
    }
  }

  void write_loop() {
    // Below the DDS threads in the scheduler: when the CPU is short, reception (which must keep
    // up with the publishers' histories) wins over writing (which has the queue to catch up from).
    setpriority(PRIO_PROCESS, static_cast<id_t>(syscall(SYS_gettid)), getpriority(PRIO_PROCESS, 0) + kWriterNiceness);
    auto last_flush = std::chrono::steady_clock::now();
    std::uint64_t snapshots_served = 0, refused_by_cache = 0;
    std::unique_lock<std::mutex> lock(mutex);
    while (true) {
      wake.wait_for(lock, options.flush_interval,
                    [&] { return readers_gone || !queue.empty() || snapshots_requested > snapshots_served; });
      std::vector<bag::BagMessage> batch;
      batch.swap(queue);
      const bool done = readers_gone && batch.empty();
      const std::uint64_t requested = snapshots_requested;
      lock.unlock();
      // Receive times of different readers interleave: write each batch in time order.
      std::stable_sort(batch.begin(), batch.end(), [](const auto& a, const auto& b) { return a.recv_timestamp < b.recv_timestamp; });
      if (!cache) {
        write(batch, last_flush, false);
      } else {
        for (auto& m : batch)
          if (!cache->push(std::move(m))) ++refused_by_cache;
        if (requested > snapshots_served) {
          // Every request made until now is served by this one write (rosbag2 too writes the
          // buffer once however often it was asked in between).
          auto held = cache->take();
          write(std::vector<bag::BagMessage>(std::make_move_iterator(held.begin()), std::make_move_iterator(held.end())), last_flush, true);
        }
      }
      lock.lock();
      if (cache) {
        if (requested > snapshots_served && !write_failed) ++stats.snapshots;
        snapshots_served = requested;
        stats.evicted = cache->evicted() + refused_by_cache;
        stats.cached = cache->size();
        served = snapshots_served;
        snapshot_written.notify_all();
      }
      if (done) return;
    }
  }
};

Recorder::Recorder(introspection::Session& session, RecordOptions options) {
  if (options.topics.empty() && !options.all && options.regex.empty())
    throw std::invalid_argument("nothing to record: name topics, or give --all or --regex");
  if (options.snapshot_mode && options.max_cache_size == 0 && options.max_cache_duration == 0)
    throw std::invalid_argument("snapshot mode: --max-cache-size or --max-cache-duration must be greater than 0");
  try {
    impl_ = std::make_unique<Impl>(session, std::move(options));
  } catch (const std::regex_error& e) {
    throw std::invalid_argument(std::string("bad topic regex: ") + e.what());
  }
}

Recorder::~Recorder() {
  try {
    stop();
  } catch (...) {
  }
}

void Recorder::start() {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  if (impl_->running) return;
  impl_->running = true;
  impl_->discovery = std::thread([this] { impl_->discover_loop(); });
  impl_->writing = std::thread([this] { impl_->write_loop(); });
}

void Recorder::stop() {
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    if (impl_->closed) return;
    impl_->stopping = true;
  }
  impl_->wake.notify_all();
  if (impl_->discovery.joinable()) impl_->discovery.join();
  std::map<std::string, std::unique_ptr<introspection::RawReader>> readers;
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    readers.swap(impl_->readers);
  }
  readers.clear();  // no more samples after this
  {
    std::lock_guard<std::mutex> lock(impl_->mutex);
    impl_->readers_gone = true;
  }
  impl_->wake.notify_all();
  if (impl_->writing.joinable()) impl_->writing.join();
  // Closed even when closing fails, so that the destructor does not try (and throw) again.
  struct MarkClosed {
    Impl& r;
    ~MarkClosed() {
      {
        std::lock_guard<std::mutex> lock(r.mutex);
        r.closed = true;
      }
      r.snapshot_written.notify_all();
    }
  } mark{*impl_};
  impl_->writer.close();
}

bool Recorder::take_snapshot() {
  Impl& r = *impl_;
  std::unique_lock<std::mutex> lock(r.mutex);
  if (!r.cache || !r.running || r.stopping || r.write_failed) return false;
  const std::uint64_t ticket = ++r.snapshots_requested;
  r.wake.notify_all();
  r.snapshot_written.wait(lock, [&] { return r.served >= ticket || r.closed; });
  return r.served >= ticket && !r.write_failed;
}

bool Recorder::snapshot_mode() const { return impl_->options.snapshot_mode; }

RecordStats Recorder::stats() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  return impl_->stats;
}

std::vector<std::string> Recorder::recorded_topics() const {
  std::lock_guard<std::mutex> lock(impl_->mutex);
  std::vector<std::string> out;
  for (const auto& [name, reader] : impl_->readers) out.push_back(name);
  return out;
}

}  // namespace afford::bag_transport
