// QoS profiles with ROS 2's names and defaults (rmw/qos_profiles.h), converted to Fast DDS
// DataWriter/DataReader QoS in qos.cpp. A duration of zero means "unspecified" (infinite), as
// RMW_DURATION_UNSPECIFIED does.
#pragma once

#include <chrono>
#include <cstddef>
#include <string>

namespace afford::runtime {

enum class History { KeepLast, KeepAll, SystemDefault };
enum class Reliability { Reliable, BestEffort, SystemDefault };
enum class Durability { Volatile, TransientLocal, SystemDefault };
enum class Liveliness { Automatic, ManualByTopic, SystemDefault };

struct QoS {
  History history = History::KeepLast;
  size_t depth = 10;
  Reliability reliability = Reliability::Reliable;
  Durability durability = Durability::Volatile;
  std::chrono::nanoseconds deadline{0};
  std::chrono::nanoseconds lifespan{0};
  Liveliness liveliness = Liveliness::SystemDefault;
  std::chrono::nanoseconds liveliness_lease_duration{0};
  // true: the topic name is used on DDS as given, without the "rt/" prefix.
  bool avoid_ros_namespace_conventions = false;
  // Name of a <data_writer>/<data_reader> profile in a loaded Fast DDS XML file; when set, the
  // XML profile gives the DDS QoS and the fields above are ignored.
  std::string fastdds_profile;

  QoS() = default;
  explicit QoS(size_t keep_last_depth) : depth(keep_last_depth) {}

  // The profiles of rmw/qos_profiles.h.
  static QoS default_profile();   // KEEP_LAST 10, RELIABLE, VOLATILE
  static QoS sensor_data();       // KEEP_LAST 5, BEST_EFFORT, VOLATILE
  static QoS services();          // KEEP_LAST 10, RELIABLE, VOLATILE
  static QoS parameters();        // KEEP_LAST 1000, RELIABLE, VOLATILE
  static QoS parameter_events();  // KEEP_LAST 1000, RELIABLE, VOLATILE
  static QoS system_default();    // everything SYSTEM_DEFAULT: Fast DDS's own defaults
  // Looks a profile up by its ROS 2 name ("default", "sensor_data", "services", "parameters",
  // "parameter_events", "system_default"); throws std::invalid_argument for another name.
  static QoS from_name(const std::string& name);

  QoS& keep_last(size_t d) { history = History::KeepLast; depth = d; return *this; }
  QoS& keep_all() { history = History::KeepAll; return *this; }
  QoS& reliable() { reliability = Reliability::Reliable; return *this; }
  QoS& best_effort() { reliability = Reliability::BestEffort; return *this; }
  QoS& transient_local() { durability = Durability::TransientLocal; return *this; }
  QoS& durability_volatile() { durability = Durability::Volatile; return *this; }
  QoS& set_deadline(std::chrono::nanoseconds d) { deadline = d; return *this; }
  QoS& set_lifespan(std::chrono::nanoseconds d) { lifespan = d; return *this; }
  QoS& set_liveliness(Liveliness l, std::chrono::nanoseconds lease) {
    liveliness = l; liveliness_lease_duration = lease; return *this;
  }
};

const char* to_string(History h);
const char* to_string(Reliability r);
const char* to_string(Durability d);
const char* to_string(Liveliness l);
// Parses "keep_last"/"reliable"/"best_effort"/... as ROS 2 writes them; throws on others.
History history_from_string(const std::string& s);
Reliability reliability_from_string(const std::string& s);
Durability durability_from_string(const std::string& s);

// QoS events delivered to the user (rclcpp's PublisherEventCallbacks / SubscriptionEventCallbacks).
struct QoSEvent {
  enum class Kind {
    OfferedDeadlineMissed,
    RequestedDeadlineMissed,
    OfferedIncompatibleQoS,
    RequestedIncompatibleQoS,
    LivelinessLost,
    LivelinessChanged,
    Matched,
  };
  explicit QoSEvent(Kind k) : kind(k) {}
  Kind kind;
  int total_count = 0;
  int total_count_change = 0;
  // For incompatible QoS: the name of the last policy found incompatible ("RELIABILITY", ...).
  std::string policy;
  // For liveliness changed: writers now alive / not alive; for matched: current count.
  int alive_count = 0;
  int not_alive_count = 0;
  int current_count = 0;
};

}  // namespace afford::runtime
