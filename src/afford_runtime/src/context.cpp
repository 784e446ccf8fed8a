#include "afford_runtime/context.hpp"

#include <semaphore.h>
#include <unistd.h>

#include <csignal>
#include <cstdlib>
#include <stdexcept>
#include <thread>

#include <fastdds/dds/domain/DomainParticipant.hpp>
#include <fastdds/dds/domain/DomainParticipantFactory.hpp>
#include <fastdds/dds/domain/DomainParticipantListener.hpp>
#include <fastdds/dds/publisher/Publisher.hpp>
#include <fastdds/dds/subscriber/Subscriber.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastdds/dds/topic/TypeSupport.hpp>

#include "afford_runtime/graph.hpp"
#include "afford_runtime/type_support.hpp"
#include "dds_util.hpp"
#include "participant_qos.hpp"
#include "security_qos.hpp"

namespace afford::runtime {
namespace dds = eprosima::fastdds::dds;

// --- arguments ----------------------------------------------------------------------------

Arguments parse_arguments(const std::vector<std::string>& args) {
  Arguments out;
  bool in_ros = false;
  for (size_t i = 0; i < args.size(); ++i) {
    const std::string& a = args[i];
    if (a == "--ros-args") { in_ros = true; continue; }
    if (!in_ros) { out.unparsed.push_back(a); continue; }
    if (a == "--") { in_ros = false; continue; }
    auto value = [&](const char* what) -> std::string {
      if (i + 1 >= args.size()) {
        throw std::invalid_argument("--ros-args " + a + " needs " + what);
      }
      return args[++i];
    };
    if (a == "-r" || a == "--remap") {
      out.remaps.push_back(parse_remap_rule(value("a rule from:=to")));
    } else if (a == "-p" || a == "--param") {
      const std::string p = value("name:=value");
      const auto sep = p.find(":=");
      if (sep == std::string::npos || sep == 0) {
        throw std::invalid_argument("--ros-args -p '" + p + "' is not of the form name:=value");
      }
      out.params[p.substr(0, sep)] = parse_parameter_value(p.substr(sep + 2));
    } else if (a == "--params-file") {
      out.param_files.push_back(value("a YAML file"));
    } else if (a == "--log-level") {
      out.log_level = log_level_from_string(value("a level"));
    } else if (a == "-e" || a == "--enclave") {
      out.enclave = value("an enclave");
      if (!is_valid_enclave_name(out.enclave)) {
        throw std::invalid_argument("--ros-args --enclave '" + out.enclave +
                                    "' is not a valid enclave name (an absolute ROS namespace such as /afford)");
      }
    } else if (a == "--disable-rosout-logs" || a == "--enable-rosout-logs" ||
               a == "--disable-stdout-logs" || a == "--enable-stdout-logs" ||
               a == "--disable-external-lib-logs" || a == "--enable-external-lib-logs") {
      // logging switches: stdout logging is always on
    } else {
      throw std::invalid_argument("unknown --ros-args argument '" + a + "'");
    }
  }
  return out;
}

// --- wake signal --------------------------------------------------------------------------

uint64_t WakeSignal::generation() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return generation_;
}
void WakeSignal::notify() {
  {
    std::lock_guard<std::mutex> lock(mutex_);
    ++generation_;
  }
  cv_.notify_all();
}
void WakeSignal::wait(uint64_t seen, std::chrono::steady_clock::time_point deadline) {
  std::unique_lock<std::mutex> lock(mutex_);
  cv_.wait_until(lock, deadline, [&] { return generation_ != seen; });
}

// --- graph listener -----------------------------------------------------------------------

