// The ROS 2 interface types the runtime itself speaks, registered for Publisher<T> & co.
#pragma once

#include <rcl_interfaces/msg/ParameterEvent.h>
#include <rcl_interfaces/msg/ParameterEventPubSubTypes.h>
#include <rcl_interfaces/srv/DescribeParameters.h>
#include <rcl_interfaces/srv/DescribeParametersPubSubTypes.h>
#include <rcl_interfaces/srv/GetParameterTypes.h>
#include <rcl_interfaces/srv/GetParameterTypesPubSubTypes.h>
#include <rcl_interfaces/srv/GetParameters.h>
#include <rcl_interfaces/srv/GetParametersPubSubTypes.h>
#include <rcl_interfaces/srv/ListParameters.h>
#include <rcl_interfaces/srv/ListParametersPubSubTypes.h>
#include <rcl_interfaces/srv/SetParameters.h>
#include <rcl_interfaces/srv/SetParametersAtomically.h>
#include <rcl_interfaces/srv/SetParametersAtomicallyPubSubTypes.h>
#include <rcl_interfaces/srv/SetParametersPubSubTypes.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfo.h>
#include <rmw_dds_common/msg/ParticipantEntitiesInfoPubSubTypes.h>

#include "afford_runtime/parameter.hpp"
#include "afford_runtime/type_support.hpp"

AFFORD_RUNTIME_MESSAGE(rcl_interfaces, msg, ParameterEvent)
AFFORD_RUNTIME_MESSAGE(rmw_dds_common, msg, ParticipantEntitiesInfo)
AFFORD_RUNTIME_SERVICE(rcl_interfaces, GetParameters)
AFFORD_RUNTIME_SERVICE(rcl_interfaces, GetParameterTypes)
AFFORD_RUNTIME_SERVICE(rcl_interfaces, SetParameters)
AFFORD_RUNTIME_SERVICE(rcl_interfaces, SetParametersAtomically)
AFFORD_RUNTIME_SERVICE(rcl_interfaces, ListParameters)
AFFORD_RUNTIME_SERVICE(rcl_interfaces, DescribeParameters)

namespace afford::runtime {

// ParameterValue <-> rcl_interfaces/msg/ParameterValue.
rcl_interfaces::msg::ParameterValue to_msg(const ParameterValue& v);
ParameterValue from_msg(const rcl_interfaces::msg::ParameterValue& m);
rcl_interfaces::msg::ParameterDescriptor to_msg(const ParameterDescriptor& d);

}  // namespace afford::runtime
