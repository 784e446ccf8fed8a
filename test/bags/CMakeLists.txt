cmake_minimum_required(VERSION 3.16)
project(afford_bag_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_bag afford_tools std_msgs sensor_msgs)

# Bags across processes: the installed `afford bag` as a user runs it.
get_filename_component(_afford_bin "${afford_tools_DIR}/../../../bin/afford" ABSOLUTE)
set(_defs AFFORD_BIN="${_afford_bin}"
  "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\"")

# Domain 232: a recorder killed with SIGKILL mid-recording, recovered by reindex.
afford_add_gtest(test_recorder_killed SOURCES test/test_recorder_killed.cpp
  LIBRARIES afford_runtime::afford_runtime afford_bag::afford_bag std_msgs::std_msgs sensor_msgs::sensor_msgs
  TIMEOUT 120 DEFINITIONS ${_defs})
afford_install_package()
