cmake_minimum_required(VERSION 3.16)
project(afford_raw VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS Eigen3 afford_files)
# Only the PNG codec of OpenCV is needed (RGB-D image pairs).
find_package(OpenCV REQUIRED COMPONENTS core imgcodecs)
# The RGB-D pairs' own two PNG forms are inflated with libdeflate (png_reader.cpp: several times
# zlib's speed; the recording source decodes two PNGs a frame).
find_package(PkgConfig REQUIRED)
find_package(ZLIB REQUIRED)   # the tests write PNGs of their own
pkg_check_modules(LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)

afford_library(afford_raw
  SOURCES
    src/parse_error.cpp
    src/text_fields.cpp
    src/skeleton.cpp
    src/object_track.cpp
    src/label_files.cpp
    src/global_transform.cpp
    src/rgbd.cpp
    src/png_reader.cpp
    src/camera.cpp
    src/segmentation_files.cpp
    src/object_centroids.cpp
    src/recording_folders.cpp
  LIBRARIES Eigen3::Eigen
  PRIVATE_LIBRARIES opencv_core opencv_imgcodecs PkgConfig::LIBDEFLATE afford_files::afford_files)

afford_add_gtest(test_afford_raw
  SOURCES test/test_skeleton.cpp test/test_object_track.cpp test/test_label_files.cpp
          test/test_rgbd_camera.cpp test/test_segmentation_files.cpp test/test_png_reader.cpp
  LIBRARIES afford_raw opencv_core opencv_imgcodecs ZLIB::ZLIB)
afford_install_package()
