// Two processes: this one pings, a forked child echoes. For each message kind and each layer:
//  latency   = half the round trip of one message at a time (median, p99 over N);
//  throughput = echoed messages per second with `window` messages in flight (median round).
// The layers take turns in `rounds` rounds (alternating order) and each layer's samples are pooled,
// so a load burst on a shared machine does not land on one layer only.
// Both layers use the same DDS QoS (reliable, keep last, synchronous writer, 200 ms heartbeat,
// realloc history memory) and the same transports (the runtime's default: shared memory + UDP on
// loopback), so the difference is the framework: type wrapper, executor, callbacks, copies.
#include "afford_runtime/bench.hpp"

#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdio>
#include <iomanip>
#include <mutex>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/publisher/DataWriter.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/DataReader.hpp>
#include <fastdds/dds/subscriber/DataReaderListener.hpp>
#include <fastdds/dds/subscriber/SampleInfo.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/rtps/transport/UDPv4TransportDescriptor.h>
#include <fastdds/rtps/transport/shared_mem/SharedMemTransportDescriptor.h>
#include <sensor_msgs/msg/Image.h>
#include <sensor_msgs/msg/ImagePubSubTypes.h>
#include <std_msgs/msg/String.h>
#include <std_msgs/msg/StringPubSubTypes.h>

#include "afford_runtime/executor.hpp"
#include "afford_runtime/node.hpp"
#include "../src/dds_qos.hpp"

