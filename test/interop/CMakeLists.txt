cmake_minimum_required(VERSION 3.16)
project(afford_interop_tests CXX C)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime std_msgs builtin_interfaces geometry_msgs sensor_msgs afford_msgs
  afford_raw afford_streaming afford_lifecycle afford_launch afford_components afford_tools fastrtps)
find_package(CycloneDDS REQUIRED)

# Cyclone-flavoured copies (under cyclone/, so that the C headers idlc writes do not shadow the
# Fast DDS ones of the same name) of the very IDL files the interface packages installed, made at
# build time (never maintained by hand), then compiled with Cyclone's idlc.
set(_cyc_root "${CMAKE_CURRENT_BINARY_DIR}/cyclone_idl")
set(_cyc_types "builtin_interfaces;msg/Time" "std_msgs;msg/String" "std_msgs;msg/Header"
  "geometry_msgs;msg/Point" "sensor_msgs;msg/Image" "afford_msgs;msg/TemporalSegment"
  "afford_msgs;msg/ObjectTrack" "afford_msgs;msg/ObjectTrackArray" "afford_msgs;msg/Skeleton")
set(_cyc_idls)
set(_i 0)
list(LENGTH _cyc_types _n)
while(_i LESS _n)
  list(GET _cyc_types ${_i} _pkg)
  math(EXPR _j "${_i} + 1")
  list(GET _cyc_types ${_j} _rel)
  math(EXPR _i "${_i} + 2")
  set(_in "${${_pkg}_IDL_DIR}/${_pkg}/${_rel}.idl")
  set(_out "${_cyc_root}/cyclone/${_pkg}/${_rel}.idl")
  add_custom_command(OUTPUT "${_out}"
    COMMAND ${CMAKE_COMMAND} -DIN=${_in} -DOUT=${_out} -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cyclone_idl.cmake"
    DEPENDS "${_in}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cyclone_idl.cmake"
    COMMENT "Cyclone IDL for ${_pkg}/${_rel}")
  # idlc_generate needs the files at configure time: write them now too (same script).
  execute_process(COMMAND ${CMAKE_COMMAND} -DIN=${_in} -DOUT=${_out} -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cyclone_idl.cmake")
  list(APPEND _cyc_idls "${_out}")
endwhile()
add_custom_target(cyclone_idl_copies DEPENDS ${_cyc_idls})
# ROS 2 types are final (XCDR1), as rmw_cyclonedds and rmw_fastrtps both put them on the wire.
idlc_generate(TARGET cyclone_ros_types FILES ${_cyc_idls} INCLUDES "${_cyc_root}" BASE_DIR "${_cyc_root}"
  DEFAULT_EXTENSIBILITY final)
add_dependencies(cyclone_ros_types cyclone_idl_copies)

# The camera and skeleton tracker of another vendor: Cyclone's C API, the recordings read by
# afford_streaming's DDS-free player.
afford_executable(cyclone_recording_publisher NO_INSTALL SOURCES test/cyclone_recording_publisher.cpp
  LIBRARIES cyclone_ros_types CycloneDDS::ddsc afford_streaming::afford_streaming)

# The installed `afford` (afford_tools exports no targets) runs the launch files.
get_filename_component(_afford_bin "${afford_tools_DIR}/../../../bin/afford" ABSOLUTE)
get_filename_component(_repo "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
# Domains 67 (std_msgs both ways) and 221 (the RGB-D path fed by Cyclone). The launch helpers and
# the plain Fast DDS participant are test/pipeline's (pipeline_support.hpp).
afford_add_gtest(test_cyclone_interop SOURCES test/test_cyclone_interop.cpp test/test_cyclone_rgbd.cpp
  LIBRARIES afford_runtime::afford_runtime std_msgs::std_msgs afford_msgs::afford_msgs sensor_msgs::sensor_msgs
    afford_streaming::afford_streaming afford_raw::afford_raw cyclone_ros_types CycloneDDS::ddsc fastrtps fastcdr
  TIMEOUT 400
  DEFINITIONS AFFORD_BIN="${_afford_bin}" AFFORD_REPO_ROOT="${_repo}"
    AFFORD_INTEROP_LAUNCH_DIR="${CMAKE_CURRENT_SOURCE_DIR}/launch" AFFORD_TEST_MODEL_DIR="${CMAKE_CURRENT_BINARY_DIR}"
    "CYCLONE_PUBLISHER_BIN=\"$<TARGET_FILE:cyclone_recording_publisher>\"")
if(TARGET test_cyclone_interop)
  target_include_directories(test_cyclone_interop PRIVATE "${_repo}/test/pipeline/test")
  add_dependencies(test_cyclone_interop cyclone_recording_publisher)
endif()
afford_install_package()