namespace {

template <class Qos>
void fill_qos(EndpointInfo& e, const Qos& q) {
  e.reliability = q.m_reliability.kind == dds::RELIABLE_RELIABILITY_QOS ? Reliability::Reliable
                                                                          : Reliability::BestEffort;
  e.durability = q.m_durability.kind == dds::VOLATILE_DURABILITY_QOS ? Durability::Volatile
                                                                       : Durability::TransientLocal;
}

class GraphListener : public dds::DomainParticipantListener {
 public:
  GraphListener(Graph& g, WakeSignal& w) : graph_(g), wake_(w) {}
  void on_participant_discovery(dds::DomainParticipant*,
                                eprosima::fastrtps::rtps::ParticipantDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ParticipantDiscoveryInfo;
    if (info.status == S::REMOVED_PARTICIPANT || info.status == S::DROPPED_PARTICIPANT) {
      graph_.remove_participant(detail::participant_gid_string(info.info.m_guid.guidPrefix));
      wake_.notify();
    }
  }
  void on_publisher_discovery(dds::DomainParticipant*,
                              eprosima::fastrtps::rtps::WriterDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::WriterDiscoveryInfo;
    const auto& d = info.info;
    if (info.status == S::DISCOVERED_WRITER || info.status == S::CHANGED_QOS_WRITER) {
      EndpointInfo e;
      e.dds_topic = d.topicName().to_string();
      e.dds_type = d.typeName().to_string();
      e.gid = detail::gid_string(d.guid());
      e.participant_gid = detail::participant_gid_string(d.guid().guidPrefix);
      e.is_writer = true;
      fill_qos(e, d.m_qos);
      graph_.add_endpoint(std::move(e));
    } else {
      graph_.remove_endpoint(detail::gid_string(d.guid()));
    }
    wake_.notify();
  }
  void on_subscriber_discovery(dds::DomainParticipant*,
                               eprosima::fastrtps::rtps::ReaderDiscoveryInfo&& info) override {
    using S = eprosima::fastrtps::rtps::ReaderDiscoveryInfo;
    const auto& d = info.info;
    if (info.status == S::DISCOVERED_READER || info.status == S::CHANGED_QOS_READER) {
      EndpointInfo e;
      e.dds_topic = d.topicName().to_string();
      e.dds_type = d.typeName().to_string();
      e.gid = detail::gid_string(d.guid());
      e.participant_gid = detail::participant_gid_string(d.guid().guidPrefix);
      e.is_writer = false;
      fill_qos(e, d.m_qos);
      graph_.add_endpoint(std::move(e));
    } else {
      graph_.remove_endpoint(detail::gid_string(d.guid()));
    }
    wake_.notify();
  }

 private:
  Graph& graph_;
  WakeSignal& wake_;
};

// What a context's participant needs beside it: its listener (kept here so the header stays free
// of Fast DDS types) and the participant factory, held so that it outlives the participant.
struct Participation {
  std::unique_ptr<GraphListener> listener;
  std::shared_ptr<dds::DomainParticipantFactory> factory;
};

// The process's registries: the live contexts, for the signal watcher, and their participations.
// Never destroyed: the signal watcher is a detached thread, and a context whose last reference it
// held is destroyed on it, possibly while the process exits, after static destruction has begun
// (ASan, session 13: SIGINT just before a test's main returned; ~Context then asked Fast DDS's
// static factory reference, already destroyed, to delete the participant). Its participation
// keeps the factory alive, and this registry outlives every static.
struct Registries {
  std::mutex contexts_mutex;
  std::vector<std::weak_ptr<Context>> contexts;
  std::mutex participations_mutex;
  std::map<const Context*, Participation> participations;
};
Registries& registries() {
  static auto* r = new Registries;  // leaked on purpose: see above
  return *r;
}

sem_t g_signal_sem;
std::once_flag g_signal_once;
volatile std::sig_atomic_t g_last_signal = 0;

void on_signal(int sig) {
  g_last_signal = sig;
  sem_post(&g_signal_sem);  // async-signal-safe
}

}  // namespace