namespace afford::runtime::bench {
namespace dds = eprosima::fastdds::dds;
using Clock = std::chrono::steady_clock;
using std_msgs::msg::String;
using sensor_msgs::msg::Image;

namespace {

const QoS kQoS = QoS(16);  // default profile, depth 16 so the throughput window fits

std::string topic(const std::string& layer, const std::string& kind, const std::string& dir,
                  int pid) {
  return "/afford_bench_" + std::to_string(pid) + "/" + layer + "_" + kind + "_" + dir;
}

// --- plain Fast DDS ------------------------------------------------------------------------

struct Plain {
  dds::DomainParticipant* p = nullptr;
  dds::Publisher* pub = nullptr;
  dds::Subscriber* sub = nullptr;
  explicit Plain(int domain) {
    dds::DomainParticipantQos q = dds::PARTICIPANT_QOS_DEFAULT;
    q.transport().use_builtin_transports = false;
    auto shm = std::make_shared<eprosima::fastdds::rtps::SharedMemTransportDescriptor>();
    shm->segment_size(8 * 1024 * 1024);
    auto udp = std::make_shared<eprosima::fastdds::rtps::UDPv4TransportDescriptor>();
    udp->interfaceWhiteList.emplace_back("127.0.0.1");
    q.transport().user_transports = {shm, udp};
    p = dds::DomainParticipantFactory::get_instance()->create_participant(domain, q);
    if (!p) throw std::runtime_error("cannot create the plain Fast DDS participant");
    pub = p->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
    sub = p->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
    dds::TypeSupport(new std_msgs::msg::StringPubSubType()).register_type(p);
    dds::TypeSupport(new sensor_msgs::msg::ImagePubSubType()).register_type(p);
  }
  ~Plain() {
    p->delete_contained_entities();
    dds::DomainParticipantFactory::get_instance()->delete_participant(p);
  }
  dds::DataWriter* writer(const std::string& name, const std::string& type) {
    auto* t = p->create_topic("rt" + name, type, dds::TOPIC_QOS_DEFAULT);
    dds::DataWriterQos q = dds::DATAWRITER_QOS_DEFAULT;
    detail::to_dds(kQoS, q);
    return pub->create_datawriter(t, q);
  }
  dds::DataReader* reader(const std::string& name, const std::string& type,
                          dds::DataReaderListener* l) {
    auto* t = p->create_topic("rt" + name, type, dds::TOPIC_QOS_DEFAULT);
    dds::DataReaderQos q = dds::DATAREADER_QOS_DEFAULT;
    detail::to_dds(kQoS, q);
    return sub->create_datareader(t, q, l);
  }
};

template <class T>
struct PlainEcho : dds::DataReaderListener {
  dds::DataWriter* out = nullptr;
  void on_data_available(dds::DataReader* r) override {
    T msg;
    dds::SampleInfo si;
    while (r->take_next_sample(&msg, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) out->write(&msg);
    }
  }
};

// --- child: echo both layers until SIGTERM ------------------------------------------------

SecurityOptions security_of(const Options& o) {
  SecurityOptions s;
  s.enable = true;
  s.keystore = o.secure_keystore;
  s.enclave_override = o.secure_enclave;
  s.strategy = SecurityStrategy::Enforce;
  return s;
}

// The secured layer's own context (a participant with DDS Security) and its executor thread.
struct SecureSide {
  std::shared_ptr<Context> ctx;
  std::shared_ptr<Node> node;
  std::unique_ptr<SingleThreadedExecutor> exec;
  std::thread spinner;
  SecureSide(int domain, const Options& o, const std::string& name) {
    Context::Options co;
    co.domain_id = domain;
    ctx = Context::create(co, security_of(o));
    node = std::make_shared<Node>(ctx, name);
  }
  void start() {
    exec = std::make_unique<SingleThreadedExecutor>(ctx);
    exec->add_node(node);
    spinner = std::thread([this] { exec->spin(); });
  }
  ~SecureSide() {
    if (!spinner.joinable()) return;
    exec->cancel();
    spinner.join();
  }
};

[[noreturn]] void child_main(int domain, int parent, const Options& options) {
  try {
    Context::Options o;
    o.domain_id = domain;
    o.install_signal_handlers = true;
    auto ctx = Context::create(o);
    auto node = std::make_shared<Node>(ctx, "bench_echo");
    auto s_out = node->create_publisher<String>(topic("fw", "small", "pong", parent), kQoS);
    auto s_in = node->create_subscription<String>(
        topic("fw", "small", "ping", parent), kQoS,
        [&](const String& m) { s_out->publish(m); });
    auto i_out = node->create_publisher<Image>(topic("fw", "image", "pong", parent), kQoS);
    auto i_in = node->create_subscription<Image>(
        topic("fw", "image", "ping", parent), kQoS,
        [&](const Image& m) { i_out->publish(m); });

    // The same echo with callbacks on the DDS listener thread (no executor hop).
    SubscriptionOptions direct;
    direct.on_listener_thread = true;
    auto ls_out = node->create_publisher<String>(topic("fwl", "small", "pong", parent), kQoS);
    auto ls_in = node->create_subscription<String>(
        topic("fwl", "small", "ping", parent), kQoS,
        [&](const String& m) { ls_out->publish(m); }, direct);
    auto li_out = node->create_publisher<Image>(topic("fwl", "image", "pong", parent), kQoS);
    auto li_in = node->create_subscription<Image>(
        topic("fwl", "image", "ping", parent), kQoS,
        [&](const Image& m) { li_out->publish(m); }, direct);

    Plain plain(domain);
    PlainEcho<String> se;
    PlainEcho<Image> ie;
    se.out = plain.writer(topic("dds", "small", "pong", parent), "std_msgs::msg::dds_::String_");
    ie.out = plain.writer(topic("dds", "image", "pong", parent), "sensor_msgs::msg::dds_::Image_");
    plain.reader(topic("dds", "small", "ping", parent), "std_msgs::msg::dds_::String_", &se);
    plain.reader(topic("dds", "image", "ping", parent), "sensor_msgs::msg::dds_::Image_", &ie);

    // The secured echo: its own participant, the default (executor) path.
    std::unique_ptr<SecureSide> secure;
    std::shared_ptr<Publisher<String>> ss_out;
    std::shared_ptr<Subscription<String>> ss_in;
    std::shared_ptr<Publisher<Image>> si_out;
    std::shared_ptr<Subscription<Image>> si_in;
    if (!options.secure_keystore.empty()) {
      secure = std::make_unique<SecureSide>(domain, options, "bench_echo_secure");
      ss_out = secure->node->create_publisher<String>(topic("fws", "small", "pong", parent), kQoS);
      ss_in = secure->node->create_subscription<String>(topic("fws", "small", "ping", parent), kQoS,
                                                        [&](const String& m) { ss_out->publish(m); });
      si_out = secure->node->create_publisher<Image>(topic("fws", "image", "pong", parent), kQoS);
      si_in = secure->node->create_subscription<Image>(topic("fws", "image", "ping", parent), kQoS,
                                                       [&](const Image& m) { si_out->publish(m); });
      secure->start();
    }

    SingleThreadedExecutor exec(ctx);
    exec.add_node(node);
    exec.spin();  // until SIGTERM (which shuts the secured context down too)
  } catch (const std::exception& e) {
    std::fprintf(stderr, "bench echo process: %s\n", e.what());
    _exit(1);
  }
  _exit(0);
}

// --- parent: the measurements -------------------------------------------------------------

// Echoes received so far on one channel, and a wait for the n-th.
struct Counter {
  std::mutex m;
  std::condition_variable cv;
  long n = 0;
  void hit() {
    std::lock_guard<std::mutex> lock(m);
    ++n;
    cv.notify_all();
  }
  long get() {
    std::lock_guard<std::mutex> lock(m);
    return n;
  }
  bool wait(long target, Clock::time_point until) {
    std::unique_lock<std::mutex> lock(m);
    return cv.wait_until(lock, until, [&] { return n >= target; });
  }
};

template <class T>
struct PlainCounter : dds::DataReaderListener {
  Counter counter;
  void on_data_available(dds::DataReader* r) override {
    T msg;
    dds::SampleInfo si;
    while (r->take_next_sample(&msg, &si) == ReturnCode_t::RETCODE_OK) {
      if (si.valid_data) counter.hit();
    }
  }
};

// One layer's ping path for one message kind: send() publishes, `echoes` counts what came back.
struct Channel {
  std::string layer;
  std::function<void()> send;
  Counter* echoes = nullptr;
  std::vector<double> latency_us;  // pooled over the rounds
  std::vector<double> round_rates;  // messages per second, one per round
};

void wait_matched(const std::function<bool()>& matched) {
  const auto until = Clock::now() + std::chrono::seconds(10);
  while (!matched() && Clock::now() < until) std::this_thread::sleep_for(std::chrono::milliseconds(10));
}

// Allocations and discovery of the reply path. Discovery is not symmetric: the echo's writer may
// match our reader a little after our side matched, and an echo sent before that is lost
// (volatile), so resend until ten echoes came back.
void warm_up(Channel& c) {
  const auto warm_until = Clock::now() + std::chrono::seconds(10);
  for (int i = 0; i < 10;) {
    const long target = c.echoes->get() + 1;
    c.send();
    if (c.echoes->wait(target, Clock::now() + std::chrono::milliseconds(200))) {
      ++i;
    } else if (Clock::now() > warm_until) {
      throw std::runtime_error(c.layer + ": no echo within 10 s (is the echo process up?)");
    }
  }
}

// One message at a time; latency = half the round trip.
void latency_round(Channel& c, int n) {
  for (int i = 0; i < n; ++i) {
    const long target = c.echoes->get() + 1;
    const auto t0 = Clock::now();
    c.send();
    if (!c.echoes->wait(target, t0 + std::chrono::seconds(5))) {
      throw std::runtime_error(c.layer + ": echo lost (no reply within 5 s)");
    }
    c.latency_us.push_back(std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / 2);
  }
}

// `window` messages in flight until n came back.
void throughput_round(Channel& c, int n, int window) {
  const long base = c.echoes->get();
  const auto t0 = Clock::now();
  long sent = 0;
  while (c.echoes->get() - base < n) {
    while (sent < n && sent - (c.echoes->get() - base) < window) {
      c.send();
      ++sent;
    }
    const long next = base + std::min<long>(n, c.echoes->get() - base + 1);
    if (!c.echoes->wait(next, Clock::now() + std::chrono::seconds(5))) {
      throw std::runtime_error(c.layer + ": echo lost during the throughput run");
    }
  }
  c.round_rates.push_back(n / std::chrono::duration<double>(Clock::now() - t0).count());
}

// The layers take turns, `rounds` times, in alternating order, so that load changes on a shared
// machine hit every layer alike instead of whichever ran during a burst.
void measure(std::vector<Channel>& channels, int n, int window, int rounds) {
  for (auto& c : channels) warm_up(c);
  // Late echoes of resent warm-up messages must not count as replies below.
  std::this_thread::sleep_for(std::chrono::milliseconds(100));
  const int per_round = std::max(1, n / rounds);
  for (int r = 0; r < rounds; ++r) {
    std::vector<Channel*> order;
    for (auto& c : channels) order.push_back(&c);
    if (r % 2) std::reverse(order.begin(), order.end());
    for (auto* c : order) latency_round(*c, per_round);
    for (auto* c : order) throughput_round(*c, per_round, window);
  }
}

Row summarize(const std::string& message, Channel& c, double bytes) {
  auto& lat = c.latency_us;
  std::sort(lat.begin(), lat.end());
  Row row;
  row.message = message;
  row.layer = c.layer;
  row.median_us = lat[lat.size() / 2];
  row.p99_us = lat[std::min(lat.size() - 1, lat.size() * 99 / 100)];
  // The median round: a round hit by a load burst on a shared machine does not move it.
  auto& rates = c.round_rates;
  std::sort(rates.begin(), rates.end());
  row.msgs_per_s = rates[rates.size() / 2];
  row.mb_per_s = row.msgs_per_s * bytes / 1e6;
  return row;
}

// The framework's ping side of one layer: publisher, subscription counting echoes.
template <class T>
struct FrameworkPath {
  Counter echoes;
  std::shared_ptr<Publisher<T>> pub;
  std::shared_ptr<Subscription<T>> sub;
  FrameworkPath(Node& node, const std::string& layer, const std::string& kind, int parent,
                bool listener_thread) {
    SubscriptionOptions so;
    so.on_listener_thread = listener_thread;
    pub = node.create_publisher<T>(topic(layer, kind, "ping", parent), kQoS);
    sub = node.create_subscription<T>(topic(layer, kind, "pong", parent), kQoS,
                                      [this](const T&) { echoes.hit(); }, so);
  }
  bool matched() const { return pub->subscription_count() > 0 && sub->publisher_count() > 0; }
};

template <class T>
struct PlainPath {
  PlainCounter<T> listener;
  dds::DataWriter* writer;
  dds::DataReader* reader;
  PlainPath(Plain& plain, const std::string& kind, const std::string& type, int parent)
      : writer(plain.writer(topic("dds", kind, "ping", parent), type)),
        reader(plain.reader(topic("dds", kind, "pong", parent), type, &listener)) {}
  ~PlainPath() { reader->set_listener(nullptr); }
  bool matched() const {
    dds::PublicationMatchedStatus ps;
    dds::SubscriptionMatchedStatus ss;
    writer->get_publication_matched_status(ps);
    reader->get_subscription_matched_status(ss);
    return ps.current_count > 0 && ss.current_count > 0;
  }
};

// Plain Fast DDS, the framework's default (executor) path and its listener-thread path for one
// message kind, measured in turns.
template <class T>
std::vector<Row> run_kind(const std::shared_ptr<Node>& node, const std::shared_ptr<Node>& secure_node,
                          Plain& plain, const std::string& message, const std::string& kind,
                          const std::string& type, int parent, const T& msg, double bytes, int n,
                          const Options& o) {
  PlainPath<T> dds_path(plain, kind, type, parent);
  FrameworkPath<T> fw(*node, "fw", kind, parent, false);
  FrameworkPath<T> fwl(*node, "fwl", kind, parent, true);
  std::unique_ptr<FrameworkPath<T>> fws;
  if (secure_node) fws = std::make_unique<FrameworkPath<T>>(*secure_node, "fws", kind, parent, false);
  // Secured participants authenticate (PKI-DH handshake) before they match: allow for it.
  wait_matched([&] { return dds_path.matched() && fw.matched() && fwl.matched() && (!fws || fws->matched()); });
  std::vector<Channel> ch(fws ? 4 : 3);
  ch[0].layer = "plain Fast DDS";
  ch[0].send = [&] { dds_path.writer->write(const_cast<T*>(&msg)); };
  ch[0].echoes = &dds_path.listener.counter;
  ch[1].layer = "afford_runtime (default: executor)";
  ch[1].send = [&] { fw.pub->publish(msg); };
  ch[1].echoes = &fw.echoes;
  ch[2].layer = "afford_runtime, listener thread";
  ch[2].send = [&] { fwl.pub->publish(msg); };
  ch[2].echoes = &fwl.echoes;
  if (fws) {
    ch[3].layer = "afford_runtime, DDS Security";
    ch[3].send = [&] { fws->pub->publish(msg); };
    ch[3].echoes = &fws->echoes;
  }
  measure(ch, n, o.window, o.rounds);
  std::vector<Row> rows;
  for (auto& c : ch) rows.push_back(summarize(message, c, bytes));
  return rows;
}

}  // namespace

std::vector<Row> run(const Options& o, std::ostream& out) {
  int domain = o.domain_id;
  if (domain < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    domain = env ? std::atoi(env) : 0;
  }
  const int parent = static_cast<int>(getpid());
  std::fflush(nullptr);
  const pid_t child = fork();  // before any DDS thread exists in this process
  if (child < 0) throw std::runtime_error("fork failed");
  if (child == 0) child_main(domain, parent, o);

  auto stop_child = [&] {
    kill(child, SIGTERM);
    int status = 0;
    waitpid(child, &status, 0);
  };
  std::vector<Row> rows;
  try {
    String small;
    small.data(std::string(96, 'x'));  // 4-byte length + 96 bytes = 100 bytes of CDR payload
    Image image;
    image.width(640);
    image.height(480);
    image.encoding("rgbd8_16");
    image.step(640 * 5);
    image.data().assign(640 * 480 * (3 + 2), 0x5a);  // RGB8 + 16-bit depth per pixel
    const double small_bytes = 100, image_bytes = static_cast<double>(image.data().size());

    Context::Options co;
    co.domain_id = domain;
    auto ctx = Context::create(co);
    auto node = std::make_shared<Node>(ctx, "bench_ping");
    Plain plain(domain);
    // Components spin an executor: so does the framework's ping side, all through the run.
    SingleThreadedExecutor exec(ctx);
    exec.add_node(node);
    std::thread spinner([&] { exec.spin(); });
    struct StopSpinner {
      Executor& exec;
      std::thread& t;
      ~StopSpinner() {
        exec.cancel();
        t.join();
      }
    } stop_spinner{exec, spinner};
    std::unique_ptr<SecureSide> secure;
    if (!o.secure_keystore.empty()) {
      secure = std::make_unique<SecureSide>(domain, o, "bench_ping_secure");
      secure->start();
    }
    const std::shared_ptr<Node> secure_node = secure ? secure->node : nullptr;
    if (o.progress) out << "  measuring 100 B (" << o.rounds << " rounds) ..." << std::endl;
    for (auto& r : run_kind(node, secure_node, plain, "100 B", "small", "std_msgs::msg::dds_::String_", parent,
                            small, small_bytes, o.small_round_trips, o))
      rows.push_back(r);
    if (o.progress) out << "  measuring 640x480 RGB-D (" << o.rounds << " rounds) ..." << std::endl;
    for (auto& r : run_kind(node, secure_node, plain, "640x480 RGB-D", "image", "sensor_msgs::msg::dds_::Image_",
                            parent, image, image_bytes, o.image_round_trips, o))
      rows.push_back(r);
  } catch (...) {
    stop_child();
    throw;
  }
  stop_child();

  out << std::fixed << std::setprecision(1);
  out << "| message | layer | latency median (us) | latency p99 (us) | throughput (msg/s) | throughput (MB/s) |\n"
      << "|---|---|---|---|---|---|\n";
  for (const auto& r : rows) {
    out << "| " << r.message << " | " << r.layer << " | " << r.median_us << " | " << r.p99_us
        << " | " << r.msgs_per_s << " | " << r.mb_per_s << " |\n";
  }
  out << std::setprecision(3);
  const size_t per_kind = o.secure_keystore.empty() ? 3 : 4;
  for (size_t i = 0; i + per_kind <= rows.size(); i += per_kind) {
    const auto& d = rows[i];
    for (size_t k = 1; k <= 2; ++k) {
      const auto& f = rows[i + k];
      out << f.message << ", " << f.layer << " / plain: median latency x" << f.median_us / d.median_us
          << ", p99 x" << f.p99_us / d.p99_us << ", throughput x" << d.msgs_per_s / f.msgs_per_s
          << " (plain / framework; 1.000 = no overhead; goal < 1.10)\n";
    }
    if (per_kind == 4) {
      const auto& u = rows[i + 1];
      const auto& s = rows[i + 3];
      out << s.message << ", cost of DDS Security (secured / unsecured afford_runtime, enclave "
          << o.secure_enclave << "): median latency x" << s.median_us / u.median_us << ", p99 x"
          << s.p99_us / u.p99_us << ", throughput x" << u.msgs_per_s / s.msgs_per_s
          << " (unsecured / secured msg/s; 1.000 = free)\n";
    }
  }
  return rows;
}

}  // namespace afford::runtime::bench
