cmake_minimum_required(VERSION 3.16)
project(afford_lifecycle VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime lifecycle_msgs nav2_msgs std_srvs std_msgs bond)

afford_library(afford_lifecycle
  SOURCES src/state_machine.cpp
  LIBRARIES afford_runtime::afford_runtime)

afford_add_gtest(test_lifecycle_state_machine SOURCES test/test_state_machine.cpp
  LIBRARIES afford_lifecycle TIMEOUT 30)

afford_install_package()
