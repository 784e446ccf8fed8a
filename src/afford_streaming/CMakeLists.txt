cmake_minimum_required(VERSION 3.16)
project(afford_streaming VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_dataset afford_mrf afford_inference afford_learning afford_raw afford_features
  afford_assist)

afford_library(afford_streaming
  SOURCES src/playback_plan.cpp src/segment_check.cpp src/window_potentials.cpp
          src/node_scores.cpp src/online_labeler.cpp src/stream_accuracy.cpp
          src/recording_player.cpp
  LIBRARIES afford_learning::afford_learning_mrf afford_mrf::afford_mrf
            afford_inference::afford_inference afford_dataset::afford_dataset
            afford_features::afford_features afford_raw::afford_raw afford_assist::afford_assist)

afford_add_gtest(test_afford_streaming
  SOURCES test/test_playback_plan.cpp test/test_segment_check.cpp test/test_online_labeler.cpp
          test/test_ordered_prefetch.cpp
  LIBRARIES afford_streaming afford_test_support::data)
afford_add_gtest(test_afford_streaming_real_data SOURCES test/test_real_data.cpp
  LIBRARIES afford_streaming TIMEOUT 900)
afford_install_package()
