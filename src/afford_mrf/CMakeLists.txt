cmake_minimum_required(VERSION 3.16)
project(afford_mrf VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_dataset)

# The one sparse vector (Psi, cutting planes): no dependencies, so the generic learner links it alone.
afford_library(afford_sparse_vector SOURCES src/sparse_vector.cpp)

afford_library(afford_mrf
  SOURCES src/model_options.cpp src/labeling.cpp src/graph.cpp src/feature_map.cpp
          src/loss.cpp src/potentials.cpp src/frame_labels.cpp
  LIBRARIES afford_dataset::afford_dataset afford_sparse_vector)

afford_add_gtest(test_afford_mrf
  SOURCES test/test_feature_map.cpp test/test_potentials.cpp test/test_frame_labels.cpp
          test/synthetic_video.cpp
  LIBRARIES afford_mrf)
afford_add_gtest(test_afford_mrf_real_data SOURCES test/test_real_data.cpp LIBRARIES afford_mrf)
afford_install_package()
