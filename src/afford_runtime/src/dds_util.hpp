// Private helpers shared by the DDS-facing sources.
#pragma once

#include <cstdio>
#include <string>

#include <fastdds/rtps/common/Guid.h>

namespace afford::runtime::detail {

inline std::string gid_string(const eprosima::fastrtps::rtps::GUID_t& g) {
  std::string out;
  char b[3];
  for (auto c : g.guidPrefix.value) { std::snprintf(b, sizeof b, "%02x", c); out += b; }
  for (auto c : g.entityId.value) { std::snprintf(b, sizeof b, "%02x", c); out += b; }
  return out;
}

inline std::string participant_gid_string(const eprosima::fastrtps::rtps::GuidPrefix_t& p) {
  return gid_string(eprosima::fastrtps::rtps::GUID_t(p, eprosima::fastrtps::rtps::c_EntityId_RTPSParticipant));
}

}  // namespace afford::runtime::detail
