cmake_minimum_required(VERSION 3.16)
project(afford_mrf VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package()

# afford_dataset: the installed package when it exists; until its library lands, only its
# contract headers (video.hpp, feature_layout.hpp, labels.hpp constants) are needed here, so
# fall back to them from the source tree. Remove the fallback once afford_dataset is built.
find_package(afford_dataset QUIET)
if(afford_dataset_FOUND)
  set(_dataset afford_dataset::afford_dataset)
  list(APPEND AFFORD_PACKAGE_DEPENDS afford_dataset)   # so afford_mrfConfig finds it too
else()
  message(STATUS "afford_dataset not installed: using its contract headers only")
  add_library(afford_mrf_dataset_headers INTERFACE)
  target_include_directories(afford_mrf_dataset_headers INTERFACE
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/../afford_dataset/include>)
  install(TARGETS afford_mrf_dataset_headers EXPORT afford_mrfTargets)
  install(DIRECTORY ../afford_dataset/include/ DESTINATION include/afford_mrf_dataset_fallback)
  target_include_directories(afford_mrf_dataset_headers INTERFACE
    $<INSTALL_INTERFACE:include/afford_mrf_dataset_fallback>)
  set(_dataset afford_mrf_dataset_headers)
endif()

afford_library(afford_mrf
  SOURCES src/model_options.cpp src/labeling.cpp src/graph.cpp src/feature_map.cpp
          src/loss.cpp src/potentials.cpp
  LIBRARIES ${_dataset})

afford_add_gtest(test_afford_mrf
  SOURCES test/test_feature_map.cpp test/test_potentials.cpp test/synthetic_video.cpp
  LIBRARIES afford_mrf)
if(afford_dataset_FOUND)   # read_mat / text format exist: the real-data tests
  afford_add_gtest(test_afford_mrf_real_data SOURCES test/test_real_data.cpp
    LIBRARIES afford_mrf)
endif()
afford_install_package()
