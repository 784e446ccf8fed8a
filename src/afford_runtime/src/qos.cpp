#include <stdexcept>

#include "afford_runtime/qos.hpp"
#include "dds_qos.hpp"

namespace afford::runtime {

QoS QoS::default_profile() { return QoS(10); }
QoS QoS::sensor_data() { return QoS(5).best_effort(); }
QoS QoS::services() { return QoS(10); }
QoS QoS::parameters() { return QoS(1000); }
QoS QoS::parameter_events() { return QoS(1000); }
QoS QoS::system_default() {
  QoS q;
  q.history = History::SystemDefault;
  q.depth = 0;
  q.reliability = Reliability::SystemDefault;
  q.durability = Durability::SystemDefault;
  q.liveliness = Liveliness::SystemDefault;
  return q;
}

QoS QoS::from_name(const std::string& name) {
  if (name == "default") return default_profile();
  if (name == "sensor_data") return sensor_data();
  if (name == "services") return services();
  if (name == "parameters") return parameters();
  if (name == "parameter_events") return parameter_events();
  if (name == "system_default") return system_default();
  throw std::invalid_argument("unknown QoS profile '" + name +
                              "' (default, sensor_data, services, parameters, parameter_events, "
                              "system_default)");
}

const char* to_string(History h) {
  switch (h) {
    case History::KeepLast: return "keep_last";
    case History::KeepAll: return "keep_all";
    default: return "system_default";
  }
}
const char* to_string(Reliability r) {
  switch (r) {
    case Reliability::Reliable: return "reliable";
    case Reliability::BestEffort: return "best_effort";
    default: return "system_default";
  }
}
const char* to_string(Durability d) {
  switch (d) {
    case Durability::Volatile: return "volatile";
    case Durability::TransientLocal: return "transient_local";
    default: return "system_default";
  }
}
const char* to_string(Liveliness l) {
  switch (l) {
    case Liveliness::Automatic: return "automatic";
    case Liveliness::ManualByTopic: return "manual_by_topic";
    default: return "system_default";
  }
}

History history_from_string(const std::string& s) {
  if (s == "keep_last") return History::KeepLast;
  if (s == "keep_all") return History::KeepAll;
  if (s == "system_default") return History::SystemDefault;
  throw std::invalid_argument("history '" + s + "' is not keep_last, keep_all or system_default");
}
Reliability reliability_from_string(const std::string& s) {
  if (s == "reliable") return Reliability::Reliable;
  if (s == "best_effort") return Reliability::BestEffort;
  if (s == "system_default") return Reliability::SystemDefault;
  throw std::invalid_argument("reliability '" + s +
                              "' is not reliable, best_effort or system_default");
}
Durability durability_from_string(const std::string& s) {
  if (s == "volatile") return Durability::Volatile;
  if (s == "transient_local") return Durability::TransientLocal;
  if (s == "system_default") return Durability::SystemDefault;
  throw std::invalid_argument("durability '" + s +
                              "' is not volatile, transient_local or system_default");
}

namespace detail {
namespace dds = eprosima::fastdds::dds;

namespace {

eprosima::fastrtps::Duration_t to_duration(std::chrono::nanoseconds ns) {
  const auto s = std::chrono::duration_cast<std::chrono::seconds>(ns);
  return eprosima::fastrtps::Duration_t(static_cast<int32_t>(s.count()),
                                        static_cast<uint32_t>((ns - s).count()));
}

// The policies shared by writers and readers.
template <class DdsQos>
void common(const QoS& q, DdsQos& out) {
  if (q.history == History::KeepLast) {
    out.history().kind = dds::KEEP_LAST_HISTORY_QOS;
    out.history().depth = static_cast<int32_t>(q.depth == 0 ? 1 : q.depth);
  } else if (q.history == History::KeepAll) {
    out.history().kind = dds::KEEP_ALL_HISTORY_QOS;
  }
  if (q.reliability == Reliability::Reliable) {
    out.reliability().kind = dds::RELIABLE_RELIABILITY_QOS;
  } else if (q.reliability == Reliability::BestEffort) {
    out.reliability().kind = dds::BEST_EFFORT_RELIABILITY_QOS;
  }
  if (q.durability == Durability::Volatile) {
    out.durability().kind = dds::VOLATILE_DURABILITY_QOS;
  } else if (q.durability == Durability::TransientLocal) {
    out.durability().kind = dds::TRANSIENT_LOCAL_DURABILITY_QOS;
  }
  if (q.deadline.count() > 0) out.deadline().period = to_duration(q.deadline);
  if (q.liveliness == Liveliness::Automatic) {
    out.liveliness().kind = dds::AUTOMATIC_LIVELINESS_QOS;
  } else if (q.liveliness == Liveliness::ManualByTopic) {
    out.liveliness().kind = dds::MANUAL_BY_TOPIC_LIVELINESS_QOS;
  }
  if (q.liveliness_lease_duration.count() > 0) {
    out.liveliness().lease_duration = to_duration(q.liveliness_lease_duration);
    // Assert at a third of the lease, as rmw_fastrtps does.
    out.liveliness().announcement_period = to_duration(q.liveliness_lease_duration * 2 / 3);
  }
  // Each payload is allocated at its sample's size and freed when the sample leaves the history
  // (rmw_fastrtps keeps PREALLOCATED_WITH_REALLOC: payloads stay at the largest size they ever
  // held, so one backlog of camera frames left a relay 50-110 MB larger for good; `afford bench
  // soak`). Freed, a burst's memory can go back to the OS (afford_composition's MemoryKeeper).
  out.endpoint().history_memory_policy =
      eprosima::fastrtps::rtps::DYNAMIC_RESERVE_MEMORY_MODE;
  // Start every history with one sample's bookkeeping and let it grow to the depth on demand:
  // Fast DDS preallocates the whole depth otherwise (1,000 samples for /parameter_events), and
  // those page faults were a third of a node's start-up time (bring-up of 5 components 0.86 s ->
  // 0.56 s).
  out.resource_limits().allocated_samples = 1;
}

}  // namespace

void to_dds(const QoS& q, dds::DataWriterQos& out) {
  common(q, out);
  if (q.lifespan.count() > 0) out.lifespan().duration = to_duration(q.lifespan);
  // Fast DDS's writer default is RELIABLE already; a synchronous writer gives the lowest latency.
  out.publish_mode().kind = dds::SYNCHRONOUS_PUBLISH_MODE;
  // Fast DDS heartbeats every 3 s by default, so a late joiner of a transient-local topic or a
  // lost fragment waits seconds; 200 ms keeps recovery quick at negligible cost on a host.
  out.reliable_writer_qos().times.heartbeatPeriod = eprosima::fastrtps::Duration_t(0, 200000000);
}

void to_dds(const QoS& q, dds::DataReaderQos& out) {
  common(q, out);
  if (q.lifespan.count() > 0) out.lifespan().duration = to_duration(q.lifespan);
}

std::string policy_name(dds::QosPolicyId_t id) {
  switch (id) {
    case dds::DURABILITY_QOS_POLICY_ID: return "DURABILITY";
    case dds::DEADLINE_QOS_POLICY_ID: return "DEADLINE";
    case dds::LIVELINESS_QOS_POLICY_ID: return "LIVELINESS";
    case dds::RELIABILITY_QOS_POLICY_ID: return "RELIABILITY";
    case dds::HISTORY_QOS_POLICY_ID: return "HISTORY";
    case dds::LIFESPAN_QOS_POLICY_ID: return "LIFESPAN";
    case dds::OWNERSHIP_QOS_POLICY_ID: return "OWNERSHIP";
    case dds::DESTINATIONORDER_QOS_POLICY_ID: return "DESTINATION_ORDER";
    case dds::PRESENTATION_QOS_POLICY_ID: return "PRESENTATION";
    case dds::DATAREPRESENTATION_QOS_POLICY_ID: return "DATA_REPRESENTATION";
    default: return "POLICY_" + std::to_string(static_cast<unsigned>(id));
  }
}

}  // namespace detail
}  // namespace afford::runtime
