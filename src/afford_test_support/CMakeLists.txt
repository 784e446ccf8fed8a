cmake_minimum_required(VERSION 3.16)
project(afford_test_support VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package()

# Header-only targets, small so that a package's tests take only what they need (README.md).
# afford_test_support::core: temporary folders, run_command, wait_until, the CAD-120 skip helper;
# every afford_add_gtest binary links it.
add_library(afford_test_support_core INTERFACE)
add_library(afford_test_support::core ALIAS afford_test_support_core)
set_target_properties(afford_test_support_core PROPERTIES EXPORT_NAME core)
target_include_directories(afford_test_support_core INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# afford_test_support::data: synthetic videos and random MRF models. Its headers use
# afford_dataset, afford_mrf and afford_learning, which its users link themselves (they test
# code built on them): declaring them here would order this package, and so every package's
# tests, after afford_learning.
add_library(afford_test_support_data INTERFACE)
add_library(afford_test_support::data ALIAS afford_test_support_data)
set_target_properties(afford_test_support_data PROPERTIES EXPORT_NAME data)
target_link_libraries(afford_test_support_data INTERFACE afford_test_support_core)
install(TARGETS afford_test_support_core afford_test_support_data EXPORT ${PROJECT_NAME}Targets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_property(GLOBAL APPEND PROPERTY AFFORD_${PROJECT_NAME}_EXPORTED afford_test_support_core)

afford_add_gtest(test_afford_test_support SOURCES test/test_core.cpp TIMEOUT 30)

afford_install_package()
