// Private: what a Publisher's DataWriter and a Subscription's DataReader are made the same way
// from (publisher.cpp, subscription.cpp): the DDS topic name, the entity and its graph entry,
// QoS events.
#pragma once

#include <memory>
#include <stdexcept>
#include <string>
#include <utility>

#include <fastdds/dds/core/status/DeadlineMissedStatus.hpp>
#include <fastdds/dds/core/status/IncompatibleQosStatus.hpp>
#include <fastdds/dds/topic/Topic.hpp>
#include <fastrtps/types/TypesBase.h>

#include "afford_runtime/context.hpp"
#include "afford_runtime/graph.hpp"
#include "afford_runtime/qos.hpp"
#include "afford_runtime/type_support.hpp"
#include "dds_qos.hpp"
#include "dds_util.hpp"

namespace afford::runtime::detail {
namespace dds = eprosima::fastdds::dds;

inline std::string dds_name_for(const std::string& fq_topic, const QoS& qos) {
  // avoid_ros_namespace_conventions: the name is used on DDS as given (no "rt", no leading '/').
  if (qos.avoid_ros_namespace_conventions) {
    return fq_topic[0] == '/' ? fq_topic.substr(1) : fq_topic;
  }
  return dds_topic_name("rt", fq_topic);
}

inline QoSEvent incompatible(QoSEvent::Kind k, const dds::IncompatibleQosStatus& s) {
  QoSEvent e{k};
  e.total_count = static_cast<int>(s.total_count);
  e.total_count_change = static_cast<int>(s.total_count_change);
  e.policy = detail::policy_name(s.last_policy_id);
  return e;
}

inline QoSEvent deadline(QoSEvent::Kind k, uint32_t total, uint32_t change) {
  QoSEvent e{k};
  e.total_count = static_cast<int>(total);
  e.total_count_change = static_cast<int>(change);
  return e;
}

template <class MatchedStatus>
QoSEvent matched(const MatchedStatus& s) {
  QoSEvent e{QoSEvent::Kind::Matched};
  e.total_count = s.total_count;
  e.total_count_change = s.total_count_change;
  e.current_count = s.current_count;
  return e;
}

// What a Publisher's and a Subscription's DDS side hold alike: the context, the topic, its DDS
// name, the options with their QoS-event callback.
template <class Options>
struct EndpointCore {
  std::shared_ptr<Context> ctx;
  dds::Topic* topic = nullptr;
  std::string dds_name;
  Options options;

  EndpointCore(std::shared_ptr<Context> c, const std::string& fq_topic, const QoS& qos, Options o)
      : ctx(std::move(c)), dds_name(dds_name_for(fq_topic, qos)), options(std::move(o)) {}
  void emit(const QoSEvent& e) {
    if (options.on_event) options.on_event(e);
  }
  // A match or unmatch: reported, and the executor woken (waiters on the match count).
  template <class MatchedStatus>
  void on_matched(const MatchedStatus& s) {
    emit(matched(s));
    ctx->wake().notify();
  }
  // Undoes create_endpoint (after the graph entry is removed): no more listener calls, the
  // entity deleted by `remove(entity)`, the topic released.
  template <class Entity, class Remove>
  void destroy(Entity* entity, Remove remove) {
    entity->set_listener(nullptr);
    remove(entity);
    ctx->release_topic(topic);
  }
};

template <class Qos>
EndpointInfo local_endpoint(const std::string& topic, const std::string& type,
                            const eprosima::fastrtps::rtps::GUID_t& guid, bool writer,
                            const Qos& q) {
  EndpointInfo e;
  e.dds_topic = topic;
  e.dds_type = type;
  e.gid = detail::gid_string(guid);
  e.participant_gid = detail::participant_gid_string(guid.guidPrefix);
  e.is_writer = writer;
  e.local = true;
  e.reliability = q.reliability().kind == dds::RELIABLE_RELIABILITY_QOS ? Reliability::Reliable
                                                                          : Reliability::BestEffort;
  e.durability = q.durability().kind == dds::VOLATILE_DURABILITY_QOS ? Durability::Volatile
                                                                       : Durability::TransientLocal;
  return e;
}

// What a DataWriter and a DataReader are made the same way from: the topic (acquired), the
// entity QoS (a Fast DDS profile, or `qos` translated), the entity, its graph entry. On failure
// the topic is released and the error names the topic or profile. `profile(name, q)` looks a
// profile up; `create(topic, q)` makes the entity.
template <class EntityQos, class Profile, class Create>
auto create_endpoint(Context& ctx, const std::string& dds_name, const TypeInfo& type,
                     const QoS& qos, EntityQos q, const char* kind, Profile profile, Create create,
                     dds::Topic*& topic) {
  topic = ctx.acquire_topic(dds_name, type);
  if (!qos.fastdds_profile.empty()) {
    if (profile(qos.fastdds_profile, q) != eprosima::fastrtps::types::ReturnCode_t::RETCODE_OK) {
      ctx.release_topic(topic);
      throw std::runtime_error(std::string("no Fast DDS data_") + kind + " profile '" +
                               qos.fastdds_profile + "' is loaded (FASTRTPS_DEFAULT_PROFILES_FILE)");
    }
  } else {
    detail::to_dds(qos, q);
  }
  auto* entity = create(topic, q);
  if (!entity) {
    ctx.release_topic(topic);
    throw std::runtime_error(std::string("cannot create a Data") + (kind[0] == 'w' ? "Writer" : "Reader") +
                             " on '" + dds_name + "'");
  }
  ctx.graph().add_endpoint(local_endpoint(dds_name, type.dds_name, entity->guid(), kind[0] == 'w', q));
  return entity;
}

}  // namespace afford::runtime::detail
