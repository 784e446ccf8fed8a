// The interface types the lifecycle package speaks (each registered with the runtime by its
// generated header).
#pragma once

#include <bond/msg/Status.h>
#include <lifecycle_msgs/msg/TransitionEvent.h>
#include <lifecycle_msgs/srv/ChangeState.h>
#include <lifecycle_msgs/srv/GetAvailableStates.h>
#include <lifecycle_msgs/srv/GetAvailableTransitions.h>
#include <lifecycle_msgs/srv/GetState.h>
#include <nav2_msgs/srv/ManageLifecycleNodes.h>
#include <std_srvs/srv/Trigger.h>

