cmake_minimum_required(VERSION 3.16)
project(afford_assist VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_dataset afford_mrf afford_learning afford_raw afford_segmentation)

# The assistive pipeline's DDS-free pieces: a streamed video's labeling, its activity so far, and
# the scoring of a whole run (the components and `afford assist report` are adapters to these).
afford_library(afford_assist
  SOURCES src/streamed_labeling.cpp src/activity_estimate.cpp src/stream_report.cpp src/segment_latency.cpp
          src/recording_truth.cpp
  LIBRARIES afford_learning::afford_learning_mrf afford_mrf::afford_mrf afford_dataset::afford_dataset
            afford_raw::afford_raw afford_segmentation::afford_segmentation)

afford_add_gtest(test_afford_assist
  SOURCES test/test_streamed_labeling.cpp test/test_activity_estimate.cpp test/test_stream_report.cpp
          test/test_recording_truth.cpp
  LIBRARIES afford_assist afford_learning::afford_learning_mrf afford_test_support::data)

afford_install_package()
