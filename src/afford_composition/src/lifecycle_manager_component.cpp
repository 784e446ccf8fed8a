// The lifecycle manager as a component (as nav2_lifecycle_manager::LifecycleManager is): a
// library of its own here, because the component registry lives in this package and
// afford_lifecycle (which has the class) is below it. Load it into a container that spins it
// with at least two threads or on its own thread (--executor multi or isolated), as the manager
// blocks the thread a command runs on (lifecycle_manager.hpp).
#include "afford_composition/component.hpp"
#include "afford_lifecycle/lifecycle_manager.hpp"

AFFORD_COMPONENT_REGISTER_NODE(afford::lifecycle::LifecycleManager)
