cmake_minimum_required(VERSION 3.16)
project(afford_lifecycle VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime lifecycle_msgs nav2_msgs std_srvs std_msgs bond)

afford_library(afford_lifecycle
  SOURCES src/state_machine.cpp src/bond.cpp src/lifecycle_node.cpp src/lifecycle_manager.cpp
  LIBRARIES afford_runtime::afford_runtime lifecycle_msgs::lifecycle_msgs nav2_msgs::nav2_msgs
    std_srvs::std_srvs bond::bond)

afford_executable(afford_lifecycle_manager SOURCES src/lifecycle_manager_main.cpp
  LIBRARIES afford_lifecycle)

# Each test binary has its own ROS_DOMAIN_ID (70, 71) and per-process node names.
afford_add_gtest(test_lifecycle_state_machine SOURCES test/test_state_machine.cpp
  LIBRARIES afford_lifecycle TIMEOUT 30)
afford_add_gtest(test_lifecycle_node SOURCES test/test_lifecycle_node.cpp
  LIBRARIES afford_lifecycle afford_runtime::testing std_msgs::std_msgs TIMEOUT 60)
afford_executable(afford_lifecycle_test_node NO_INSTALL SOURCES test/managed_node_main.cpp
  LIBRARIES afford_lifecycle)
afford_add_gtest(test_lifecycle_manager SOURCES test/test_lifecycle_manager.cpp
  LIBRARIES afford_lifecycle afford_runtime::testing TIMEOUT 90
  DEFINITIONS AFFORD_MANAGED_NODE_BIN="$<TARGET_FILE:afford_lifecycle_test_node>"
              AFFORD_UDP_ONLY_PROFILE="${CMAKE_CURRENT_SOURCE_DIR}/test/udp_loopback_only.xml")

afford_install_package()
