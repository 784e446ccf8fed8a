cmake_minimum_required(VERSION 3.16)
project(afford_workspace_tests CXX)
find_package(afford_cmake REQUIRED)
afford_package()
get_filename_component(_ws "${CMAKE_CURRENT_SOURCE_DIR}/../.." ABSOLUTE)
afford_add_gtest(test_workspace SOURCES test/test_workspace.cpp
  DEFINITIONS "AFFORD_WORKSPACE_DIR=\"${_ws}\"")
afford_install_package()
