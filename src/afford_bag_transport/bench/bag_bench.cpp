#include "afford_bag_transport/bench.hpp"

#include <afford_msgs/msg/ObjectDetectionArray.h>
#include <afford_msgs/msg/Skeleton.h>
#include <sensor_msgs/msg/CameraInfo.h>
#include <sensor_msgs/msg/Image.h>

#include <fcntl.h>
#include <signal.h>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iomanip>
#include <stdexcept>
#include <thread>

#include "afford_bag/bag_reader.hpp"
#include "afford_bag/bag_writer.hpp"
#include "afford_bag_transport/player.hpp"
#include "afford_bag_transport/recorder.hpp"
#include "afford_introspection/raw_endpoints.hpp"

namespace afford::bag_transport::bench {

namespace {

using Clock = std::chrono::steady_clock;
using namespace std::chrono_literals;

struct Topic {
  std::string name, type;
};

std::vector<Topic> rig_topics(const std::string& prefix, int cameras) {
  std::vector<Topic> out;
  for (int c = 1; c <= cameras; ++c) {
    const std::string cam = prefix + "/camera" + std::to_string(c);
    out.push_back({cam + "/color/image_raw", "sensor_msgs/msg/Image"});
    out.push_back({cam + "/depth/image_raw", "sensor_msgs/msg/Image"});
    out.push_back({cam + "/color/camera_info", "sensor_msgs/msg/CameraInfo"});
  }
  out.push_back({prefix + "/skeleton", "afford_msgs/msg/Skeleton"});
  out.push_back({prefix + "/detections", "afford_msgs/msg/ObjectDetectionArray"});
  return out;
}

std::string played_name(const std::string& prefix, const std::string& topic) { return prefix + "/played" + topic.substr(prefix.size()); }

double seconds_of(const timeval& t) { return static_cast<double>(t.tv_sec) + static_cast<double>(t.tv_usec) * 1e-6; }
double cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return seconds_of(u.ru_utime) + seconds_of(u.ru_stime);
}

std::uint64_t bytes_on_disk(const std::vector<std::filesystem::path>& files) {
  std::uint64_t n = 0;
  for (const auto& f : files) n += std::filesystem::file_size(f);
  return n;
}

std::string read_line(int fd) {
  std::string line;
  char c;
  while (read(fd, &c, 1) == 1) {
    if (c == '\n') return line;
    line += c;
  }
  return line;  // the other side closed
}

void write_line(int fd, const std::string& s) {
  const std::string line = s + "\n";
  if (write(fd, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
    // the other side is gone; its exit status says why
  }
}

sensor_msgs::msg::Image image(const std::string& encoding, std::uint32_t bytes_per_pixel, std::uint8_t fill) {
  sensor_msgs::msg::Image m;
  m.height(480);
  m.width(640);
  m.encoding(encoding);
  m.step(640 * bytes_per_pixel);
  m.data(std::vector<std::uint8_t>(640u * 480 * bytes_per_pixel, fill));
  return m;
}

// The publishing process: publishes the rig for o.seconds, reports "published N", then counts
// what the player sends to the "/played" names until asked, and reports "received N".
int child_main(const Options& o, const std::string& prefix, int from_parent, int to_parent) {
  try {
    auto session = introspection::open_session(0ms);
    auto& node = *session.node;
    const auto qos = runtime::QoS(30).reliable();
    struct Camera {
      std::shared_ptr<runtime::Publisher<sensor_msgs::msg::Image>> color, depth;
      std::shared_ptr<runtime::Publisher<sensor_msgs::msg::CameraInfo>> info;
    };
    std::vector<Camera> cams;
    const auto topics = rig_topics(prefix, o.cameras);
    for (int c = 0; c < o.cameras; ++c) {
      cams.push_back({node.create_publisher<sensor_msgs::msg::Image>(topics[3 * c].name, qos),
                      node.create_publisher<sensor_msgs::msg::Image>(topics[3 * c + 1].name, qos),
                      node.create_publisher<sensor_msgs::msg::CameraInfo>(topics[3 * c + 2].name, qos)});
    }
    auto skeleton = node.create_publisher<afford_msgs::msg::Skeleton>(topics[3 * o.cameras].name, qos);
    auto detections = node.create_publisher<afford_msgs::msg::ObjectDetectionArray>(topics[3 * o.cameras + 1].name, qos);
    std::atomic<std::uint64_t> received{0};
    // The playback's subscribers, raw, on a participant of their own (a session registers a type
    // either typed or raw).
    auto sink_session = introspection::open_session(0ms);
    std::vector<std::unique_ptr<introspection::RawReader>> sinks;
    for (const auto& t : topics)
      sinks.push_back(std::make_unique<introspection::RawReader>(sink_session, played_name(prefix, t.name), t.type,
                                                                 runtime::QoS(10).reliable(), [&](introspection::RawSample&&) { ++received; }));

    const auto matched = [&] {
      for (const auto& c : cams)
        if (!c.color->subscription_count() || !c.depth->subscription_count() || !c.info->subscription_count()) return false;
      return skeleton->subscription_count() && detections->subscription_count();
    };
    const auto give_up = Clock::now() + 20s;
    while (!matched() && Clock::now() < give_up) std::this_thread::sleep_for(10ms);
    if (!matched()) throw std::runtime_error("the recorder did not subscribe within 20 s");

    const auto color = image("rgb8", 3, 0x5a), depth = image("16UC1", 2, 0x21);
    sensor_msgs::msg::CameraInfo info;
    info.height(480);
    info.width(640);
    info.distortion_model("plumb_bob");
    info.d({0, 0, 0, 0, 0});
    afford_msgs::msg::Skeleton person;
    person.video_id("bench");
    afford_msgs::msg::ObjectDetectionArray objects;
    objects.video_id("bench");
    objects.detections().resize(3);
    std::uint64_t published = 0, refused = 0;  // refused: the writer did not take the sample
    const int frames = static_cast<int>(o.seconds * o.hz);
    const auto t0 = Clock::now();
    for (int f = 0; f < frames; ++f) {
      std::this_thread::sleep_until(t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(f / o.hz)));
      const auto count = [&](bool written) { written ? ++published : ++refused; };
      for (auto& c : cams) {
        count(c.color->publish(color));
        count(c.depth->publish(depth));
        count(c.info->publish(info));
      }
      person.frame(static_cast<std::uint32_t>(f + 1));
      objects.frame(static_cast<std::uint32_t>(f + 1));
      count(skeleton->publish(person));
      count(detections->publish(objects));
    }
    write_line(to_parent, "published " + std::to_string(published));
    write_line(to_parent, "refused " + std::to_string(refused));
    while (read_line(from_parent) == "report") write_line(to_parent, "received " + std::to_string(received.load()));
    return 0;
  } catch (const std::exception& e) {
    write_line(to_parent, std::string("error ") + e.what());
    return 1;
  }
}

std::uint64_t value_of(const std::string& line, const std::string& key) {
  if (line.rfind(key + " ", 0) != 0) throw std::runtime_error("bench bag publisher: " + (line.empty() ? "exited" : line));
  return std::stoull(line.substr(key.size() + 1));
}

double mb(double bytes) { return bytes / 1e6; }

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v[v.size() / 2];
}

