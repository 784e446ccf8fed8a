// Puts a SecuritySetup's dds.sec.* properties into a participant's QoS. Kept apart from
// security.cpp so that the environment rules stay free of Fast DDS types.
#pragma once

#include <algorithm>

#include <fastdds/dds/domain/qos/DomainParticipantQos.hpp>

#include "afford_runtime/security.hpp"

namespace afford::runtime {

// A property the XML profile already set is overwritten, the others are kept (as rmw_fastrtps's
// add_property); an unsecured setup leaves the QoS as it is.
inline void apply_security(const SecuritySetup& setup, eprosima::fastdds::dds::DomainParticipantQos& qos) {
  auto& props = qos.properties().properties();
  for (const auto& [name, value] : setup.properties) {
    auto it = std::find_if(props.begin(), props.end(), [&](const auto& p) { return p.name() == name; });
    if (it != props.end()) {
      it->value() = value;
    } else {
      props.emplace_back(name, value);
    }
  }
}

}  // namespace afford::runtime
