cmake_minimum_required(VERSION 3.16)
project(afford_launch_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_lifecycle afford_composition afford_launch std_msgs)

# The installed launcher and the repository's launch files.
get_filename_component(_launch_bin "${afford_launch_DIR}/../../../bin/afford_launch" ABSOLUTE)
get_filename_component(_bringup "${CMAKE_CURRENT_SOURCE_DIR}/../../bringup" ABSOLUTE)
set(_libs afford_lifecycle::afford_lifecycle afford_launch::afford_launch std_msgs::std_msgs)

# Domain 73.
afford_add_gtest(test_launch_talker_listener SOURCES test/test_launch.cpp LIBRARIES ${_libs}
  TIMEOUT 90
  DEFINITIONS AFFORD_LAUNCH_BIN="${_launch_bin}" AFFORD_BRINGUP_DIR="${_bringup}")

afford_install_package()
