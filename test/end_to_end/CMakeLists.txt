cmake_minimum_required(VERSION 3.16)
project(afford_end_to_end_tests VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_dataset)

# The installed `afford` binary of afford_tools (a package without exported targets).
find_package(afford_tools REQUIRED)
find_program(AFFORD_BIN afford HINTS "${afford_tools_DIR}/../../../bin" NO_DEFAULT_PATH REQUIRED)

afford_add_gtest(test_end_to_end
  SOURCES test_end_to_end.cpp
  LIBRARIES afford_dataset::afford_dataset
  DEFINITIONS "AFFORD_BIN=\"${AFFORD_BIN}\""
  TIMEOUT 1200)
afford_install_package()
