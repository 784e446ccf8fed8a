cmake_minimum_required(VERSION 3.16)
project(afford_runtime VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
# Threads is in the exported link interface, so the package config must find it too (a package
# built on this one with -DBUILD_TESTING=OFF found no Threads::Threads: GTest had found it before).
afford_package(DEPENDS fastcdr fastrtps yaml-cpp builtin_interfaces std_msgs std_srvs sensor_msgs
  rcl_interfaces rmw_dds_common Threads)

afford_library(afford_runtime
  SOURCES
    src/names.cpp src/qos.cpp src/logger.cpp src/safe_type.cpp src/parameter.cpp
    src/parameter_yaml.cpp src/context.cpp src/graph.cpp src/publisher.cpp src/subscription.cpp src/timer.cpp
    src/executor.cpp src/dispatch.cpp src/service.cpp src/node.cpp src/parameter_services.cpp src/discovery.cpp src/participant_qos.cpp src/security.cpp
  LIBRARIES fastrtps fastcdr rcl_interfaces::rcl_interfaces rmw_dds_common::rmw_dds_common
    std_msgs::std_msgs std_srvs::std_srvs
    Threads::Threads
  PRIVATE_LIBRARIES yaml-cpp)

# The two-process benchmark behind `afford bench runtime` (a library so the CLI stays DDS-free).
afford_library(afford_runtime_bench SOURCES bench/runtime_bench.cpp
  LIBRARIES afford_runtime std_msgs::std_msgs sensor_msgs::sensor_msgs)

# afford_runtime::testing: the DDS test helpers of every package's tests (header-only,
# testing/include/afford_runtime/{testing,test_watchdog,raw_bytes_type}.hpp; its users also get
# afford_test_support::core through afford_add_gtest).
add_library(afford_runtime_testing INTERFACE)
add_library(afford_runtime::testing ALIAS afford_runtime_testing)
set_target_properties(afford_runtime_testing PROPERTIES EXPORT_NAME testing)
target_include_directories(afford_runtime_testing INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/testing/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(afford_runtime_testing INTERFACE afford_runtime std_msgs::std_msgs)
install(TARGETS afford_runtime_testing EXPORT ${PROJECT_NAME}Targets)
install(DIRECTORY testing/include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})

# Each test binary uses its own ROS_DOMAIN_ID (set in its main) and per-test topic names, so
# tests running in parallel never see each other's samples.
set(_test_libs afford_runtime_testing std_msgs::std_msgs std_srvs::std_srvs sensor_msgs::sensor_msgs)
afford_add_gtest(test_runtime_names SOURCES test/test_names.cpp LIBRARIES ${_test_libs} TIMEOUT 30)
afford_add_gtest(test_runtime_parameters SOURCES test/test_parameters.cpp LIBRARIES ${_test_libs} TIMEOUT 60)
afford_add_gtest(test_runtime_pubsub SOURCES test/test_pubsub.cpp LIBRARIES ${_test_libs} TIMEOUT 60)
afford_add_gtest(test_runtime_services SOURCES test/test_services.cpp LIBRARIES ${_test_libs} TIMEOUT 60)
afford_add_gtest(test_runtime_executor SOURCES test/test_executor.cpp LIBRARIES ${_test_libs} TIMEOUT 60)
afford_add_gtest(test_runtime_in_place SOURCES test/test_in_place.cpp LIBRARIES ${_test_libs} TIMEOUT 60)
afford_add_gtest(test_runtime_registration SOURCES test/test_registration.cpp LIBRARIES ${_test_libs}
  TIMEOUT 60)
afford_add_gtest(test_runtime_malformed SOURCES test/test_malformed.cpp LIBRARIES ${_test_libs} TIMEOUT 60)

afford_add_gtest(test_runtime_xml SOURCES test/test_xml_profiles.cpp LIBRARIES ${_test_libs} TIMEOUT 60
  DEFINITIONS "AFFORD_CONFIG_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../config\"")

# Domain 109. Each case runs in a forked child: Fast DDS loads its profiles once per process.
afford_add_gtest(test_runtime_participant_qos SOURCES test/test_participant_qos.cpp
  LIBRARIES ${_test_libs} fastrtps TIMEOUT 120
  DEFINITIONS "AFFORD_CONFIG_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../config\"")

# Domain 160. DDS Security with a keystore of tools/security/create_keystore.sh, made once per
# ctest run by the fixture below (key generation is the slow part), and a talker process.
if(NOT DEFINED BUILD_TESTING OR BUILD_TESTING)
  get_filename_component(_create_keystore "${CMAKE_CURRENT_SOURCE_DIR}/../../tools/security/create_keystore.sh" ABSOLUTE)
  set(_keystore "${CMAKE_CURRENT_BINARY_DIR}/test_keystore")
  set(_policy "${CMAKE_CURRENT_SOURCE_DIR}/test/security_policy.xml")
  add_test(NAME test_runtime_security_keystore COMMAND bash -c
    "rm -rf '${_keystore}' && '${_create_keystore}' --domain 160 --policy '${_policy}' '${_keystore}' /afford")
  set_tests_properties(test_runtime_security_keystore PROPERTIES FIXTURES_SETUP afford_runtime_keystore TIMEOUT 120)
  afford_executable(afford_runtime_security_peer NO_INSTALL SOURCES test/security_peer.cpp
    LIBRARIES afford_runtime std_msgs::std_msgs)
  afford_add_gtest(test_runtime_security SOURCES test/test_security.cpp LIBRARIES ${_test_libs} fastrtps
    TIMEOUT 120 PROPERTIES FIXTURES_REQUIRED afford_runtime_keystore
    DEFINITIONS AFFORD_SECURITY_KEYSTORE="${_keystore}" AFFORD_CREATE_KEYSTORE="${_create_keystore}"
      AFFORD_SECURITY_POLICY="${_policy}" AFFORD_SECURITY_PEER="$<TARGET_FILE:afford_runtime_security_peer>")
endif()

afford_install_package()
