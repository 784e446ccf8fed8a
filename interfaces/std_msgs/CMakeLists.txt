cmake_minimum_required(VERSION 3.16)
project(std_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS msg/Header.idl msg/Bool.idl msg/String.idl DEPENDS builtin_interfaces)
