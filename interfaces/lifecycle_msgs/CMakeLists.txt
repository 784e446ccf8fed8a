cmake_minimum_required(VERSION 3.16)
project(lifecycle_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(
  IDLS msg/State.idl msg/Transition.idl msg/TransitionEvent.idl msg/TransitionDescription.idl
       srv/ChangeState.idl srv/GetState.idl srv/GetAvailableStates.idl
       srv/GetAvailableTransitions.idl)
