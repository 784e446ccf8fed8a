cmake_minimum_required(VERSION 3.16)
project(afford_bag_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_bag afford_bag_transport afford_introspection afford_tools
  std_msgs sensor_msgs geometry_msgs vision_msgs afford_msgs)

# Bags across processes: the installed `afford bag` as a user runs it, and an independent reader.
get_filename_component(_afford_bin "${afford_tools_DIR}/../../../bin/afford" ABSOLUTE)
# One executable (README.md):
# - test_recorder_killed.cpp, domain 232: a recorder killed with SIGKILL mid-recording, recovered
#   by reindex;
# - test_read_by_foxglove.cpp, domain 190: afford's bags (MCAP with no, lz4 and zstd chunks;
#   sqlite3) read by MCAP's TypeScript reader or SQLite (sql.js) with Foxglove's ROS 2 .msg parser
#   and CDR deserializer (js/, run with node), and every interface type's embedded definition
#   parsed; skipped, with the reason, when node or js/node_modules (tools/setup.sh) is absent.
afford_add_gtest(test_afford_bag_tests
  SOURCES test/test_recorder_killed.cpp test/test_read_by_foxglove.cpp
  LIBRARIES afford_bag_transport::afford_bag_transport afford_bag::afford_bag afford_runtime::afford_runtime
    afford_runtime::testing std_msgs::std_msgs sensor_msgs::sensor_msgs vision_msgs::vision_msgs
    afford_msgs::afford_msgs
  TIMEOUT 180 DEFINITIONS AFFORD_BIN="${_afford_bin}"
    "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\""
    "READ_BAG_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/js\"")
afford_install_package()
