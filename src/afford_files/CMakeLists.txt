cmake_minimum_required(VERSION 3.16)
project(afford_files VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package()

afford_library(afford_files SOURCES src/atomic_write.cpp)

afford_add_gtest(test_afford_files SOURCES test/test_atomic_write.cpp LIBRARIES afford_files TIMEOUT 60)
afford_install_package()
