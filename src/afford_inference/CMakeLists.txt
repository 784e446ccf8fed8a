cmake_minimum_required(VERSION 3.16)
project(afford_inference VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_mrf)

# GLPK ships no CMake config (Debian libglpk-dev).
find_path(GLPK_INCLUDE_DIR glpk.h REQUIRED)
find_library(GLPK_LIBRARY glpk REQUIRED)
find_package(Threads REQUIRED)

afford_library(afford_inference
  SOURCES src/engine.cpp src/relaxed.cpp src/glpk_engines.cpp src/qpbo.cpp src/exact.cpp
  LIBRARIES afford_mrf::afford_mrf
  PRIVATE_LIBRARIES ${GLPK_LIBRARY} Threads::Threads)
target_include_directories(afford_inference PRIVATE ${GLPK_INCLUDE_DIR} src)

afford_add_gtest(test_afford_inference
  SOURCES test/test_engines.cpp test/test_max_flow.cpp test/random_potentials.cpp
  LIBRARIES afford_inference Threads::Threads)
afford_add_gtest(test_afford_inference_real_data SOURCES test/test_real_data.cpp
  LIBRARIES afford_inference)
afford_install_package()