void Context::install_signal_handlers() {
  std::call_once(g_signal_once, [] {
    sem_init(&g_signal_sem, 0, 0);
    std::thread([] {
      while (true) {
        while (sem_wait(&g_signal_sem) != 0) {
        }
        std::vector<std::shared_ptr<Context>> live;
        {
          auto& r = registries();
          std::lock_guard<std::mutex> lock(r.contexts_mutex);
          for (auto& w : r.contexts) {
            if (auto c = w.lock()) live.push_back(c);
          }
        }
        const std::string why = g_last_signal == SIGTERM ? "SIGTERM" : "SIGINT";
        for (auto& c : live) c->shutdown(why);
      }
    }).detach();
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, nullptr);
    sigaction(SIGTERM, &sa, nullptr);
  });
}

// --- context ------------------------------------------------------------------------------

std::shared_ptr<Context> Context::create(Options options) {
  return create_with(std::move(options), nullptr);
}

std::shared_ptr<Context> Context::create(Options options, const SecurityOptions& security) {
  return create_with(std::move(options), &security);
}

std::shared_ptr<Context> Context::create_with(Options options, const SecurityOptions* security) {
  const bool signals = options.install_signal_handlers;
  std::shared_ptr<Context> ctx(new Context(std::move(options), security));
  {
    auto& r = registries();
    std::lock_guard<std::mutex> lock(r.contexts_mutex);
    r.contexts.erase(std::remove_if(r.contexts.begin(), r.contexts.end(),
                                    [](const std::weak_ptr<Context>& w) { return w.expired(); }),
                     r.contexts.end());
    r.contexts.push_back(ctx);
  }
  if (signals) install_signal_handlers();
  return ctx;
}

std::shared_ptr<Context> Context::create(int argc, const char* const* argv,
                                         bool install_signal_handlers) {
  Options o;
  for (int i = 1; i < argc; ++i) o.arguments.emplace_back(argv[i]);
  o.install_signal_handlers = install_signal_handlers;
  return create(std::move(o));
}

Context::Context(Options options, const SecurityOptions* security_options)
    : args_(parse_arguments(options.arguments)) {
  if (!args_.enclave.empty()) enclave_ = args_.enclave;
  if (args_.log_level) Logger::set_level(*args_.log_level);
  domain_id_ = options.domain_id;
  if (domain_id_ < 0) {
    const char* env = std::getenv("ROS_DOMAIN_ID");
    domain_id_ = 0;
    if (env && *env) {
      char* end = nullptr;
      const long v = std::strtol(env, &end, 10);
      if (*end != '\0' || v < 0 || v > 232) {
        throw std::invalid_argument(std::string("ROS_DOMAIN_ID='") + env +
                                    "' is not a domain id (0..232)");
      }
      domain_id_ = static_cast<int>(v);
    }
  }
  graph_ = std::make_unique<Graph>();

  auto factory = dds::DomainParticipantFactory::get_shared_instance();
  ParticipantQosChoice choice = choose_participant_qos(read_discovery_environment());
  dds::DomainParticipantQos& pqos = choice.qos;
  pqos.name(options.participant_name.empty() ? "afford_" + std::to_string(getpid())
                                             : options.participant_name);
  // The enclave is the context's (rcl: --enclave, else "/"); ROS_SECURITY_ENCLAVE_OVERRIDE only
  // changes which keystore folder is used, and rmw_fastrtps announces the context's in USER_DATA
  // (ROS 2 tools read it).
  const SecuritySetup security = resolve_security(
      security_options ? *security_options : security_options_from_environment(), enclave_);
  apply_security(security, pqos);
  secured_ = security.secured;
  const std::string enclave = "enclave=" + enclave_ + ";";
  pqos.user_data().data_vec(std::vector<eprosima::fastrtps::rtps::octet>(enclave.begin(), enclave.end()));

  auto listener = std::make_unique<GraphListener>(*graph_, wake_);
  participant_ = factory->create_participant(static_cast<dds::DomainId_t>(domain_id_), pqos,
                                             listener.get(), dds::StatusMask::none());
  if (!participant_) {
    throw std::runtime_error(
        "cannot create a DDS participant on domain " + std::to_string(domain_id_) +
        (security.secured ? " with the security files of enclave " + security.enclave + " in " +
                                security.enclave_dir +
                                " (Fast DDS refused them: see its error above; a certificate, "
                                "governance or permissions file not signed by the keystore's CA, "
                                "expired, or for another domain)"
                          : std::string()));
  }
  {
    auto& r = registries();
    std::lock_guard<std::mutex> lock(r.participations_mutex);
    r.participations[this] = Participation{std::move(listener), factory};
  }
  // The line a user reads to find out why two robots do not see each other.
  Logger log("afford.context");
  for (const auto& w : choice.warnings) log.warn(w);
  for (const auto& w : security.warnings) log.warn(w);
  std::string line = "participant '" + pqos.name().to_string() + "' on domain " +
                     std::to_string(domain_id_) + ": " + choice.source;
  for (const auto& a : choice.applied) line += "; " + a;
  log.info(line + "; " + describe_network(pqos, domain_id_) + "; " + security.summary);
  publisher_ = participant_->create_publisher(dds::PUBLISHER_QOS_DEFAULT);
  subscriber_ = participant_->create_subscriber(dds::SUBSCRIBER_QOS_DEFAULT);
  if (!publisher_ || !subscriber_) throw std::runtime_error("cannot create DDS publisher/subscriber");
}

