// The process's DDS context: one DomainParticipant shared by all nodes (as rmw does), the
// command-line arguments (`--ros-args`), the wake-up signal executors wait on, and shutdown on
// SIGINT/SIGTERM.
//
// Discovery stays on this host by default (shared memory + UDP on 127.0.0.1). The one setting that
// opens it to a robot network: point FASTRTPS_DEFAULT_PROFILES_FILE at an XML file whose
// participant profile is named "afford_participant" (config/fastdds_network.xml). ROS_DOMAIN_ID,
// ROS_LOCALHOST_ONLY, ROS_AUTOMATIC_DISCOVERY_RANGE and ROS_STATIC_PEERS are honoured as
// rmw_fastrtps honours them (src/participant_qos.hpp has the rules); the participant logs its
// profile, interfaces and discovery at start-up. ROS_SECURITY_* turn on DDS Security (authenticated,
// access-controlled, encrypted; security.hpp) with the enclave of `--ros-args --enclave`.
#pragma once

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <functional>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "afford_runtime/logger.hpp"
#include "afford_runtime/names.hpp"
#include "afford_runtime/parameter.hpp"
#include "afford_runtime/security.hpp"

namespace eprosima::fastdds::dds {
class DomainParticipant;
class Topic;
class Publisher;
class Subscriber;
}  // namespace eprosima::fastdds::dds

namespace afford::runtime {

struct TypeInfo;
class Graph;
class DiscoveryAnnouncer;

// What `--ros-args ... [--]` said. Arguments outside --ros-args are kept in `unparsed`.
struct Arguments {
  std::vector<RemapRule> remaps;
  std::vector<std::string> param_files;
  ParameterOverrides params;  // from -p name:=value (after the files, so they win)
  std::optional<LogLevel> log_level;
  std::string enclave;        // -e / --enclave (rcl's security enclave); "" = the default "/"
  std::vector<std::string> unparsed;
};
// Throws std::invalid_argument naming the argument when --ros-args is malformed.
Arguments parse_arguments(const std::vector<std::string>& args);

// Wakes executors when something became ready (data arrived, a callback finished, shutdown).
class WakeSignal {
 public:
  uint64_t generation() const;
  void notify();
  // Waits until generation() != seen or until `deadline`.
  void wait(uint64_t seen, std::chrono::steady_clock::time_point deadline);

 private:
  mutable std::mutex mutex_;
  std::condition_variable cv_;
  uint64_t generation_ = 0;
};

class Context : public std::enable_shared_from_this<Context> {
 public:
  struct Options {
    std::vector<std::string> arguments;  // argv[1..]
    int domain_id = -1;                  // -1: $ROS_DOMAIN_ID, else 0
    bool install_signal_handlers = false;
    std::string participant_name;        // default: "afford_<pid>"
  };
  static std::shared_ptr<Context> create(Options options);
  static std::shared_ptr<Context> create(int argc, const char* const* argv,
                                         bool install_signal_handlers = true);
  // As create(options), with these DDS Security settings instead of ROS_SECURITY_* (a benchmark
  // or test comparing secured and plain participants in one process).
  static std::shared_ptr<Context> create(Options options, const SecurityOptions& security);
  ~Context();
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  const Arguments& arguments() const { return args_; }
  // The security enclave (--ros-args --enclave, else "/"), and whether the participant runs
  // with DDS Security (security.hpp).
  const std::string& enclave() const { return enclave_; }
  bool secured() const { return secured_; }
  int domain_id() const { return domain_id_; }
  bool ok() const { return !shutdown_.load(); }
  // Idempotent: executors return, further spins return at once. `reason` is logged.
  void shutdown(const std::string& reason = "user request");
  // Called (once) when the context shuts down.
  void on_shutdown(std::function<void()> cb);
  WakeSignal& wake() { return wake_; }

  // The parameter overrides for a node: every --params-file in order, then -p.
  ParameterOverrides parameter_overrides_for(const std::string& node_fqn) const;

  // DDS plumbing for the runtime's own entities.
  eprosima::fastdds::dds::DomainParticipant* participant() const { return participant_; }
  eprosima::fastdds::dds::Publisher* dds_publisher() const { return publisher_; }
  eprosima::fastdds::dds::Subscriber* dds_subscriber() const { return subscriber_; }
  // Registers the (safe-wrapped) type once and returns the topic, shared by all users of it in
  // this participant; release with release_topic(). Throws std::runtime_error on failure.
  eprosima::fastdds::dds::Topic* acquire_topic(const std::string& dds_name, const TypeInfo& type);
  void release_topic(eprosima::fastdds::dds::Topic* topic);
  Graph& graph() { return *graph_; }
  // The ros_discovery_info publisher shared by this context's nodes (made on first use).
  std::shared_ptr<DiscoveryAnnouncer> announcer();

  // SIGINT/SIGTERM shut every live context down (async-signal-safe: a semaphore and a thread).
  static void install_signal_handlers();

 private:
  static std::shared_ptr<Context> create_with(Options options, const SecurityOptions* security);
  Context(Options options, const SecurityOptions* security);

  Arguments args_;
  int domain_id_ = 0;
  std::atomic<bool> shutdown_{false};
  WakeSignal wake_;
  std::mutex mutex_;
  std::vector<std::function<void()>> on_shutdown_;
  std::map<std::string, std::pair<eprosima::fastdds::dds::Topic*, int>> topics_;
  std::unique_ptr<Graph> graph_;
  std::mutex announcer_mutex_;  // not mutex_: making the announcer acquires topics
  std::weak_ptr<DiscoveryAnnouncer> announcer_;
  eprosima::fastdds::dds::DomainParticipant* participant_ = nullptr;
  eprosima::fastdds::dds::Publisher* publisher_ = nullptr;
  eprosima::fastdds::dds::Subscriber* subscriber_ = nullptr;
  std::string enclave_ = "/";   // --enclave, else "/" (rcl)
  bool secured_ = false;
};

}  // namespace afford::runtime
