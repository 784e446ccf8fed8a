cmake_minimum_required(VERSION 3.16)
project(rosgraph_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS msg/Clock.idl DEPENDS builtin_interfaces)