Context::~Context() {
  shutdown("context destroyed");
  Participation participation;  // released after the participant is deleted
  {
    auto& r = registries();
    std::lock_guard<std::mutex> lock(r.participations_mutex);
    if (auto it = r.participations.find(this); it != r.participations.end()) {
      participation = std::move(it->second);
      r.participations.erase(it);
    }
  }
  if (participant_ && participation.factory) {
    participant_->set_listener(nullptr);
    participant_->delete_contained_entities();
    participation.factory->delete_participant(participant_);
  }
}

void Context::shutdown(const std::string& reason) {
  if (shutdown_.exchange(true)) return;
  if (reason != "context destroyed") Logger("afford.context").info("shutting down: " + reason);
  std::vector<std::function<void()>> cbs;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    cbs.swap(on_shutdown_);
  }
  for (auto& cb : cbs) cb();
  wake_.notify();
}

void Context::on_shutdown(std::function<void()> cb) {
  std::lock_guard<std::mutex> lock(mutex_);
  on_shutdown_.push_back(std::move(cb));
}

ParameterOverrides Context::parameter_overrides_for(const std::string& node_fqn) const {
  ParameterOverrides out;
  for (const auto& f : args_.param_files) {
    for (auto& [k, v] : load_parameter_file(f, node_fqn)) out[k] = v;
  }
  for (const auto& [k, v] : args_.params) out[k] = v;
  return out;
}

dds::Topic* Context::acquire_topic(const std::string& dds_name, const TypeInfo& type) {
  std::lock_guard<std::mutex> lock(mutex_);
  auto it = topics_.find(dds_name);
  if (it != topics_.end()) {
    if (it->second.first->get_type_name() != type.dds_name) {
      throw std::runtime_error("topic '" + dds_name + "' already has type " +
                               it->second.first->get_type_name() + ", not " + type.dds_name);
    }
    ++it->second.second;
    return it->second.first;
  }
  if (!participant_->find_type(type.dds_name).get()) {
    dds::TypeSupport ts(make_safe_type(type.make()).release());
    if (ts.register_type(participant_, type.dds_name) != ReturnCode_t::RETCODE_OK) {
      throw std::runtime_error("cannot register type " + type.dds_name);
    }
  }
  dds::Topic* topic = participant_->create_topic(dds_name, type.dds_name, dds::TOPIC_QOS_DEFAULT);
  if (!topic) throw std::runtime_error("cannot create topic '" + dds_name + "'");
  topics_[dds_name] = {topic, 1};
  return topic;
}

void Context::release_topic(dds::Topic* topic) {
  std::lock_guard<std::mutex> lock(mutex_);
  for (auto it = topics_.begin(); it != topics_.end(); ++it) {
    if (it->second.first == topic) {
      if (--it->second.second == 0) {
        participant_->delete_topic(topic);
        topics_.erase(it);
      }
      return;
    }
  }
}

}  // namespace afford::runtime
