cmake_minimum_required(VERSION 3.16)
project(afford_dataset VERSION 0.1.0 LANGUAGES CXX)
find_package(afford_cmake REQUIRED)
afford_package(DEPENDS afford_files)

# libmatio reads and writes the MATLAB v5 files; zlib inflates the two bulk variables (X, Xt)
# directly because matio's per-cell decoding is ~15x slower than zlib (mat_bulk_reader.cpp).
find_package(PkgConfig REQUIRED)
pkg_check_modules(MATIO REQUIRED IMPORTED_TARGET matio)
find_package(ZLIB REQUIRED)
find_package(Threads REQUIRED)

afford_library(afford_dataset
  SOURCES
    src/labels.cpp
    src/mat_bulk_reader.cpp
    src/matio_util.cpp
    src/mat_read.cpp
    src/mat_write.cpp
    src/text_format.cpp
    src/label_files.cpp
    src/folds.cpp
    src/summary.cpp
    src/flag_file.cpp
    src/hand_frame.cpp
    src/body_units.cpp
  PRIVATE_LIBRARIES PkgConfig::MATIO ZLIB::ZLIB Threads::Threads afford_files::afford_files)

afford_add_gtest(test_afford_dataset
  SOURCES
    test/test_labels.cpp
    test/test_mat_file.cpp
    test/test_text_format.cpp
    test/test_label_files.cpp
    test/test_bad_input.cpp
    test/test_hand_frame.cpp
    test/test_body_units_record.cpp
  # libmatio and zlib make the damaged copies of the real files.
  LIBRARIES afford_dataset PkgConfig::MATIO ZLIB::ZLIB)

afford_install_package()
