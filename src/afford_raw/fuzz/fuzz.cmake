# afford_raw's harnesses (tools/fuzz/CMakeLists.txt): the recording tree's text files, and the
# RGB-D pairs' PNG reader (its two forms; other PNGs go to OpenCV's libpng, not fuzzed here).
pkg_check_modules(FUZZ_LIBDEFLATE REQUIRED IMPORTED_TARGET libdeflate)
afford_fuzz_library(afford_raw
  SOURCES src/parse_error.cpp src/text_fields.cpp src/skeleton.cpp src/object_track.cpp
          src/label_files.cpp src/global_transform.cpp src/segmentation_files.cpp
          src/object_centroids.cpp src/recording_folders.cpp src/png_reader.cpp
  LIBRARIES Eigen3::Eigen PkgConfig::FUZZ_LIBDEFLATE fuzz_afford_files)
afford_fuzz_harness(fuzz_raw_text LIBRARIES fuzz_afford_raw DICT fuzz/fuzz_raw_text.dict)
afford_fuzz_harness(fuzz_png LIBRARIES fuzz_afford_raw DICT fuzz/fuzz_png.dict)
