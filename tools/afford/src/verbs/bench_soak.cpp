// `afford bench soak`: hours-long health of the runtime under a robot's sensor load. N publisher
// processes (default 4) each send a 640x480 RGB-D pair (rgb8 image + 16UC1 depth, sensor_msgs/
// Image) at 30 Hz, RELIABLE, to a container that relays them (afford_composition::ImageRelay,
// brought up by a lifecycle manager), and this process counts what comes out, per minute:
// messages received and lost (sequence gaps: every publisher numbers its frames in frame_id),
// latency p50 / p99 (header.stamp, the publisher's system clock, to arrival here: one machine),
// and the container's RSS (sampled every second: the minute's median and peak) and open file
// descriptors (/proc). It ends with the growth of the median RSS from minute 1 to the last
// minute (goal: <= 1 %; the peaks and the minutes' last samples beside it), the fds' growth, and
// the losses (goal: 0).
// Not in CI: it runs for --minutes (default 30). Ctrl-C ends it early with the table so far.
//
// The publishers are this same program (`afford bench soak --publish-as K`, started by the
// launch as plain processes), so nothing but `afford` and the relay component is needed.
#include <sensor_msgs/msg/Image.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <mutex>
#include <thread>

#include "afford_launch/launcher.hpp"
#include "afford_runtime/node.hpp"
#include "verb_registry.hpp"
#include "verbs/bench.hpp"
#include "verbs/proc_status.hpp"

