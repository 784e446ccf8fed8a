cmake_minimum_required(VERSION 3.16)
project(afford_bag_transport VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_bag afford_introspection afford_runtime rosbag2_interfaces yaml-cpp std_msgs sensor_msgs afford_msgs rosgraph_msgs)

# The DDS side of bags (rosbag2_transport): recording live topics, playing bags back.
afford_library(afford_bag_transport
  SOURCES src/recorder.cpp src/player.cpp src/control_services.cpp
  LIBRARIES afford_bag::afford_bag afford_introspection::afford_introspection afford_runtime::afford_runtime
            rosbag2_interfaces::rosbag2_interfaces
  PRIVATE_LIBRARIES yaml-cpp)

# The recording benchmark behind `afford bench bag` (a library, so the verb stays a front end).
afford_library(afford_bag_transport_bench
  SOURCES bench/bag_bench.cpp
  LIBRARIES afford_bag_transport sensor_msgs::sensor_msgs afford_msgs::afford_msgs)

# The real rosbag2 bags (../shared/rosbag2 beside the workspace, or $AFFORD_ROSBAG2_DIR).
get_filename_component(_rosbag2 "${CMAKE_BINARY_DIR}/../../../shared/rosbag2" ABSOLUTE)
afford_add_gtest(test_afford_bag_transport
  SOURCES test/test_record_play.cpp test/test_control_services.cpp test/test_play_real_bags.cpp
  LIBRARIES afford_bag_transport afford_runtime::testing std_msgs::std_msgs sensor_msgs::sensor_msgs
    rosgraph_msgs::rosgraph_msgs TIMEOUT 120
  DEFINITIONS "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\""
    AFFORD_DEFAULT_ROSBAG2_DIR="${_rosbag2}"
  # The recorder's and player's services have fixed names (/rosbag2_recorder/..., as rosbag2's):
  # two of these tests at once (ctest -j) would answer each other's calls.
  PROPERTIES RESOURCE_LOCK rosbag2_service_names)
afford_install_package()
