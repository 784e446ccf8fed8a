cmake_minimum_required(VERSION 3.16)
project(afford_interop_tests CXX C)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime std_msgs builtin_interfaces)
find_package(CycloneDDS REQUIRED)

# Cyclone-flavoured copies (under cyclone/, so that the C headers idlc writes do not shadow the
# Fast DDS ones of the same name) of the very IDL files the interface packages installed, made at
# build time (never maintained by hand), then compiled with Cyclone's idlc.
set(_cyc_root "${CMAKE_CURRENT_BINARY_DIR}/cyclone_idl")
set(_cyc_idls)
foreach(_pair "builtin_interfaces;msg/Time" "std_msgs;msg/String" "std_msgs;msg/Header")
  list(GET _pair 0 _pkg)
  list(GET _pair 1 _rel)
  set(_in "${${_pkg}_IDL_DIR}/${_pkg}/${_rel}.idl")
  set(_out "${_cyc_root}/cyclone/${_pkg}/${_rel}.idl")
  add_custom_command(OUTPUT "${_out}"
    COMMAND ${CMAKE_COMMAND} -DIN=${_in} -DOUT=${_out} -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cyclone_idl.cmake"
    DEPENDS "${_in}" "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cyclone_idl.cmake"
    COMMENT "Cyclone IDL for ${_pkg}/${_rel}")
  list(APPEND _cyc_idls "${_out}")
endforeach()
add_custom_target(cyclone_idl_copies DEPENDS ${_cyc_idls})
# idlc_generate needs the files at configure time: write them now too (same script).
foreach(_pair "builtin_interfaces;msg/Time" "std_msgs;msg/String" "std_msgs;msg/Header")
  list(GET _pair 0 _pkg)
  list(GET _pair 1 _rel)
  execute_process(COMMAND ${CMAKE_COMMAND} -DIN=${${_pkg}_IDL_DIR}/${_pkg}/${_rel}.idl
    -DOUT=${_cyc_root}/cyclone/${_pkg}/${_rel}.idl -P "${CMAKE_CURRENT_SOURCE_DIR}/cmake/cyclone_idl.cmake")
endforeach()
# ROS 2 types are final (XCDR1), as rmw_cyclonedds and rmw_fastrtps both put them on the wire.
idlc_generate(TARGET cyclone_ros_types FILES ${_cyc_idls} INCLUDES "${_cyc_root}" BASE_DIR "${_cyc_root}"
  DEFAULT_EXTENSIBILITY final)
add_dependencies(cyclone_ros_types cyclone_idl_copies)

afford_add_gtest(test_cyclone_interop SOURCES test/test_cyclone_interop.cpp
  LIBRARIES afford_runtime::afford_runtime std_msgs::std_msgs cyclone_ros_types CycloneDDS::ddsc
  TIMEOUT 60)
afford_install_package()
