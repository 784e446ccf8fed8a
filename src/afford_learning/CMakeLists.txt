cmake_minimum_required(VERSION 3.16)
project(afford_learning VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS Threads)

# The generic learner: knows only the StructuredProblem interface.
afford_library(afford_learning
  SOURCES src/sparse_vector.cpp src/parallel.cpp src/working_set_qp.cpp src/cutting_plane.cpp
          src/multiclass.cpp
  LIBRARIES Threads::Threads)

afford_add_gtest(test_afford_learning
  SOURCES test/test_working_set_qp.cpp test/test_cutting_plane.cpp
  LIBRARIES afford_learning)
afford_install_package()
