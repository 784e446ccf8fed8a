cmake_minimum_required(VERSION 3.16)
project(afford_cmake NONE)
include(CMakePackageConfigHelpers)
install(FILES
  cmake/afford_cmakeConfig.cmake
  cmake/afford_package.cmake
  cmake/afford_interfaces.cmake
  cmake/afford_package_config.cmake.in
  DESTINATION share/afford_cmake/cmake)
install(DIRECTORY include/ DESTINATION include)
