cmake_minimum_required(VERSION 3.16)
project(afford_bag VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS yaml-cpp afford_files)
# Debian 12 ships no CMake configs for these: pkg-config finds them.
find_package(PkgConfig REQUIRED)
pkg_check_modules(BAG_CODECS REQUIRED IMPORTED_TARGET libzstd liblz4 sqlite3 zlib)

afford_library(afford_bag
  SOURCES
    src/compression.cpp
    src/metadata.cpp
    src/mcap_reader.cpp
    src/mcap_writer.cpp
    src/sqlite_reader.cpp
    src/sqlite_writer.cpp
    src/storage_reader.cpp
    src/bag_reader.cpp
    src/bag_writer.cpp
    src/info.cpp
    src/qos_profiles.cpp
  PRIVATE_LIBRARIES PkgConfig::BAG_CODECS yaml-cpp afford_files::afford_files)

# The real bags rosbag2 wrote (../shared/rosbag2 beside the workspace, or $AFFORD_ROSBAG2_DIR).
get_filename_component(_rosbag2 "${CMAKE_BINARY_DIR}/../../../shared/rosbag2" ABSOLUTE)
afford_add_gtest(test_afford_bag
  SOURCES test/test_real_bags.cpp test/test_write_read.cpp test/test_damaged.cpp test/test_snapshot_cache.cpp
  LIBRARIES afford_bag PkgConfig::BAG_CODECS
  DEFINITIONS AFFORD_DEFAULT_ROSBAG2_DIR="${_rosbag2}")
afford_install_package()
