cmake_minimum_required(VERSION 3.16)
project(afford_evaluation VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_files afford_dataset afford_mrf afford_inference afford_learning)
find_package(OpenCV REQUIRED COMPONENTS core imgproc imgcodecs)

# Metrics and reports need nothing of the model: a library of their own.
afford_library(afford_evaluation_metrics
  SOURCES src/metrics.cpp src/results.cpp src/confusion_png.cpp
  PRIVATE_LIBRARIES ${OpenCV_LIBS} afford_files::afford_files)
target_include_directories(afford_evaluation_metrics SYSTEM PRIVATE ${OpenCV_INCLUDE_DIRS})

afford_library(afford_evaluation
  SOURCES src/protocol.cpp src/data_location.cpp src/speed_benchmark.cpp
  LIBRARIES afford_evaluation_metrics afford_learning::afford_learning_mrf
            afford_dataset::afford_dataset afford_mrf::afford_mrf afford_inference::afford_inference)

# `bench_activity`: high-level classifier variants on the saved fold models (README table).
afford_executable(bench_activity SOURCES bench/bench_activity.cpp LIBRARIES afford_evaluation)

afford_add_gtest(test_afford_evaluation
  SOURCES test/test_metrics.cpp test/test_results.cpp
  LIBRARIES afford_evaluation_metrics)
afford_add_gtest(test_afford_evaluation_protocol
  SOURCES test/test_protocol.cpp
  LIBRARIES afford_evaluation afford_test_support::data)
afford_install_package()