// Until `file` is on the disk: each write phase is timed up to its fsync.
void sync_file(const std::filesystem::path& file) {
  const int fd = ::open(file.c_str(), O_RDONLY);
  if (fd < 0) throw std::runtime_error("cannot open " + file.string());
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw std::runtime_error("fsync failed: " + file.string());
}

}  // namespace

Result run(const Options& o, std::ostream& out) {
  if (o.cameras < 1 || o.seconds <= 0 || o.hz <= 0) throw std::runtime_error("need at least one camera, seconds > 0 and hz > 0");
  if (o.domain_id >= 0) setenv("ROS_DOMAIN_ID", std::to_string(o.domain_id).c_str(), 1);
  const bool own_dir = o.work_dir.empty();
  const auto dir = own_dir ? std::filesystem::temp_directory_path() / ("afford_bench_bag_" + std::to_string(getpid())) : o.work_dir;
  std::filesystem::create_directories(dir);
  const std::string prefix = "/bench_bag_" + std::to_string(getpid());
  const auto topics = rig_topics(prefix, o.cameras);

  int down[2], up[2];
  if (pipe(down) != 0 || pipe(up) != 0) throw std::runtime_error("pipe failed");
  const pid_t child = fork();
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) {
    close(down[1]);
    close(up[0]);
    _exit(child_main(o, prefix, down[0], up[1]));
  }
  close(down[0]);
  close(up[1]);
  struct Reap {
    pid_t pid;
    int to_child;
    ~Reap() {
      close(to_child);  // the child's last read returns
      int status = 0;
      for (int i = 0; i < 100 && waitpid(pid, &status, WNOHANG) == 0; ++i) std::this_thread::sleep_for(50ms);
      if (waitpid(pid, &status, WNOHANG) == 0) {
        kill(pid, SIGKILL);
        waitpid(pid, &status, 0);
      }
    }
  } reap{child, down[1]};

  Result r;
  auto session = introspection::open_session(0ms);
  const auto recorded = dir / "recorded";
  std::filesystem::remove_all(recorded);
  RecordOptions ro;
  ro.uri = recorded;
  ro.storage.storage_id = o.storage;
  for (const auto& t : topics) ro.topics.push_back(t.name);
  ro.discovery_interval = 50ms;
  RecordStats stats;
  {
    Recorder recorder(session, ro);
    recorder.start();
    const double cpu0 = cpu_seconds();
    const auto t0 = Clock::now();
    r.published = value_of(read_line(up[0]), "published");
    r.refused = value_of(read_line(up[0]), "refused");
    const auto until = Clock::now() + 10s;  // what is still in flight
    while (recorder.stats().received < r.published && Clock::now() < until) std::this_thread::sleep_for(10ms);
    recorder.stop();
    r.record_wall_s = std::chrono::duration<double>(Clock::now() - t0).count();
    r.recorder_cpu_s = cpu_seconds() - cpu0;
    stats = recorder.stats();
  }
  for (const auto& p : stats.problems) out << "[WARN] recorder: " << p << "\n";
  bag::BagReader reader(recorded);
  r.recorded = reader.metadata().message_count;
  r.lost = r.published > r.recorded ? r.published - r.recorded : 0;
  r.bag_mb = mb(static_cast<double>(bytes_on_disk(reader.files())));
  r.cpu_s_per_mb = r.bag_mb > 0 ? r.recorder_cpu_s / r.bag_mb : 0;
  r.max_queue = stats.max_queue;

  // Playback at the maximum rate into the child's subscribers: with the QoS rosbag2 derives from
  // the bag (keep_last 10: a writer far ahead of its readers replaces samples not yet delivered),
  // then keep_all (the writer waits for its readers: every message delivered).
  std::uint64_t received_before = 0;
  const auto play = [&](bool keep_all, double& mb_s, std::uint64_t& played, std::uint64_t& received) {
    PlayOptions po;
    po.rate = 0;
    po.wait_for_subscribers = 10s;
    for (const auto& t : topics) {
      po.remap[t.name] = played_name(prefix, t.name);
      if (keep_all) po.qos_overrides[t.name] = runtime::QoS(10).reliable().keep_all();
    }
    Player player(session, recorded, po);
    const auto t0 = Clock::now();
    const auto ps = player.play();
    mb_s = mb(static_cast<double>(stats.bytes)) / std::chrono::duration<double>(Clock::now() - t0).count();
    played = ps.published;
    std::this_thread::sleep_for(1s);  // the last samples in flight
    write_line(down[1], "report");
    const std::uint64_t total = value_of(read_line(up[0]), "received");
    received = total - received_before;
    received_before = total;
  };
  play(false, r.playback_mb_s, r.played, r.play_received);
  play(true, r.playback_keep_all_mb_s, r.played_keep_all, r.play_keep_all_received);

  // The writer alone, from memory, against plain writes of the same payloads and cp of the bag
  // file, on the same disk; the three take turns `rounds` times and the medians are reported
  // (the disk is shared with whatever else runs).
  {
    std::vector<bag::BagMessage> messages;
    bag::BagMessage m;
    while (reader.read_next(m)) messages.push_back(std::move(m));
    const auto rewritten = dir / "rewritten";
    const auto plain = dir / "plain.bin";
    const auto copy = dir / "copy.bin";
    const auto writer_phase = [&] {
      std::filesystem::remove_all(rewritten);
      bag::StorageOptions so;
      so.storage_id = o.storage;
      ::sync();  // each phase starts with no dirty pages of the others
      const auto t0 = Clock::now();
      {
        bag::BagWriter writer(rewritten, so);
        for (const auto& t : reader.topics()) {
          bag::MessageDefinition def;
          for (const auto& d : reader.definitions())
            if (d.topic_type == t.type) def = d;
          writer.create_topic(t, def);
        }
        for (const auto& msg : messages) writer.write(msg);
        writer.close();
      }
      const auto written = bag::storage_files_of(rewritten);
      for (const auto& f : written) sync_file(f);
      return mb(static_cast<double>(bytes_on_disk(written))) / std::chrono::duration<double>(Clock::now() - t0).count();
    };
    // The same payloads written back to back with the same calls (std::ofstream), no bag format.
    const auto plain_phase = [&] {
      std::filesystem::remove(plain);
      ::sync();
      const auto t0 = Clock::now();
      std::uint64_t bytes = 0;
      {
        std::ofstream f(plain, std::ios::binary | std::ios::trunc);
        for (const auto& msg : messages) {
          f.write(reinterpret_cast<const char*>(msg.data.data()), static_cast<std::streamsize>(msg.data.size()));
          bytes += msg.data.size();
        }
        if (!f) throw std::runtime_error("cannot write " + plain.string());
      }
      sync_file(plain);
      return mb(static_cast<double>(bytes)) / std::chrono::duration<double>(Clock::now() - t0).count();
    };
    const auto cp_phase = [&] {
      std::filesystem::remove(copy);
      const std::string cp = "cp --reflink=never '" + reader.files().front().string() + "' '" + copy.string() + "'";
      ::sync();
      const auto t0 = Clock::now();
      if (std::system(cp.c_str()) != 0) throw std::runtime_error("failed: " + cp);
      sync_file(copy);
      return mb(static_cast<double>(std::filesystem::file_size(copy))) / std::chrono::duration<double>(Clock::now() - t0).count();
    };
    std::vector<double> writer, plain_write, cp;
    for (int i = 0; i < std::max(o.rounds, 1); ++i) {
      writer.push_back(writer_phase());
      plain_write.push_back(plain_phase());
      cp.push_back(cp_phase());
    }
    r.writer_mb_s = median(writer);
    r.plain_write_mb_s = median(plain_write);
    r.cp_mb_s = median(cp);
    std::filesystem::remove(plain);
  }
  if (!o.keep) {
    for (const char* name : {"recorded", "rewritten", "copy.bin"}) std::filesystem::remove_all(dir / name);
    if (own_dir) std::filesystem::remove_all(dir);
  }

  const double offered_mb_s = mb(static_cast<double>(stats.bytes)) / o.seconds;
  out << std::fixed << std::setprecision(3);
  out << "afford bench bag: " << o.cameras << " RGB-D camera(s) (640x480 rgb8 color + 16UC1 depth + camera_info each) + skeleton + "
      << "detections, " << o.hz << " Hz, " << o.seconds << " s, " << o.storage << " storage, reliable\n";
  out << "recording      published " << r.published << ", in the bag " << r.recorded << ", lost " << r.lost
      << " (goal 0); taken from DDS by the recorder " << stats.received << "; refused by the publishers' writers " << r.refused
      << "; most queued at once " << r.max_queue << "\n";
  out << "               " << mb(static_cast<double>(stats.bytes)) << " MB of messages (" << offered_mb_s << " MB/s offered), bag "
      << r.bag_mb << " MB\n";
  out << "recorder CPU   " << r.recorder_cpu_s << " s (user+sys of the recording process over " << r.record_wall_s
      << " s) = " << r.cpu_s_per_mb << " CPU s per MB written (" << r.recorder_cpu_s / r.record_wall_s << " cores)\n";
  out << "write          bag writer " << r.writer_mb_s << " MB/s from memory; plain ofstream of the same payloads "
      << r.plain_write_mb_s << " MB/s (ratio writer/plain " << (r.plain_write_mb_s > 0 ? r.writer_mb_s / r.plain_write_mb_s : 0)
      << "); cp of the bag file " << r.cp_mb_s << " MB/s (ratio writer/cp " << (r.cp_mb_s > 0 ? r.writer_mb_s / r.cp_mb_s : 0)
      << ")\n               medians of " << std::max(o.rounds, 1) << " turns; same disk, each timed until fsync, after a sync; cp also reads the (cached) file\n";
  out << "               headroom: writer / offered rate " << (offered_mb_s > 0 ? r.writer_mb_s / offered_mb_s : 0) << "\n";
  const auto percent = [](std::uint64_t part, std::uint64_t whole) { return whole ? 100.0 * static_cast<double>(part) / static_cast<double>(whole) : 0.0; };
  out << "playback       rate 0 (maximum), the bag's QoS (keep_last 10, as rosbag2): " << r.playback_mb_s << " MB/s; " << r.played
      << " published, " << r.play_received << " received (" << percent(r.play_received, r.played) << " %)\n";
  out << "               rate 0, keep_all (the player waits for its subscribers): " << r.playback_keep_all_mb_s << " MB/s; "
      << r.played_keep_all << " published, " << r.play_keep_all_received << " received ("
      << percent(r.play_keep_all_received, r.played_keep_all) << " %)\n";
  write_line(down[1], "bye");
  return r;
}

}  // namespace afford::bag_transport::bench
