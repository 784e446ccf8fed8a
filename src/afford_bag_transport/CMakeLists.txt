cmake_minimum_required(VERSION 3.16)
project(afford_bag_transport VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_bag afford_introspection afford_runtime yaml-cpp std_msgs sensor_msgs)

# The DDS side of bags (rosbag2_transport): recording live topics, playing bags back.
afford_library(afford_bag_transport
  SOURCES src/recorder.cpp src/player.cpp
  LIBRARIES afford_bag::afford_bag afford_introspection::afford_introspection afford_runtime::afford_runtime
  PRIVATE_LIBRARIES yaml-cpp)

afford_add_gtest(test_afford_bag_transport SOURCES test/test_record_play.cpp
  LIBRARIES afford_bag_transport afford_runtime::testing std_msgs::std_msgs sensor_msgs::sensor_msgs TIMEOUT 90
  DEFINITIONS "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\"")
afford_install_package()
