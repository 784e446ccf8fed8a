// The ROS 2 interface types the runtime itself speaks, registered for Publisher<T> & co.
#pragma once

#include <rcl_interfaces/msg/ParameterEvent.h>
#include <rcl_interfaces/srv/DescribeParameters.h>
#include <rcl_interfaces/srv/GetParameterTypes.h>
#include <rcl_interfaces/srv/GetParameters.h>
#include <rcl_interfaces/srv/ListParameters.h>
#include <rcl_interfaces/srv/SetParameters.h>
#include <rcl_interfaces/srv/SetParametersAtomically.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfo.h>

#include "afford_runtime/parameter.hpp"

namespace afford::runtime {

// ParameterValue <-> rcl_interfaces/msg/ParameterValue.
rcl_interfaces::msg::ParameterValue to_msg(const ParameterValue& v);
ParameterValue from_msg(const rcl_interfaces::msg::ParameterValue& m);
rcl_interfaces::msg::ParameterDescriptor to_msg(const ParameterDescriptor& d);

}  // namespace afford::runtime
