cmake_minimum_required(VERSION 3.16)
project(afford_perception VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_raw Eigen3)
# Only the PCL modules the PCL translation units use (object_cloud.cpp: RANSAC and clustering;
# vfh_features.cpp: features; object_tracker.cpp: the particle filter); PCL stays private to the library. PCL's own
# CMake config is not used: on Debian 12 it drags in VTK, whose config fails without MPI
# (VTK::mpi -> MPI::MPI_C), and we need none of the visualisation.
find_path(PCL_INCLUDE_DIR pcl/point_types.h PATH_SUFFIXES pcl-1.13 pcl-1.12 pcl-1.11 pcl-1.10 REQUIRED)
set(PCL_LIBRARIES)
foreach(_m common search kdtree octree filters sample_consensus segmentation features tracking)
  find_library(PCL_${_m}_LIBRARY pcl_${_m} REQUIRED)
  list(APPEND PCL_LIBRARIES ${PCL_${_m}_LIBRARY})
endforeach()
find_library(FLANN_LIBRARY flann_cpp REQUIRED)
list(APPEND PCL_LIBRARIES ${FLANN_LIBRARY})
# OpenCV for HoG and image crops (appearance_features.cpp only).
find_package(OpenCV REQUIRED COMPONENTS core imgproc objdetect)

afford_library(afford_perception
  SOURCES src/object_cloud.cpp src/perceive_recording.cpp src/detection.cpp src/tabletop.cpp
          src/appearance_features.cpp src/vfh_features.cpp src/detector.cpp src/detector_model.cpp
          src/detector_training.cpp src/detector_recordings.cpp src/appearance.cpp
          src/track_graph.cpp src/object_tracker.cpp src/perceiver.cpp
          src/perceive_video.cpp src/tracking_eval.cpp
  LIBRARIES afford_raw::afford_raw Eigen3::Eigen
  PRIVATE_LIBRARIES ${PCL_LIBRARIES} opencv_core opencv_imgproc opencv_objdetect)
target_include_directories(afford_perception SYSTEM PRIVATE ${PCL_INCLUDE_DIR} ${OpenCV_INCLUDE_DIRS})

find_package(afford_simulator REQUIRED)
afford_add_gtest(test_afford_perception
  SOURCES test/test_object_cloud.cpp test/test_detector.cpp test/test_tracking.cpp
  LIBRARIES afford_perception afford_simulator::afford_simulator
  TIMEOUT 900)  # the held-out detector test renders and trains on 30 simulated videos
afford_install_package()
