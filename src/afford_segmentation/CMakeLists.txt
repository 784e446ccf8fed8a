cmake_minimum_required(VERSION 3.16)
project(afford_segmentation VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_raw Eigen3)

afford_library(afford_segmentation
  SOURCES
    src/skeleton_descriptor.cpp
    src/graph_segmentation.cpp
    src/simple_segmentations.cpp
    src/merge_and_sample.cpp
    src/segment_recordings.cpp
    src/online_segmentation.cpp
    src/person_pace.cpp
    src/paced_segmentation.cpp
  LIBRARIES afford_raw::afford_raw Eigen3::Eigen)

afford_add_gtest(test_afford_segmentation
  SOURCES test/test_graph_segmentation.cpp test/test_merge_and_sample.cpp test/test_online_segmentation.cpp
    test/test_paced_segmentation.cpp
  LIBRARIES afford_segmentation)
afford_install_package()
