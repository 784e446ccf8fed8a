// `afford topic list|info|echo|hz|pub`: the graph's topics, as `ros2 topic` shows them.
#include <atomic>
#include <chrono>
#include <iostream>
#include <mutex>
#include <thread>

#include <afford_runtime/context.hpp>
#include <afford_introspection/tools.hpp>

#include "verb_registry.hpp"
#include "verbs/guarded.hpp"

namespace topic_verb {

namespace rt = afford::introspection;
using afford::cli::ExitError;
using afford::cli::guarded;

void add_topic(CLI::App& root) {
  auto* topic = root.add_subcommand(
      "topic", "Inspect and use DDS topics of the ROS graph (ROS_DOMAIN_ID, this host unless "
               "FASTRTPS_DEFAULT_PROFILES_FILE opens the network)");
  topic->require_subcommand(1);

  auto* list = topic->add_subcommand("list", "List the topics that have a publisher or subscriber");
  static bool show_types = false;
  list->add_flag("-t,--show-types", show_types, "Also print each topic's type");
  list->callback([] {
    guarded([] {
      auto s = rt::open_session();
      for (const auto& t : rt::topics(s)) {
        std::cout << t.name;
        if (show_types) {
          std::cout << " [";
          for (size_t i = 0; i < t.types.size(); ++i) std::cout << (i ? ", " : "") << t.types[i];
          std::cout << "]";
        }
        std::cout << "\n";
      }
    });
  });

  auto* info = topic->add_subcommand("info", "Type, publishers and subscribers of one topic");
  static std::string info_name;
  static bool verbose = false;
  info->add_option("topic", info_name, "Topic name, e.g. /chatter")->required();
  info->add_flag("-v,--verbose", verbose, "Print each endpoint: node, GID, reliability, durability");
  info->callback([] {
    guarded([] {
      auto s = rt::open_session();
      const auto t = rt::topic(s, info_name);
      std::cout << "Type: " << (t.types.empty() ? "?" : t.types[0]) << "\n"
                << "Publisher count: " << t.publishers << "\n"
                << "Subscription count: " << t.subscribers << "\n";
      if (!verbose) return;
      for (const auto& e : t.endpoints) {
        std::cout << "\n" << (e.is_writer ? "Publisher" : "Subscription") << ":\n"
                  << "  Node name: " << (e.node_name.empty() ? "_NODE_NAME_UNKNOWN_" : e.node_name) << "\n"
                  << "  Node namespace: " << (e.node_namespace.empty() ? "_NODE_NAMESPACE_UNKNOWN_" : e.node_namespace) << "\n"
                  << "  GID: " << e.gid << "\n"
                  << "  Reliability: " << afford::runtime::to_string(e.reliability) << "\n"
                  << "  Durability: " << afford::runtime::to_string(e.durability) << "\n";
      }
    });
  });

  auto* echo = topic->add_subcommand("echo", "Print the messages published on a topic as YAML "
                                             "(any type with an installed IDL)");
  static std::string echo_name;
  static int echo_count = 0;
  static double echo_timeout = 0;
  echo->add_option("topic", echo_name, "Topic name")->required();
  echo->add_option("-n,--count", echo_count, "Stop after this many messages (0: until Ctrl-C)");
  echo->add_flag("--once{1}", echo_count, "Stop after the first message");
  echo->add_option("--timeout", echo_timeout, "Give up after this many seconds (0: never)");
  echo->callback([] {
    guarded([] {
      auto s = rt::open_session();
      afford::runtime::Context::install_signal_handlers();
      std::mutex m;
      std::atomic<int> seen{0};
      std::string type;
      rt::RawSubscription sub(s, echo_name, [&](const std::vector<uint8_t>& cdr) {
        std::lock_guard<std::mutex> lock(m);
        if (echo_count > 0 && seen >= echo_count) return;
        std::cout << rt::format_sample(type, cdr) << "---" << std::endl;
        ++seen;
      });
      {
        std::lock_guard<std::mutex> lock(m);
        type = sub.type();
      }
      const auto start = std::chrono::steady_clock::now();
      while (s.ctx->ok() && (echo_count <= 0 || seen < echo_count)) {
        if (echo_timeout > 0 && std::chrono::steady_clock::now() - start > std::chrono::duration<double>(echo_timeout)) {
          throw ExitError{2, "no more messages on '" + echo_name + "' within the timeout"};
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
      }
    });
  });

  auto* hz = topic->add_subcommand("hz", "Measure the publishing rate of a topic");
  static std::string hz_name;
  static double hz_duration = 5;
  hz->add_option("topic", hz_name, "Topic name")->required();
  hz->add_option("-d,--duration", hz_duration, "Seconds to measure (rate printed every second)");
  hz->callback([] {
    guarded([] {
      auto s = rt::open_session();
      afford::runtime::Context::install_signal_handlers();
      std::mutex m;
      std::vector<std::chrono::steady_clock::time_point> stamps;
      rt::RawSubscription sub(s, hz_name, [&](const std::vector<uint8_t>&) {
        std::lock_guard<std::mutex> lock(m);
        stamps.push_back(std::chrono::steady_clock::now());
      });
      const auto start = std::chrono::steady_clock::now();
      while (s.ctx->ok() && std::chrono::steady_clock::now() - start < std::chrono::duration<double>(hz_duration)) {
        std::this_thread::sleep_for(std::chrono::seconds(1));
        std::lock_guard<std::mutex> lock(m);
        if (stamps.size() < 2) {
          std::cout << "no messages yet on " << hz_name << "\n";
          continue;
        }
        const double span = std::chrono::duration<double>(stamps.back() - stamps.front()).count();
        std::cout << "average rate: " << (stamps.size() - 1) / span << " Hz over " << stamps.size()
                  << " messages" << std::endl;
      }
      std::lock_guard<std::mutex> lock(m);
      if (stamps.size() < 2) throw ExitError{2, "fewer than two messages on '" + hz_name + "'"};
    });
  });

  auto* pub = topic->add_subcommand("pub", "Publish a message of any interface type given as YAML");
  static std::string pub_name, pub_type, pub_yaml;
  static int pub_times = 1;
  static double pub_rate = 1;
  pub->add_option("topic", pub_name, "Topic name")->required();
  pub->add_option("type", pub_type, "Message type, e.g. std_msgs/msg/String")->required();
  pub->add_option("values", pub_yaml, "The message as YAML, e.g. \"{data: hello}\" (absent fields are zero)");
  pub->add_option("-t,--times", pub_times, "How many to send (0: until Ctrl-C)");
  pub->add_option("-r,--rate", pub_rate, "Messages per second");
  pub->callback([] {
    guarded([] {
      auto s = rt::open_session(std::chrono::milliseconds(300));
      afford::runtime::Context::install_signal_handlers();
      const int sent = rt::publish(s, pub_name, pub_type, pub_yaml, pub_times, pub_rate);
      std::cout << "published " << sent << " message(s) on " << pub_name << "\n";
    });
  });
}

AFFORD_REGISTER_VERB("topic", add_topic);

}  // namespace topic_verb
