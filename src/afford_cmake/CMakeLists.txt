cmake_minimum_required(VERSION 3.16)
project(afford_cmake NONE)
include(CMakePackageConfigHelpers)
install(FILES
  cmake/afford_cmakeConfig.cmake
  cmake/afford_package.cmake
  cmake/afford_interfaces.cmake
  cmake/afford_append_include.cmake
  cmake/afford_package_config.cmake.in
  DESTINATION share/afford_cmake/cmake)
# colcon.meta gives every package the same options; this one compiles nothing, so mark them used
# (otherwise CMake warns about them on every build).
set(_afford_cmake_options_seen "${AFFORD_WARNINGS}${CMAKE_CXX_STANDARD}")
