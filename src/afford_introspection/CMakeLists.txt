cmake_minimum_required(VERSION 3.16)
project(afford_introspection VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime fastcdr fastrtps yaml-cpp std_msgs std_srvs sensor_msgs
  rcl_interfaces rmw_dds_common)

# What the CLI's graph verbs do (the runtime itself does not need it): graph listings, any type
# through its IDL (idl_codec.cpp), parameters of remote nodes, typed service calls.
afford_library(afford_introspection
  SOURCES src/tools.cpp src/idl_codec.cpp src/raw_type.cpp src/raw_endpoints.cpp
  LIBRARIES afford_runtime::afford_runtime fastrtps fastcdr rcl_interfaces::rcl_interfaces
    std_srvs::std_srvs
  PRIVATE_LIBRARIES yaml-cpp)

# afford_runtime::testing: the runtime's test helpers (a context on the binary's own domain,
# unique topics, the watchdog).
set(_test_libs afford_introspection afford_runtime::testing std_msgs::std_msgs
  std_srvs::std_srvs sensor_msgs::sensor_msgs)
afford_add_gtest(test_introspection_tools SOURCES test/test_tools.cpp LIBRARIES ${_test_libs} TIMEOUT 60
  DEFINITIONS "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\"")
afford_add_gtest(test_introspection_idl_codec SOURCES test/test_idl_codec.cpp
  LIBRARIES ${_test_libs} yaml-cpp TIMEOUT 60
  DEFINITIONS "AFFORD_INTERFACES_DIR=\"${CMAKE_CURRENT_SOURCE_DIR}/../../interfaces\"")

afford_install_package()
