# afford_dataset's harnesses (tools/fuzz/CMakeLists.txt): CAD120.mat (libmatio and our zlib
# bulk reader), the authors' text feature format, the dataset's label files.
pkg_check_modules(FUZZ_MATIO REQUIRED IMPORTED_TARGET matio)
find_package(ZLIB REQUIRED)
afford_fuzz_library(afford_dataset
  SOURCES src/labels.cpp src/mat_bulk_reader.cpp src/matio_util.cpp src/mat_read.cpp
          src/mat_write.cpp src/text_format.cpp src/label_files.cpp src/folds.cpp
          src/summary.cpp src/hand_frame.cpp src/body_units.cpp src/flag_file.cpp
  LIBRARIES PkgConfig::FUZZ_MATIO ZLIB::ZLIB Threads::Threads fuzz_afford_files)
afford_fuzz_harness(fuzz_cad120_mat LIBRARIES fuzz_afford_dataset)
afford_fuzz_harness(fuzz_text_format LIBRARIES fuzz_afford_dataset DICT fuzz/fuzz_text_format.dict)
afford_fuzz_harness(fuzz_label_files LIBRARIES fuzz_afford_dataset DICT fuzz/fuzz_label_files.dict)
