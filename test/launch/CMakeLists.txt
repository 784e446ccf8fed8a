cmake_minimum_required(VERSION 3.16)
project(afford_launch_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_lifecycle afford_composition afford_launch std_msgs)

# The installed launcher and the repository's launch files.
get_filename_component(_launch_bin "${afford_launch_DIR}/../../../bin/afford_launch" ABSOLUTE)
get_filename_component(_bringup "${CMAKE_CURRENT_SOURCE_DIR}/../../bringup" ABSOLUTE)
set(_libs afford_lifecycle::afford_lifecycle afford_launch::afford_launch std_msgs::std_msgs)

# Domains 73 (test_launch.cpp) and 80 (test_respawn.cpp: a killed container, over UDP with the
# UDP-only profile of afford_lifecycle's respawn test).
get_filename_component(_udp_only "${CMAKE_CURRENT_SOURCE_DIR}/../../src/afford_lifecycle/test/udp_loopback_only.xml" ABSOLUTE)
# fault_peer: the other process of test_dds_faults.cpp (domains 81, 82).
afford_executable(fault_peer NO_INSTALL SOURCES test/fault_peer_main.cpp LIBRARIES afford_runtime::afford_runtime std_msgs::std_msgs)
afford_add_gtest(test_launch_talker_listener SOURCES test/test_launch.cpp test/test_respawn.cpp test/test_dds_faults.cpp
  LIBRARIES ${_libs}
  TIMEOUT 90
  DEFINITIONS AFFORD_LAUNCH_BIN="${_launch_bin}" AFFORD_BRINGUP_DIR="${_bringup}"
    AFFORD_UDP_ONLY_PROFILE="${_udp_only}"
    AFFORD_FAULT_PEER_BIN="$<TARGET_FILE:fault_peer>"
    AFFORD_SHORT_LEASE_PROFILE="${CMAKE_CURRENT_SOURCE_DIR}/test/short_lease.xml")
if(TARGET test_launch_talker_listener)
  add_dependencies(test_launch_talker_listener fault_peer)
endif()

afford_install_package()
