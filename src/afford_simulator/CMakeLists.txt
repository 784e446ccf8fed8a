cmake_minimum_required(VERSION 3.16)
project(afford_simulator VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_raw afford_dataset Eigen3)

afford_library(afford_simulator
  SOURCES
    src/activity_scripts.cpp
    src/body_model.cpp
    src/scene_renderer.cpp
    src/simulator.cpp
  LIBRARIES afford_raw::afford_raw afford_dataset::afford_dataset Eigen3::Eigen)

afford_add_gtest(test_afford_simulator
  SOURCES test/test_simulator.cpp test/test_rendering.cpp
  LIBRARIES afford_simulator)
afford_install_package()
