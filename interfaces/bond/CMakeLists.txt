cmake_minimum_required(VERSION 3.16)
project(bond CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS msg/Status.idl DEPENDS std_msgs builtin_interfaces)
