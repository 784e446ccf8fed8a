cmake_minimum_required(VERSION 3.16)
project(afford_features VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_raw afford_segmentation afford_dataset Eigen3)

afford_library(afford_features
  SOURCES
    src/recording.cpp
    src/raw_features.cpp
    src/binning.cpp
    src/dataset_builder.cpp
    src/pipeline.cpp
    src/online_features.cpp
    src/handedness.cpp
    src/body_units.cpp
  LIBRARIES afford_raw::afford_raw afford_segmentation::afford_segmentation
            afford_dataset::afford_dataset Eigen3::Eigen)

# The pipeline test makes its recordings with the simulator (a test-only dependency).
find_package(afford_simulator REQUIRED)
afford_add_gtest(test_afford_features
  SOURCES test/test_raw_features.cpp test/test_binning.cpp test/test_pipeline.cpp test/test_online_features.cpp test/test_handedness.cpp
    test/test_body_units.cpp
  LIBRARIES afford_features afford_simulator::afford_simulator)
afford_install_package()
