// The interface types the lifecycle package speaks, registered once for the runtime. Include
// this header (not the generated ones with your own AFFORD_RUNTIME_* lines) to use them.
#pragma once

#include <bond/msg/Status.h>
#include <bond/msg/StatusPubSubTypes.h>
#include <lifecycle_msgs/msg/TransitionEvent.h>
#include <lifecycle_msgs/msg/TransitionEventPubSubTypes.h>
#include <lifecycle_msgs/srv/ChangeState.h>
#include <lifecycle_msgs/srv/ChangeStatePubSubTypes.h>
#include <lifecycle_msgs/srv/GetAvailableStates.h>
#include <lifecycle_msgs/srv/GetAvailableStatesPubSubTypes.h>
#include <lifecycle_msgs/srv/GetAvailableTransitions.h>
#include <lifecycle_msgs/srv/GetAvailableTransitionsPubSubTypes.h>
#include <lifecycle_msgs/srv/GetState.h>
#include <lifecycle_msgs/srv/GetStatePubSubTypes.h>
#include <nav2_msgs/srv/ManageLifecycleNodes.h>
#include <nav2_msgs/srv/ManageLifecycleNodesPubSubTypes.h>
#include <std_srvs/srv/Trigger.h>
#include <std_srvs/srv/TriggerPubSubTypes.h>

#include "afford_runtime/type_support.hpp"

AFFORD_RUNTIME_MESSAGE(bond, msg, Status)
AFFORD_RUNTIME_MESSAGE(lifecycle_msgs, msg, TransitionEvent)
AFFORD_RUNTIME_SERVICE(lifecycle_msgs, ChangeState)
AFFORD_RUNTIME_SERVICE(lifecycle_msgs, GetState)
AFFORD_RUNTIME_SERVICE(lifecycle_msgs, GetAvailableStates)
AFFORD_RUNTIME_SERVICE(lifecycle_msgs, GetAvailableTransitions)
AFFORD_RUNTIME_SERVICE(nav2_msgs, ManageLifecycleNodes)
#ifndef AFFORD_STD_SRVS_TRIGGER_REGISTERED
#define AFFORD_STD_SRVS_TRIGGER_REGISTERED
AFFORD_RUNTIME_SERVICE(std_srvs, Trigger)
#endif
