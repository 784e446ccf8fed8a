// Private: QoS -> Fast DDS DataWriterQos / DataReaderQos, as rmw_fastrtps_shared_cpp/src/qos.cpp does.
#pragma once

#include <string>

#include <fastdds/dds/core/policy/QosPolicies.hpp>
#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

#include "afford_runtime/qos.hpp"

namespace afford::runtime::detail {

void to_dds(const QoS& qos, eprosima::fastdds::dds::DataWriterQos& out);
void to_dds(const QoS& qos, eprosima::fastdds::dds::DataReaderQos& out);
std::string policy_name(eprosima::fastdds::dds::QosPolicyId_t id);

}  // namespace afford::runtime::detail