namespace afford::cli {
namespace bench_soak_verb {

namespace fs = std::filesystem;
namespace rt = afford::runtime;
using sensor_msgs::msg::Image;
using Clock = std::chrono::steady_clock;

struct Options {
  double minutes = 30;
  int publishers = 4;
  double rate = 30;
  int width = 640, height = 480;
  int depth = 10;
  int domain = -1;
  int publish_as = -1;  // internal: run as publisher K
};

constexpr const char* kNamespace = "/soak";

std::atomic<bool> g_stop{false};
void on_signal(int) { g_stop = true; }

std::string topic(const char* kind, int k) { return std::string(kind) + "_" + std::to_string(k); }

int64_t now_ns() {
  return std::chrono::duration_cast<std::chrono::nanoseconds>(
             std::chrono::system_clock::now().time_since_epoch()).count();
}

Image make_image(const Options& o, bool rgb, int k) {
  Image m;
  m.height(static_cast<uint32_t>(o.height));
  m.width(static_cast<uint32_t>(o.width));
  m.encoding(rgb ? "rgb8" : "16UC1");
  m.step(static_cast<uint32_t>(o.width * (rgb ? 3 : 2)));
  std::vector<uint8_t> data(static_cast<std::size_t>(m.step()) * m.height());
  for (std::size_t i = 0; i < data.size(); ++i) data[i] = static_cast<uint8_t>((i * 31 + k) & 0xff);
  m.data(std::move(data));
  return m;
}

// One publisher process: an RGB-D pair every 1/rate s, numbered, stamped, until SIGINT.
void publish(const Options& o) {
  rt::Context::Options co;
  co.domain_id = o.domain;
  co.install_signal_handlers = true;
  auto ctx = rt::Context::create(co);
  rt::NodeOptions no;
  no.name_space = kNamespace;
  no.start_parameter_services = false;
  auto node = std::make_shared<rt::Node>(ctx, "soak_publisher_" + std::to_string(o.publish_as), no);
  const auto qos = rt::QoS(static_cast<size_t>(o.depth)).reliable();
  auto rgb_pub = node->create_publisher<Image>(topic("rgb", o.publish_as), qos);
  auto depth_pub = node->create_publisher<Image>(topic("depth", o.publish_as), qos);
  Image rgb = make_image(o, true, o.publish_as), depth = make_image(o, false, o.publish_as);
  const auto period = std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(1.0 / o.rate));
  auto next = Clock::now();
  for (uint64_t seq = 0; ctx->ok(); ++seq) {
    const int64_t t = now_ns();
    for (Image* m : {&rgb, &depth}) {
      m->header().stamp().sec(static_cast<int32_t>(t / 1000000000));
      m->header().stamp().nanosec(static_cast<uint32_t>(t % 1000000000));
      m->header().frame_id(std::to_string(seq));
    }
    rgb_pub->publish(rgb);
    depth_pub->publish(depth);
    next += period;
    std::this_thread::sleep_until(next);
  }
}

// What one minute (or the last part of one) saw.
struct Minute {
  uint64_t received = 0, lost = 0, reordered = 0;
  std::vector<double> latency_ms;
  double rss_mb = -1;  // the minute's last sample
  double rss_median_mb = -1, rss_peak_mb = -1;
  double anon_mb = -1, shmem_mb = -1;  // RssAnon, RssShmem at the minute's end
  long fds = -1;
  double seconds = 0, load = -1;  // its length (the last may be short); the 1-min load average
};

// The machine's 1-minute load average: losses and latency tails follow it on a shared machine.
double load_average() {
  std::ifstream in("/proc/loadavg");
  double l = -1;
  in >> l;
  return l;
}

double percentile(std::vector<double>& v, double p) {
  if (v.empty()) return 0;
  const auto k = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

long open_fds(pid_t pid) {
  std::error_code ec;
  long n = 0;
  for (fs::directory_iterator it("/proc/" + std::to_string(pid) + "/fd", ec), end; !ec && it != end; it.increment(ec)) ++n;
  return ec && n == 0 ? -1 : n;
}

launch::LaunchDescription describe(const Options& o, const std::string& self) {
  launch::LaunchDescription d;
  d.path = "(afford bench soak)";
  launch::ContainerSpec c;
  c.name = "soak_container";
  c.name_space = kNamespace;
  launch::ComponentSpec relay;
  relay.package = "afford_composition";
  relay.plugin = "afford_composition::ImageRelay";
  relay.name = "relay";
  std::vector<std::string> topics;
  for (int k = 0; k < o.publishers; ++k) {
    topics.push_back(topic("rgb", k));
    topics.push_back(topic("depth", k));
  }
  relay.inline_parameters["topics"] = rt::ParameterValue(topics);
  relay.inline_parameters["depth"] = rt::ParameterValue(static_cast<int64_t>(o.depth));
  c.components.push_back(relay);
  d.containers.push_back(c);
  launch::ManagerSpec m;
  m.name = "soak_lifecycle_manager";
  m.name_space = kNamespace;
  m.parameters["node_names"] = rt::ParameterValue(std::vector<std::string>{"relay"});
  m.parameters["autostart"] = rt::ParameterValue(true);
  d.managers.push_back(m);
  for (int k = 0; k < o.publishers; ++k) {
    launch::ProcessSpec p;
    p.name = "soak_publisher_" + std::to_string(k);
    p.cmd = {self, "bench", "soak", "--publish-as", std::to_string(k), "--rate", std::to_string(o.rate),
             "--width", std::to_string(o.width), "--height", std::to_string(o.height),
             "--depth", std::to_string(o.depth), "--domain", std::to_string(o.domain)};
    d.processes.push_back(p);
  }
  return d;
}

void soak(Options o) {
  if (o.domain < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    o.domain = env ? std::atoi(env) : 0;
  }
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);

  rt::Context::Options co;
  co.domain_id = o.domain;
  auto ctx = rt::Context::create(co);
  rt::NodeOptions no;
  no.name_space = kNamespace;
  no.start_parameter_services = false;
  auto node = std::make_shared<rt::Node>(ctx, "soak_counter", no);

  std::mutex m;
  Minute current;
  std::map<std::string, uint64_t> last_seq;  // per relayed topic
  rt::SubscriptionOptions so;
  so.on_listener_thread = true;
  const auto qos = rt::QoS(static_cast<size_t>(o.depth)).reliable();
  std::vector<std::shared_ptr<void>> subs;
  for (int k = 0; k < o.publishers; ++k)
    for (const char* kind : {"rgb", "depth"}) {
      const std::string t = topic(kind, k) + "_relayed";
      subs.push_back(node->create_subscription<Image>(t, qos, std::function<void(const Image&)>(
          [&, t](const Image& img) {
            const int64_t sent = static_cast<int64_t>(img.header().stamp().sec()) * 1000000000 +
                                 img.header().stamp().nanosec();
            const double ms = static_cast<double>(now_ns() - sent) / 1e6;
            const uint64_t seq = std::stoull(img.header().frame_id());
            std::lock_guard<std::mutex> lock(m);
            ++current.received;
            current.latency_ms.push_back(ms);
            auto it = last_seq.find(t);
            if (it == last_seq.end()) {
              last_seq[t] = seq;  // frames before the relay was Active are not losses
            } else if (seq > it->second) {
              current.lost += seq - it->second - 1;
              it->second = seq;
            } else {
              ++current.reordered;
            }
          }), so));
    }

  char self[4096];
  const ssize_t n = readlink("/proc/self/exe", self, sizeof self - 1);
  if (n <= 0) throw ExitError{1, "bench soak: cannot find its own program (/proc/self/exe)"};
  self[n] = '\0';
  launch::Launcher launcher(describe(o, self), [](const std::string& s) { std::cerr << "[launch] " << s << "\n"; });
  launcher.start(o.domain);
  pid_t container = -1;
  for (const auto& c : launcher.children())
    if (c.name == "soak_container") container = c.pid;

  std::printf("afford bench soak: %d publishers of %dx%d RGB-D (rgb8 + 16UC1) at %g Hz, RELIABLE "
              "KEEP_LAST %d, through afford_composition::ImageRelay in a container, %g min, domain %d\n",
              o.publishers, o.width, o.height, o.rate, o.depth, o.minutes, o.domain);
  std::printf("%6s %7s %10s %8s %9s %11s %11s %10s %10s %6s %6s\n", "minute", "seconds", "received", "lost",
              "reordered", "p50 (ms)", "p99 (ms)", "RSS (MB)", "peak (MB)", "fds", "load");
  std::printf("(RSS: the median of the minute's samples, one a second; peak: the largest)\n");
  std::fflush(stdout);
  // Wait until the first relayed frame: start-up is not part of minute 1.
  while (!g_stop) {
    {
      std::lock_guard<std::mutex> lock(m);
      if (current.received > 0) break;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  std::vector<Minute> minutes;
  const auto t0 = Clock::now();
  const auto end = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(o.minutes * 60));
  auto minute_end = t0 + std::chrono::minutes(1);
  auto minute_start = t0;
  // The RSS sampled every second: frames in flight move it by a few MB, so one sample a minute
  // would judge the growth by where the relay happened to be; a level that stays is a leak.
  auto next_sample = t0;
  std::vector<double> samples;
  while (!g_stop) {
    const auto now = Clock::now();
    if (now >= next_sample) {
      samples.push_back(proc_status_mb(container, "VmRSS:"));
      next_sample += std::chrono::seconds(1);
    }
    if (now >= std::min(minute_end, end)) {
      Minute done;
      {
        std::lock_guard<std::mutex> lock(m);
        std::swap(done, current);
      }
      done.rss_mb = proc_status_mb(container, "VmRSS:");
      samples.push_back(done.rss_mb);
      done.rss_peak_mb = *std::max_element(samples.begin(), samples.end());
      done.rss_median_mb = percentile(samples, 0.5);
      samples.clear();
      done.anon_mb = proc_status_mb(container, "RssAnon:");
      done.shmem_mb = proc_status_mb(container, "RssShmem:");
      done.fds = open_fds(container);
      done.seconds = std::chrono::duration<double>(now - minute_start).count();
      done.load = load_average();
      minute_start = now;
      const double p50 = percentile(done.latency_ms, 0.50), p99 = percentile(done.latency_ms, 0.99);
      std::printf("%6zu %7.1f %10llu %8llu %9llu %11.2f %11.2f %10.1f %10.1f %6ld %6.2f\n", minutes.size() + 1,
                  done.seconds, static_cast<unsigned long long>(done.received),
                  static_cast<unsigned long long>(done.lost), static_cast<unsigned long long>(done.reordered), p50,
                  p99, done.rss_median_mb, done.rss_peak_mb, done.fds, done.load);
      std::fflush(stdout);
      minutes.push_back(std::move(done));
      if (now >= end) break;
      minute_end += std::chrono::minutes(1);
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
  if (g_stop) {  // Ctrl-C: the minute under way counts too
    std::lock_guard<std::mutex> lock(m);
    std::printf("(stopped by a signal after %zu full minutes; %llu received and %llu lost in the last part)\n",
                minutes.size(), static_cast<unsigned long long>(current.received),
                static_cast<unsigned long long>(current.lost));
  }
  launcher.stop();

  uint64_t received = 0, lost = 0;
  for (const auto& mi : minutes) {
    received += mi.received;
    lost += mi.lost;
  }
  const uint64_t expected = static_cast<uint64_t>(2 * o.publishers);
  std::printf("total: %llu received (%.1f per second, %llu per second sent), %llu lost (goal 0: %s)\n",
              static_cast<unsigned long long>(received),
              [&] {
                double sec = 0;
                for (const auto& mi : minutes) sec += mi.seconds;
                return sec > 0 ? static_cast<double>(received) / sec : 0.0;
              }(),
              static_cast<unsigned long long>(expected * static_cast<uint64_t>(o.rate)),
              static_cast<unsigned long long>(lost), lost == 0 ? "met" : "NOT met");
  if (minutes.size() >= 2 && minutes.front().rss_mb > 0) {
    const auto& first = minutes.front();
    const auto& last = minutes.back();
    const auto growth = [](double from, double to) { return 100.0 * (to - from) / from; };
    const double median_growth = growth(first.rss_median_mb, last.rss_median_mb);
    std::printf("container RSS, the minute's median: %.1f MB in minute 1 -> %.1f MB in minute %zu: %+.2f %% "
                "(goal <= 1 %%: %s); peaks %.1f -> %.1f MB (%+.2f %%); last samples %.1f -> %.1f MB "
                "(%+.2f %%; anon %.1f -> %.1f, shared memory %.1f -> %.1f); open fds %ld -> %ld\n",
                first.rss_median_mb, last.rss_median_mb, minutes.size(), median_growth,
                median_growth <= 1.0 ? "met" : "NOT met", first.rss_peak_mb, last.rss_peak_mb,
                growth(first.rss_peak_mb, last.rss_peak_mb), first.rss_mb, last.rss_mb,
                growth(first.rss_mb, last.rss_mb), first.anon_mb, last.anon_mb, first.shmem_mb, last.shmem_mb,
                first.fds, last.fds);
  } else {
    std::printf("container RSS growth: needs at least 2 minutes\n");
  }
  if (received == 0) throw ExitError{3, "bench soak: nothing came through the relay"};
}

void add_bench_soak(CLI::App& root) {
  auto* cmd = bench_command(root)->add_subcommand(
      "soak",
      "Health over time: N processes publish 640x480 RGB-D at 30 Hz, RELIABLE, through a relay "
      "container; per minute: messages lost (goal 0), latency p50/p99, the container's RSS and "
      "open fds; at the end the growth of the minute's median RSS after minute 1 (goal <= 1 %). Not for CI");
  static Options o;
  cmd->add_option("--minutes", o.minutes, "How long to run (after the first frame came through)")
      ->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--publishers", o.publishers, "Publisher processes")->capture_default_str()->check(CLI::Range(1, 16));
  cmd->add_option("--rate", o.rate, "Frames per second per publisher")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--width", o.width, "Image width")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--height", o.height, "Image height")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--depth", o.depth, "KEEP_LAST depth of every writer and reader")->capture_default_str()->check(CLI::PositiveNumber);
  cmd->add_option("--domain", o.domain, "DDS domain (default: $ROS_DOMAIN_ID)");
  cmd->add_option("--publish-as", o.publish_as, "Internal: run as publisher K (the soak starts these)")
      ->group("");
  cmd->callback([] {
    try {
      if (o.publish_as >= 0) publish(o);
      else soak(o);
    } catch (const ExitError&) {
      throw;
    } catch (const std::exception& e) {
      throw ExitError{1, std::string("bench soak: ") + e.what()};
    }
  });
}

AFFORD_REGISTER_VERB("bench soak", add_bench_soak);

}  // namespace bench_soak_verb
}  // namespace afford::cli
