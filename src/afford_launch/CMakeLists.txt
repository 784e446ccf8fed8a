cmake_minimum_required(VERSION 3.16)
project(afford_launch VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_runtime afford_composition composition_interfaces rcl_interfaces yaml-cpp)

afford_library(afford_launch
  SOURCES src/launch_file.cpp src/launcher.cpp src/run.cpp
  LIBRARIES afford_runtime::afford_runtime afford_composition::afford_composition
    composition_interfaces::composition_interfaces
  PRIVATE_LIBRARIES yaml-cpp)
afford_executable(afford_launch_run SOURCES src/launch_main.cpp LIBRARIES afford_launch)
set_target_properties(afford_launch_run PROPERTIES OUTPUT_NAME afford_launch)

afford_add_gtest(test_launch_file SOURCES test/test_launch_file.cpp LIBRARIES afford_launch TIMEOUT 30)
afford_add_gtest(test_on_exit SOURCES test/test_on_exit.cpp LIBRARIES afford_launch TIMEOUT 60)

afford_install_package()
