cmake_minimum_required(VERSION 3.16)
project(tf2_msgs CXX)
find_package(afford_cmake REQUIRED)
afford_interfaces(IDLS msg/TFMessage.idl DEPENDS geometry_msgs std_msgs builtin_interfaces)
